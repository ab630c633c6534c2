#pragma once
// Controllers: objects with update(measurement, reference, dt) → command. They know the plant only
// through their own nominal model (ControllerModel), never through the simulation's state.
// The laws, the observer and gain validation are the portable control core's (core/portable,
// vsa::control); this header adapts them for the host: exceptions with messages, a virtual
// interface the bench loop and its test doubles share, and the plant's StiffnessProfile.
#include <memory>
#include <string>

#include "vsa/control/controller.hpp"
#include "vsa/control/gains.hpp"
#include "vsa/control/signals.hpp"
#include "vsa/core/reference.hpp"
#include "vsa/core/stiffness.hpp"

namespace vsa {

using control::Command;
using control::ControlTerms;
using control::Measurement;

// Nominal model the model-based laws use (Eq. 24, 29); a copy of the plant's parameters by default.
struct ControllerModel {
  double J = 1.8433e-2, C = 5e-3;     // kg·m², N·m·s/rad
  double mgL = 0.2212 * 9.81 * 0.25;  // N·m, m·g·L1 (0 when gravity compensation is off)
  double K_a = 1.3752e4, C_a = 0.3;   // N·m/rad, N·m·s/rad
  double J_pm = 5.2736e-5, C_pm = 4.5e-2;
  StiffnessProfile stiffness = StiffnessProfile::constant(100.0);
};

class Controller {
 public:
  virtual ~Controller() = default;
  // dt is the time since the previous update in s (the control period).
  virtual Command update(const Measurement& y, const ReferenceSample& r, double dt) = 0;
  virtual void reset() = 0;
  // Live tuning: new gains take effect at the next update; the internal state is kept.
  virtual void set_gains(const ControllerGains& gains) = 0;
  virtual void set_model(const ControllerModel& model) = 0;
};

// The portable core's switching controller on the host: PD, SMC or DOB-SMC by the gains' type,
// switchable at run time (another type resets the observer; the same type keeps it).
class SwitchingController final : public Controller {
 public:
  // Throws std::invalid_argument for bad gains or ControllerType::kNone (no law to run).
  SwitchingController(const ControllerGains& gains, const ControllerModel& model);
  // The core's model points into model_'s stiffness table: neither copied nor moved.
  SwitchingController(const SwitchingController&) = delete;
  SwitchingController& operator=(const SwitchingController&) = delete;

  Command update(const Measurement& y, const ReferenceSample& r, double dt) override {
    return core_.update(y, r, dt);
  }
  void reset() override { core_.reset(); }
  // Validates first: throws std::invalid_argument (validate_gains' message, or kNone) and keeps
  // the running law and gains.
  void set_gains(const ControllerGains& gains) override;
  void set_model(const ControllerModel& model) override;

  ControllerType type() const { return core_.type(); }

 private:
  ControllerModel model_;
  control::Controller core_;
};

// Factory for the three laws: a SwitchingController, or nullptr for ControllerType::kNone;
// throws std::invalid_argument for bad gains (names the gain).
std::unique_ptr<Controller> make_controller(const ControllerGains& gains,
                                            const ControllerModel& model);

// Throws std::invalid_argument naming the first gain that is non-finite, non-positive, or
// LMI-infeasible (X outside the range of Eq. 18 for ξ and Ω): control::validate_gains as text.
void validate_gains(const ControllerGains& gains);

std::string to_string(ControllerType type);

}  // namespace vsa
