#include "smc_controller.hpp"

#include <cmath>

#include "controller_common.hpp"

namespace vsa::detail {

SmcController::SmcController(const ControllerGains& g, const ControllerModel& m, bool with_observer)
    : gains_(g), model_(m), with_observer_(with_observer), observer_(g.X, m.J) {}

void SmcController::set_gains(const ControllerGains& g) {
  gains_ = g;
  observer_.set_gain(g.X, model_.J);
}

void SmcController::set_model(const ControllerModel& m) {
  model_ = m;
  observer_.set_gain(gains_.X, m.J);
}

Command SmcController::update(const Measurement& y, const ReferenceSample& r, double dt) {
  const ControllerModel& m = model_;
  const double kp1 = gains_.kp1;
  Command c;
  ControlTerms& k = c.terms;
  k.e1 = y.theta - r.theta_d;  // Eq. 20
  const double de1 = y.omega - r.dtheta_d;
  k.s1 = de1 + kp1 * k.e1;                     // Eq. 21
  const double de2 = r.dtheta_d - kp1 * k.e1;  // Eq. 22: ė2 = θ̇d − kp1·e1
  const double dde2 = r.ddtheta_d - kp1 * de1;
  const double G2 = m.mgL * std::sin(y.theta);
  const double T_vs = m.stiffness.elastic_torque(y.t, y.theta, y.theta1);
  // Transmission torque from the two encoders: T_a = K_a(θ_pm − θ) + C_a(θ̇_pm − θ̇).
  const double T_a = m.K_a * (y.theta_pm - y.theta) + m.C_a * (y.omega_pm - y.omega);
  k.T_d_hat = with_observer_ ? observer_.estimate(y.omega) : 0.0;
  k.switching = switching_term(gains_, k.s1);
  // Eq. 24
  k.T_a_star = m.J * dde2 + m.C * de2 + G2 + k.T_d_hat + T_vs - gains_.kp2 * k.s1 - k.switching;
  // Eq. 28, static inversion of the transmission (C_a/K_a ≈ 22 µs is far below the loop's scales).
  k.theta_pmv = y.theta + k.T_a_star / m.K_a;
  // Eq. 29: T_pm = T_a* + J_pm·θ̈_pmv + C_pm·θ̇_pmv with θ̇_pmv ≈ ė2, θ̈_pmv ≈ ë2 (docs/model.md).
  c.T_pm = k.T_a_star + m.J_pm * dde2 + m.C_pm * de2;
  limit_torque(gains_, c);
  if (with_observer_) observer_.advance(y.omega, T_a - m.C * y.omega - G2 - T_vs, dt);
  return c;
}

}  // namespace vsa::detail
