#include <cmath>

#include "law_common.hpp"
#include "vsa/control/laws.hpp"

namespace vsa::control {

Command smc_law(const ControllerGains& g, const ControllerModel& m, DisturbanceObserver* observer,
                const Measurement& y, const ReferenceSample& r, double dt) {
  const double kp1 = g.kp1;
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
  k.T_d_hat = observer != nullptr ? observer->estimate(y.omega) : 0.0;
  k.switching = detail::switching_term(g, k.s1);
  // Eq. 24
  k.T_a_star = m.J * dde2 + m.C * de2 + G2 + k.T_d_hat + T_vs - g.kp2 * k.s1 - k.switching;
  // Eq. 28, static inversion of the transmission (C_a/K_a ≈ 22 µs is far below the loop's scales).
  k.theta_pmv = y.theta + k.T_a_star / m.K_a;
  // Eq. 29: T_pm = T_a* + J_pm·θ̈_pmv + C_pm·θ̇_pmv with θ̇_pmv ≈ ė2, θ̈_pmv ≈ ë2 (docs/model.md).
  c.T_pm = k.T_a_star + m.J_pm * dde2 + m.C_pm * de2;
  detail::limit_torque(g, c);
  // Eq. 9: the observer's input u = T_a − C·θ̇ − G2 − T_vs.
  if (observer != nullptr) observer->advance(y.omega, T_a - m.C * y.omega - G2 - T_vs, dt);
  return c;
}

}  // namespace vsa::control
