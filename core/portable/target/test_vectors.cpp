// The control core's test vectors (issue 12): a fixed set of measurements, references and gains
// run through control::Controller (PD, SMC, DOB-SMC, the three switching functions, law switches,
// refused gains) and control::VelocityEstimator, every result printed with 17 significant digits.
// The same source is built for the host and for the Cortex-M7 (core/portable/target/); CTest
// vsa_control_target_vectors compares the two outputs (compare_vectors.sh).
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "vsa/control/controller.hpp"
#include "vsa/control/reference.hpp"
#include "vsa/control/velocity_estimator.hpp"

namespace {

using vsa::ControllerGains;
using vsa::ControllerType;
using vsa::SwitchingFunction;
using namespace vsa::control;

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod_s = 1e-4;  // 10 kHz
constexpr int kSteps = 300;

// Inputs the same to the last bit on every platform: polynomials in t (no libm, and this file is
// built with -ffp-contract=off), near the paper's start of motion with a twist and an error that
// vary, so that every term of the laws is exercised (the observer integrates, s1 changes sign).
Measurement measurement(double t) {
  Measurement y;
  y.t = t;
  y.theta = 7.6 * t * t - 40.0 * t * t * t + 3e-3 * t;
  y.omega = 15.2 * t - 120.0 * t * t + 3e-3;
  y.theta_pm = y.theta + 5e-3 - 0.2 * t;
  y.omega_pm = y.omega - 0.2;
  y.theta1 = 0.5 + 0.1 * t;
  return y;
}
// The paper's θd = A·(1 − cos 2πt) by its Taylor series to t⁴ (exact to 1e-9 rad over 30 ms).
ReferenceSample reference_at(double t) {
  const double A = 0.3839724354387525, w2 = 4.0 * kPi * kPi;
  ReferenceSample r;
  r.theta_d = A * (w2 * t * t / 2.0 - w2 * w2 * t * t * t * t / 24.0);
  r.dtheta_d = A * (w2 * t - w2 * w2 * t * t * t / 6.0);
  r.ddtheta_d = A * (w2 - w2 * w2 * t * t / 2.0);
  return r;
}

void print_command(const char* name, int k, const Command& c) {
  std::printf("%s %d %.17g %.17g %d %.17g %.17g %.17g %.17g %.17g %.17g\n", name, k, c.T_pm, c.T_sm,
              c.saturated ? 1 : 0, c.terms.e1, c.terms.s1, c.terms.T_d_hat, c.terms.T_a_star,
              c.terms.theta_pmv, c.terms.switching);
}

void print_status(const char* name, const GainStatus& s) {
  std::printf("%s status %d %d %s\n", name, static_cast<int>(s.error), static_cast<int>(s.field),
              gain_name(s.field));
}

// kSteps control periods of one law; `switch_at` (if ≥ 0) installs `next` at that step.
void run_case(const char* name, const ControllerModel& model, const ControllerGains& gains,
              int switch_at = -1, const ControllerGains& next = {}) {
  Controller c(model);
  print_status(name, c.set_gains(gains));
  for (int k = 0; k < kSteps; ++k) {
    if (k == switch_at) print_status(name, c.set_gains(next));
    const double t = k * kPeriod_s;
    print_command(name, k, c.update(measurement(t), reference_at(t), kPeriod_s));
  }
}

ControllerGains gains_of(ControllerType type, SwitchingFunction sw = SwitchingFunction::kSign) {
  ControllerGains g;
  g.type = type;
  g.switching = sw;
  return g;
}

void laws() {
  ControllerModel constant_k;
  ControllerModel mechanism;
  mechanism.stiffness =
      StiffnessProfile::mechanism(MechanismGeometry{}, StiffnessDrive::kLoadAngle);
  ControllerModel sine;
  sine.stiffness = StiffnessProfile::sine(100.0, 50.0, 0.5, 0.0);
  run_case("pd", constant_k, gains_of(ControllerType::kPd));
  run_case("smc", constant_k, gains_of(ControllerType::kSmc));
  run_case("dob_smc", constant_k, gains_of(ControllerType::kDobSmc));
  run_case("dob_smc_mechanism", mechanism, gains_of(ControllerType::kDobSmc));
  run_case("dob_smc_sine_sat", sine, gains_of(ControllerType::kDobSmc, SwitchingFunction::kSat));
  run_case("smc_tanh", mechanism, gains_of(ControllerType::kSmc, SwitchingFunction::kTanh));
  ControllerGains limited = gains_of(ControllerType::kDobSmc);
  limited.torque_limit_Nm = 20.0;
  run_case("dob_smc_limited", mechanism, limited);
  // Law switches: another type resets the observer, the same type (new gains) keeps it.
  run_case("switch_to_smc", constant_k, gains_of(ControllerType::kDobSmc), 150,
           gains_of(ControllerType::kSmc));
  ControllerGains retuned = gains_of(ControllerType::kDobSmc);
  retuned.kp1 = 1200.0;
  retuned.X = 2.0;
  run_case("retune_dob_smc", constant_k, gains_of(ControllerType::kDobSmc), 150, retuned);
  // A refused change keeps the running law and gains.
  ControllerGains bad = gains_of(ControllerType::kDobSmc);
  bad.X = 5.0;
  run_case("refused_keeps", constant_k, gains_of(ControllerType::kDobSmc), 150, bad);
}

// Every refusal code of validate_gains, and kNoLaw from set_gains.
void refusals() {
  ControllerGains g;
  g = gains_of(ControllerType::kDobSmc);
  g.torque_limit_Nm = -1.0;
  print_status("refuse_torque_limit", validate_gains(g));
  g = gains_of(ControllerType::kPd);
  g.Kp = 0.0;
  print_status("refuse_Kp", validate_gains(g));
  g = gains_of(ControllerType::kPd);
  g.Kd = NAN;
  print_status("refuse_Kd", validate_gains(g));
  g = gains_of(ControllerType::kSmc);
  g.eta1 = -0.1;
  print_status("refuse_eta1", validate_gains(g));
  g = gains_of(ControllerType::kSmc, SwitchingFunction::kTanh);
  g.boundary_layer = 0.0;
  print_status("refuse_boundary_layer", validate_gains(g));
  g = gains_of(ControllerType::kDobSmc);
  g.Omega = 3.0;
  print_status("refuse_Omega", validate_gains(g));
  g = gains_of(ControllerType::kDobSmc);
  g.X = 3.95;
  print_status("refuse_X", validate_gains(g));
  g = gains_of(ControllerType::kDobSmc);
  g.X = 3.9493588689617924;  // the band's upper end, included
  print_status("accept_X_at_the_band", validate_gains(g));
  Controller c;
  print_status("refuse_none", c.set_gains(gains_of(ControllerType::kNone)));
}

// The core's reference (libm's sin and cos) over one period of the paper's sine.
void references() {
  const Reference reference;
  for (int k = 0; k < 100; ++k) {
    const ReferenceSample r = reference.sample(k * 0.01);
    std::printf("reference %d %.17g %.17g %.17g\n", k, r.theta_d, r.dtheta_d, r.ddtheta_d);
  }
}

// The rig's θ̇ estimator over a 17-bit encoder's counts at 10 kHz, with a µs clock that wraps.
void estimator() {
  const double q = 2.0 * kPi / 131072.0;
  VelocityEstimator e(q, kDefaultVelocityCutoff_Hz);
  std::uint32_t t_us = 0xFFFFFFFFu - 5000u;  // wraps after 50 periods
  for (int k = 0; k < kSteps; ++k, t_us += 100u) {
    const double t = k * kPeriod_s;
    const double theta = 12.0 * t - 150.0 * t * t;
    const auto counts = static_cast<std::int64_t>(std::llround(theta / q));
    std::printf("estimator %d %.17g\n", k, e.update(counts, t_us));
  }
}

}  // namespace

int main() {
  laws();
  refusals();
  references();
  estimator();
  std::printf("end\n");
  return 0;
}
