#include "law_common.hpp"
#include "vsa/control/laws.hpp"

namespace vsa::control {

Command pd_law(const ControllerGains& g, const Measurement& y, const ReferenceSample& r) {
  Command c;
  c.terms.e1 = y.theta - r.theta_d;
  const double de1 = y.omega - r.dtheta_d;
  c.T_pm = -g.Kp * c.terms.e1 - g.Kd * de1;
  detail::limit_torque(g, c);
  return c;
}

}  // namespace vsa::control
