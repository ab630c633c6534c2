#include "vsa/core/controller.hpp"

#include <sstream>
#include <stdexcept>

#include "vsa/core/lmi.hpp"

namespace vsa {

namespace {

// Today's messages for the core's error codes (scenario validation and the CLI show them).
std::string message(const ControllerGains& g, control::GainStatus status) {
  using control::GainError;
  std::ostringstream msg;
  const char* name = control::gain_name(status.field);
  switch (status.error) {
    case GainError::kOk:
      return {};
    case GainError::kNotPositive:
      msg << "controller." << name << " = " << control::gain_value(g, status.field)
          << ": must be a finite number > 0";
      break;
    case GainError::kNegative:
      msg << "controller." << name << " = " << control::gain_value(g, status.field)
          << ": must be a finite number >= 0";
      break;
    case GainError::kLmiNoSolution:
      msg << "controller.Omega = " << g.Omega << " with controller.xi = " << g.xi
          << ": the LMI of Eq. 18 has no solution (needs xi*Omega <= 1)";
      break;
    case GainError::kLmiInfeasible:
      msg << "controller.X = " << g.X << " is LMI-infeasible for xi = " << g.xi
          << ", Omega = " << g.Omega << ": Eq. 18 needs "
          << lmi_bounds_text(lmi_feasible_range(g.xi, g.Omega));
      break;
    case GainError::kNoLaw:
      msg << "controller.type = none: a controller needs a control law (PD, SMC or DOB-SMC)";
      break;
  }
  return msg.str();
}

void apply(control::GainStatus status, const ControllerGains& g) {
  if (!status.ok()) throw std::invalid_argument(message(g, status));
}

// The core's model for `m`; its stiffness table (if any) points into m.stiffness.
control::ControllerModel core_model(const ControllerModel& m) {
  control::ControllerModel c;
  c.J = m.J;
  c.C = m.C;
  c.mgL = m.mgL;
  c.K_a = m.K_a;
  c.C_a = m.C_a;
  c.J_pm = m.J_pm;
  c.C_pm = m.C_pm;
  c.stiffness = m.stiffness.core();
  return c;
}

}  // namespace

void validate_gains(const ControllerGains& g) {
  apply(control::validate_gains(g), g);
}

SwitchingController::SwitchingController(const ControllerGains& gains, const ControllerModel& model)
    : model_(model), core_(core_model(model_)) {
  set_gains(gains);
}

void SwitchingController::set_gains(const ControllerGains& gains) {
  apply(core_.set_gains(gains), gains);
}

void SwitchingController::set_model(const ControllerModel& model) {
  model_ = model;
  core_.set_model(core_model(model_));
}

std::unique_ptr<Controller> make_controller(const ControllerGains& gains,
                                            const ControllerModel& model) {
  validate_gains(gains);
  if (gains.type == ControllerType::kNone) return nullptr;
  return std::make_unique<SwitchingController>(gains, model);
}

std::string to_string(ControllerType type) {
  switch (type) {
    case ControllerType::kNone:
      return "none";
    case ControllerType::kPd:
      return "pd";
    case ControllerType::kSmc:
      return "smc";
    case ControllerType::kDobSmc:
      return "dob_smc";
  }
  return "none";
}

}  // namespace vsa
