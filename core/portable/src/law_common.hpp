#pragma once
// Pieces shared by the control laws (private to core/portable/src).
#include <algorithm>
#include <cmath>

#include "vsa/control/gains.hpp"
#include "vsa/control/signals.hpp"

namespace vsa::control::detail {

// η1·sgn(s1), or the boundary-layer versions sat(s1/φ) and tanh(s1/φ).
inline double switching_term(const ControllerGains& g, double s1) {
  switch (g.switching) {
    case SwitchingFunction::kSign:
      return g.eta1 * static_cast<double>((s1 > 0.0) - (s1 < 0.0));
    case SwitchingFunction::kSat:
      return g.eta1 * std::clamp(s1 / g.boundary_layer, -1.0, 1.0);
    case SwitchingFunction::kTanh:
      return g.eta1 * std::tanh(s1 / g.boundary_layer);
  }
  return 0.0;
}

// Applies the |T_pm| limit (0 = none) and records whether it bit.
inline void limit_torque(const ControllerGains& g, Command& c) {
  if (g.torque_limit_Nm > 0.0 && std::abs(c.T_pm) > g.torque_limit_Nm) {
    c.T_pm = std::copysign(g.torque_limit_Nm, c.T_pm);
    c.saturated = true;
  }
}

}  // namespace vsa::control::detail
