#pragma once
// The control laws as functions of (gains, model, observer state, measurement, reference). They
// assume gains that passed validate_gains(); vsa::control::Controller is what calls them.
#include "vsa/control/gains.hpp"
#include "vsa/control/model.hpp"
#include "vsa/control/observer.hpp"
#include "vsa/control/signals.hpp"

namespace vsa::control {

// PD position control of the load angle, the baseline most VSAs of the paper's introduction use:
// T_pm = −Kp·e1 − Kd·ė1. No model, no compensation.
Command pd_law(const ControllerGains& g, const Measurement& y, const ReferenceSample& r);

// Sliding-mode control on the dynamics model, Eqs. 20–24 and 28–29, with the disturbance observer
// of Eq. 9 (observer != nullptr: DOB-SMC, advanced over dt s) or without it (SMC: T̂d = 0).
// docs/model.md explains how Eq. 29 is realised.
Command smc_law(const ControllerGains& g, const ControllerModel& m, DisturbanceObserver* observer,
                const Measurement& y, const ReferenceSample& r, double dt);

}  // namespace vsa::control
