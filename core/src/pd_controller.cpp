#include "pd_controller.hpp"

#include "controller_common.hpp"

namespace vsa::detail {

Command PdController::update(const Measurement& y, const ReferenceSample& r, double /*dt*/) {
  Command c;
  c.terms.e1 = y.theta - r.theta_d;
  const double de1 = y.omega - r.dtheta_d;
  c.T_pm = -gains_.Kp * c.terms.e1 - gains_.Kd * de1;
  limit_torque(gains_, c);
  return c;
}

}  // namespace vsa::detail
