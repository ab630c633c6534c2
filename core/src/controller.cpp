#include "vsa/core/controller.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pd_controller.hpp"
#include "smc_controller.hpp"
#include "vsa/core/lmi.hpp"

namespace vsa {

namespace {
void require(bool ok, const char* gain, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "controller." << gain << " = " << value << ": " << rule;
  throw std::invalid_argument(msg.str());
}
void positive(const char* name, double v) {
  require(std::isfinite(v) && v > 0.0, name, v, "must be a finite number > 0");
}
void non_negative(const char* name, double v) {
  require(std::isfinite(v) && v >= 0.0, name, v, "must be a finite number >= 0");
}
}  // namespace

void validate_gains(const ControllerGains& g) {
  non_negative("torque_limit_Nm", g.torque_limit_Nm);
  switch (g.type) {
    case ControllerType::kNone:
      return;
    case ControllerType::kPd:
      positive("Kp", g.Kp);
      non_negative("Kd", g.Kd);
      return;
    case ControllerType::kSmc:
    case ControllerType::kDobSmc:
      break;
  }
  positive("kp1", g.kp1);
  positive("kp2", g.kp2);
  non_negative("eta1", g.eta1);
  if (g.switching != SwitchingFunction::kSign) positive("boundary_layer", g.boundary_layer);
  if (g.type != ControllerType::kDobSmc) return;
  non_negative("xi", g.xi);
  positive("Omega", g.Omega);
  positive("X", g.X);
  const LmiRange range = lmi_feasible_range(g.xi, g.Omega);
  if (!range.feasible) {
    std::ostringstream msg;
    msg << "controller.Omega = " << g.Omega << " with controller.xi = " << g.xi
        << ": the LMI of Eq. 18 has no solution (needs xi*Omega <= 1)";
    throw std::invalid_argument(msg.str());
  }
  if (g.X < range.lo || g.X > range.hi) {
    std::ostringstream msg;
    msg << "controller.X = " << g.X << " is LMI-infeasible for xi = " << g.xi
        << ", Omega = " << g.Omega << ": Eq. 18 needs " << lmi_bounds_text(range);
    throw std::invalid_argument(msg.str());
  }
}

std::unique_ptr<Controller> make_controller(const ControllerGains& gains,
                                            const ControllerModel& model) {
  validate_gains(gains);
  switch (gains.type) {
    case ControllerType::kNone:
      return nullptr;
    case ControllerType::kPd:
      return std::make_unique<detail::PdController>(gains);
    case ControllerType::kSmc:
      return std::make_unique<detail::SmcController>(gains, model, false);
    case ControllerType::kDobSmc:
      return std::make_unique<detail::SmcController>(gains, model, true);
  }
  return nullptr;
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
