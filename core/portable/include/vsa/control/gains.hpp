#pragma once
// The gains of the three laws and their validation: ranges and the LMI of Eq. 18. A rig refuses
// gains by the same rules as the simulation: validate_gains() returns an error code and the gain
// it concerns (the host turns them into text, vsa::validate_gains).

// The gains and their enums are declared in vsa itself, the host's and the rig's one vocabulary:
// argument-dependent lookup then finds the host's throwing vsa::validate_gains(gains) without
// also finding control::validate_gains (same parameters, another return type: ambiguous).
namespace vsa {

enum class ControllerType { kNone, kPd, kSmc, kDobSmc };
enum class SwitchingFunction { kSign, kSat, kTanh };

struct ControllerGains {
  ControllerType type = ControllerType::kDobSmc;
  double kp1 = 1500.0;  // 1/s, sliding-surface slope (Eq. 21)
  double kp2 = 50.0;    // N·m·s/rad, reaching gain (Eq. 24)
  double eta1 = 0.1;    // N·m, switching gain η1
  double X = 3.9;       // observer matrix X (Eq. 10, 11), scalar here
  double xi = 0.5;      // bound ξ on ‖J̇‖ (Eq. 18)
  double Omega = 0.1;   // Ω of Eq. 18
  SwitchingFunction switching = SwitchingFunction::kSign;
  double boundary_layer = 0.01;  // rad/s, φ for sat(s1/φ) or tanh(s1/φ)
  double Kp = 400.0;             // N·m/rad, PD proportional gain
  double Kd = 4.0;               // N·m·s/rad, PD derivative gain
  double torque_limit_Nm = 0.0;  // |T_pm| limit, 0 = none
};

}  // namespace vsa

namespace vsa::control {

enum class GainError {
  kOk,
  kNotPositive,    // must be a finite number > 0
  kNegative,       // must be a finite number >= 0 (NaN and ±∞ included)
  kLmiNoSolution,  // ξ·Ω > 1: Eq. 18 has no X at all (field: Omega)
  kLmiInfeasible,  // X outside the feasible range of Eq. 18 (field: X)
  kNoLaw,          // type kNone given to a controller (a scenario may have no controller)
};

enum class GainField {
  kNone,
  kType,
  kKp1,
  kKp2,
  kEta1,
  kX,
  kXi,
  kOmega,
  kBoundaryLayer,
  kKp,
  kKd,
  kTorqueLimit,
};

struct GainStatus {
  GainError error = GainError::kOk;
  GainField field = GainField::kNone;
  bool ok() const { return error == GainError::kOk; }
};

// The first gain of `g` (in the order above, the torque limit first) that its law cannot use.
// Gains a law does not read are not checked: PD ignores the SMC gains and vice versa.
GainStatus validate_gains(const ControllerGains& g);

// The field's name as in the scenario keys ("kp1", "Omega", …; "type" for kType, "" for kNone).
const char* gain_name(GainField field);
// The value of a numeric field (0 for kNone and kType).
double gain_value(const ControllerGains& g, GainField field);

}  // namespace vsa::control
