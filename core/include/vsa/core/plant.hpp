#pragma once
// The two-inertia VSA plant, Eq. 1, as a pure function (t, state, input, model) → derivative.
#include <cmath>

#include "vsa/core/friction.hpp"
#include "vsa/core/params.hpp"
#include "vsa/core/state.hpp"
#include "vsa/core/stiffness.hpp"

namespace vsa {

// Everything that is constant during a step. Build with PlantModel::make so the derived
// constants (inverses, m·g·L1, the friction cut-off) always match the parameters.
struct PlantModel {
  PlantParams plant{};
  FrictionParams friction{};
  bool gravity = true;
  StiffnessProfile stiffness = StiffnessProfile::constant(100.0);
  StiffnessChainParams chain{};

  // Derived.
  double inv_J = 0.0, inv_J_pm = 0.0, inv_J_sm = 0.0, inv_J_1 = 0.0;
  double mgL = 0.0;  // N·m, m·g·L1
  LuGre lugre{};

  static PlantModel make(const PlantParams& plant, const FrictionParams& friction, bool gravity,
                         const StiffnessProfile& stiffness, const StiffnessChainParams& chain);
};

// Inputs that act on the plant during a step.
struct PlantInput {
  double T_pm = 0.0;  // N·m, position-motor torque
  double T_sm = 0.0;  // N·m, stiffness-motor torque
  double T_dd = 0.0;  // N·m, external disturbance on the load (part of T_d, opposes positive θ̇)
};

// The torques of Eq. 1 at one instant, for output and for the observer's "true" T_d.
struct PlantTorques {
  double K = 0.0;     // N·m/rad
  double T_a = 0.0;   // N·m, transmission torque into the load
  double T_vs = 0.0;  // N·m, elastic torque
  double T_f = 0.0;   // N·m, LuGre friction T_f1
  double T_g = 0.0;   // N·m, gravity m·g·L1·sin θ
  double T_d = 0.0;   // N·m, total disturbance T_dd + T_f1
  double T_a1 = 0.0;  // N·m, stiffness-chain transmission torque
};

// sin θ near an angle whose sine and cosine are known. Every RK4 stage state lies within
// |δ| = |θ − θ_n| of the step's start θ_n, and at the paper's step |δ| ≤ |θ̇|·h is a few µrad. For
// |δ| < 1e-5 the angle-addition formula with sin δ ≈ δ − δ³/6 and cos δ ≈ 1 − δ²/2 equals
// std::sin(θ) to rounding (the first dropped terms are below 1e-25 and 5e-22); beyond that it falls
// back to std::sin. docs/model.md, "Speed".
struct SineAnchor {
  static constexpr double kReach = 1e-5;  // rad
  double theta = 0.0;
  double sin_theta = 0.0;
  double cos_theta = 1.0;

  static SineAnchor at(double angle) { return {angle, std::sin(angle), std::cos(angle)}; }
  double sin(double angle) const {
    const double d = angle - theta;
    if (!(std::abs(d) < kReach)) return std::sin(angle);
    const double d2 = d * d;
    return sin_theta * (1.0 - 0.5 * d2) + cos_theta * d * (1.0 - d2 * (1.0 / 6.0));
  }
  // The anchor moved to `angle` by angle addition (exact sin and cos beyond kReach).
  SineAnchor moved_to(double angle) const {
    const double d = angle - theta;
    if (!(std::abs(d) < kReach)) return at(angle);
    const double d2 = d * d;
    const double cd = 1.0 - 0.5 * d2, sd = d * (1.0 - d2 * (1.0 / 6.0));
    return {angle, sin_theta * cd + cos_theta * sd, cos_theta * cd - sin_theta * sd};
  }
};

// Eq. 1:
//   J θ̈ + C θ̇ + m g L1 sin θ + T_d + T_vs = T_a,      T_a  = K_a(θ_pm − θ) + C_a(θ̇_pm − θ̇)
//   J_pm θ̈_pm + C_pm θ̇_pm + T_a = T_pm
//   J_sm θ̈_sm + C_sm θ̇_sm + T_a1 = T_sm,              T_a1 = K_a1(θ_sm − θ_1) + C_a1(θ̇_sm − θ̇_1)
//   J_1 θ̈_1 + C_1 θ̇_1 + T_r = T_a1
// with T_d = T_dd + T_f1 (Eq. 3) and T_vs = ∫₀^θ K dθ'.
// `anchor`, if given, only speeds up sin θ (see SineAnchor); the result does not depend on it.
template <bool kWantTorques = false>
inline StateVector plant_derivative(double t, const StateVector& x, const PlantInput& u,
                                    const PlantModel& m, PlantTorques* out = nullptr,
                                    const SineAnchor* anchor = nullptr) {
  const PlantParams& p = m.plant;
  const double theta = x[kTheta], omega = x[kOmega];
  const double T_a = p.K_a * (x[kThetaPm] - theta) + p.C_a * (x[kOmegaPm] - omega);
  const double T_vs = m.stiffness.elastic_torque(t, theta, x[kTheta1]);
  const double T_g =
      m.gravity ? m.mgL * (anchor != nullptr ? anchor->sin(theta) : std::sin(theta)) : 0.0;
  // The friction torque arrives last (its ż depends on a Stribeck test): it is added last, so the
  // rest of the load's balance is computed while it is under way.
  const double rest = T_a - p.C * omega - T_g - T_vs - u.T_dd;
  double dz = 0.0, T_f = 0.0;
  if (m.friction.enabled) {
    const LuGreRate f = m.lugre.rate(omega, x[kZ]);
    dz = f.dz;
    T_f = f.torque_Nm;
  }

  StateVector dx{};
  dx[kTheta] = omega;
  dx[kOmega] = (rest - T_f) * m.inv_J;
  dx[kThetaPm] = x[kOmegaPm];
  dx[kOmegaPm] = (u.T_pm - p.C_pm * x[kOmegaPm] - T_a) * m.inv_J_pm;
  dx[kZ] = dz;
  double T_a1 = 0.0;
  if (m.chain.enabled) {
    T_a1 = p.K_a1 * (x[kThetaSm] - x[kTheta1]) + p.C_a1 * (x[kOmegaSm] - x[kOmega1]);
    dx[kThetaSm] = x[kOmegaSm];
    dx[kOmegaSm] = (u.T_sm - p.C_sm * x[kOmegaSm] - T_a1) * m.inv_J_sm;
    dx[kTheta1] = x[kOmega1];
    dx[kOmega1] = (T_a1 - p.C_1 * x[kOmega1] - m.chain.T_r) * m.inv_J_1;
  }
  if constexpr (kWantTorques) {
    if (out != nullptr) {
      *out = PlantTorques{
          m.stiffness.stiffness(t, theta, x[kTheta1]), T_a, T_vs, T_f, T_g, u.T_dd + T_f, T_a1};
    }
  }
  return dx;
}

// The torques of Eq. 1 at (t, x, u), for logging and plots.
PlantTorques plant_torques(double t, const StateVector& x, const PlantInput& u,
                           const PlantModel& m);

// Total mechanical energy (J): kinetic + elastic (transmissions and T_vs) + gravity potential.
double mechanical_energy(const StateVector& x, const PlantModel& m);

}  // namespace vsa
