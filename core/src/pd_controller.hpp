#pragma once
#include "vsa/core/controller.hpp"

namespace vsa::detail {

// PD position control of the load angle, the baseline most VSAs of the paper's introduction use:
// T_pm = −Kp·e1 − Kd·ė1. No model, no compensation.
class PdController final : public Controller {
 public:
  explicit PdController(const ControllerGains& g) : gains_(g) {}
  Command update(const Measurement& y, const ReferenceSample& r, double dt) override;
  void reset() override {}
  void set_gains(const ControllerGains& g) override { gains_ = g; }
  void set_model(const ControllerModel&) override {}

 private:
  ControllerGains gains_;
};

}  // namespace vsa::detail
