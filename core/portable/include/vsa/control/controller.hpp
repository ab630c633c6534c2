#pragma once
// The one controller: runs PD, SMC or DOB-SMC (its gains' type) and changes law at run time. A
// tagged state, no heap: a rig holds it by value, the host wraps it (vsa::SwitchingController).
#include "vsa/control/gains.hpp"
#include "vsa/control/model.hpp"
#include "vsa/control/observer.hpp"
#include "vsa/control/signals.hpp"

namespace vsa::control {

class Controller {
 public:
  // No law yet: update() commands zero torque until set_gains() accepts gains.
  explicit Controller(const ControllerModel& model = {});

  // dt is the time since the previous update in s (the control period).
  Command update(const Measurement& y, const ReferenceSample& r, double dt);
  // Forgets the observer's state (T̂d restarts from 0).
  void reset() { observer_.reset(); }

  // Validates first; on an error nothing changes and the error is returned. kNone is refused
  // (kNoLaw): a running controller always has a law. Another type switches the law at the next
  // update, with the observer reset; the same type keeps the observer's state (live tuning).
  GainStatus set_gains(const ControllerGains& gains);
  void set_model(const ControllerModel& model);

  ControllerType type() const { return gains_.type; }
  const ControllerGains& gains() const { return gains_; }
  const ControllerModel& model() const { return model_; }

 private:
  ControllerGains gains_;
  ControllerModel model_;
  DisturbanceObserver observer_;
};

}  // namespace vsa::control
