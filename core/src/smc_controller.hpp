#pragma once
#include "vsa/core/controller.hpp"
#include "vsa/core/observer.hpp"

namespace vsa::detail {

// Sliding-mode control on the dynamics model, Eqs. 20–24 and 28–29, with (dob_smc) or without
// (smc: T̂d = 0) the disturbance observer of Eq. 9. docs/model.md explains how Eq. 29 is realised.
class SmcController final : public Controller {
 public:
  SmcController(const ControllerGains& g, const ControllerModel& m, bool with_observer);
  Command update(const Measurement& y, const ReferenceSample& r, double dt) override;
  void reset() override { observer_.reset(); }
  void set_gains(const ControllerGains& g) override;
  void set_model(const ControllerModel& m) override;

 private:
  ControllerGains gains_;
  ControllerModel model_;
  bool with_observer_;
  DisturbanceObserver observer_;
};

}  // namespace vsa::detail
