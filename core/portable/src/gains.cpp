#include "vsa/control/gains.hpp"

#include <cmath>

#include "vsa/control/lmi.hpp"

namespace vsa::control {

namespace {
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}
}  // namespace

GainStatus validate_gains(const ControllerGains& g) {
  const auto fail = [](GainError e, GainField f) { return GainStatus{e, f}; };
  if (!non_negative(g.torque_limit_Nm)) return fail(GainError::kNegative, GainField::kTorqueLimit);
  switch (g.type) {
    case ControllerType::kNone:
      return {};
    case ControllerType::kPd:
      if (!positive(g.Kp)) return fail(GainError::kNotPositive, GainField::kKp);
      if (!non_negative(g.Kd)) return fail(GainError::kNegative, GainField::kKd);
      return {};
    case ControllerType::kSmc:
    case ControllerType::kDobSmc:
      break;
  }
  if (!positive(g.kp1)) return fail(GainError::kNotPositive, GainField::kKp1);
  if (!positive(g.kp2)) return fail(GainError::kNotPositive, GainField::kKp2);
  if (!non_negative(g.eta1)) return fail(GainError::kNegative, GainField::kEta1);
  if (g.switching != SwitchingFunction::kSign && !positive(g.boundary_layer)) {
    return fail(GainError::kNotPositive, GainField::kBoundaryLayer);
  }
  if (g.type != ControllerType::kDobSmc) return {};
  if (!non_negative(g.xi)) return fail(GainError::kNegative, GainField::kXi);
  if (!positive(g.Omega)) return fail(GainError::kNotPositive, GainField::kOmega);
  if (!positive(g.X)) return fail(GainError::kNotPositive, GainField::kX);
  // Eq. 18: X + Xᵀ − Xᵀ J̇ X ≥ Ω for every ‖J̇‖ ≤ ξ.
  const LmiRange range = lmi_feasible_range(g.xi, g.Omega);
  if (!range.feasible) return fail(GainError::kLmiNoSolution, GainField::kOmega);
  if (g.X < range.lo || g.X > range.hi) return fail(GainError::kLmiInfeasible, GainField::kX);
  return {};
}

const char* gain_name(GainField field) {
  switch (field) {
    case GainField::kNone:
      return "";
    case GainField::kType:
      return "type";
    case GainField::kKp1:
      return "kp1";
    case GainField::kKp2:
      return "kp2";
    case GainField::kEta1:
      return "eta1";
    case GainField::kX:
      return "X";
    case GainField::kXi:
      return "xi";
    case GainField::kOmega:
      return "Omega";
    case GainField::kBoundaryLayer:
      return "boundary_layer";
    case GainField::kKp:
      return "Kp";
    case GainField::kKd:
      return "Kd";
    case GainField::kTorqueLimit:
      return "torque_limit_Nm";
  }
  return "";
}

double gain_value(const ControllerGains& g, GainField field) {
  switch (field) {
    case GainField::kNone:
    case GainField::kType:
      return 0.0;
    case GainField::kKp1:
      return g.kp1;
    case GainField::kKp2:
      return g.kp2;
    case GainField::kEta1:
      return g.eta1;
    case GainField::kX:
      return g.X;
    case GainField::kXi:
      return g.xi;
    case GainField::kOmega:
      return g.Omega;
    case GainField::kBoundaryLayer:
      return g.boundary_layer;
    case GainField::kKp:
      return g.Kp;
    case GainField::kKd:
      return g.Kd;
    case GainField::kTorqueLimit:
      return g.torque_limit_Nm;
  }
  return 0.0;
}

}  // namespace vsa::control
