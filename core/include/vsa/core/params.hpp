#pragma once
// Physical parameters of the two-inertia VSA (Eq. 1, Eq. 3, Table 1). Values are SI.
// Defaults are Table 1 where the paper gives a value; docs/model.md gives the reason for the
// others.

namespace vsa {

struct PlantParams {
  // Load side (lower leg).
  // kg·m², load inertia (not in the paper: a 0.2212 kg rod of 0.5 m about its end; docs/model.md)
  double J = 1.8433e-2;
  double C = 5e-3;    // N·m·s/rad, load damping (not in the paper)
  double m = 0.2212;  // kg, mass of the lower leg (Table 1)
  double g = 9.81;    // m/s²
  double L1 = 0.25;   // m, axis to centre of mass (not in the paper: half the 0.5 m rod)
  // Position-motor chain.
  double J_pm = 5.2736e-5;  // kg·m² (Table 1)
  double C_pm = 4.5e-2;     // N·m·s/rad (Table 1)
  double K_a = 1.3752e4;    // N·m/rad, transmission stiffness (Table 1)
  double C_a = 0.3;         // N·m·s/rad, transmission damping (Table 1)
  // Stiffness-motor chain (not in the paper; see docs/model.md).
  double J_sm = 5.2736e-5;  // kg·m², same motor type as the position motor
  double C_sm = 4.5e-2;     // N·m·s/rad
  double K_a1 = 1.3752e4;   // N·m/rad
  double C_a1 = 0.3;        // N·m·s/rad
  double J_1 = 1.0e-5;      // kg·m², ball screw
  double C_1 = 1.0e-2;      // N·m·s/rad
};

// LuGre friction on the load, Eq. 3 (Table 1).
struct FrictionParams {
  bool enabled = true;
  double delta0 = 2600;    // N·m/rad, bristle stiffness δ0
  double delta1 = 0.6;     // N·m·s/rad, bristle damping δ1
  double delta2 = 0.0176;  // N·m·s/rad, viscous coefficient δ2
  double T_c = 0.28;       // N·m, Coulomb torque T_c1
  double T_s = 0.34;       // N·m, static torque T_s1
  double v_s = 0.001;      // rad/s, Stribeck velocity θ̇_s
};

// The stiffness-motor chain of Eq. 1 (rows 3, 4 and 6). Off when the stiffness is prescribed.
struct StiffnessChainParams {
  bool enabled = false;
  double T_r = 0.0;  // N·m, constant disturbance on the ball screw
};

}  // namespace vsa
