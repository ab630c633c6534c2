#pragma once
// The nominal model the model-based laws use (Eq. 24, 29).
#include "vsa/control/stiffness.hpp"

namespace vsa::control {

// A copy of the plant's parameters by default (Table 1).
struct ControllerModel {
  double J = 1.8433e-2, C = 5e-3;     // kg·m², N·m·s/rad
  double mgL = 0.2212 * 9.81 * 0.25;  // N·m, m·g·L1 (0 when gravity compensation is off)
  double K_a = 1.3752e4, C_a = 0.3;   // N·m/rad, N·m·s/rad
  double J_pm = 5.2736e-5, C_pm = 4.5e-2;
  StiffnessProfile stiffness = StiffnessProfile::constant(100.0);  // for T_vs in Eq. 24
};

}  // namespace vsa::control
