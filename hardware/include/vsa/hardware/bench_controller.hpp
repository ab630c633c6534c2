#pragma once
// The controller a BenchConnection hands to the bench loop: it switches the law (PD / SMC /
// DOB-SMC) when the gains that arrive through the loop's gain mailbox name another type, so the
// GUI's law selector works live. BenchLoop fixes its Controller object at construction and a
// law's set_gains() keeps its type; this wrapper is the work-around. With gains of one type (as
// `vsa-sim rig` runs) it is exactly the law make_controller() builds.
#include <memory>

#include "vsa/core/controller.hpp"

namespace vsa::hw {

class BenchController : public Controller {
 public:
  // Throws std::invalid_argument for bad gains or ControllerType::kNone (no law to run).
  BenchController(const ControllerGains& gains, const ControllerModel& model);

  Command update(const Measurement& y, const ReferenceSample& r, double dt) override;
  void reset() override;
  // Called on the loop's thread. Another type builds the new law (reset, its observer at zero);
  // the same type tunes the running one. Throws std::invalid_argument (the loop reports it and
  // keeps the old law).
  void set_gains(const ControllerGains& gains) override;
  void set_model(const ControllerModel& model) override;

  ControllerType type() const { return type_; }

 private:
  ControllerModel model_;
  ControllerType type_;
  std::unique_ptr<Controller> law_;
};

}  // namespace vsa::hw
