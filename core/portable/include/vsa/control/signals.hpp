#pragma once
// What goes into and out of a control law at one control instant: plain data, the same on the
// host (vsa::Simulation, the bench loop) and on the rig's processor.

namespace vsa::control {

// What the sensors report at one control instant (rig encoders or the simulated sensor model).
struct Measurement {
  double t = 0.0;         // s
  double theta = 0.0;     // rad, load encoder
  double omega = 0.0;     // rad/s
  double theta_pm = 0.0;  // rad, position-motor encoder
  double omega_pm = 0.0;  // rad/s
  double theta1 = 0.0;    // rad, stiffness-chain angle (for a chain-driven K)
};

// Desired load trajectory at one instant with its analytic derivatives (needed by Eq. 22–24).
struct ReferenceSample {
  double theta_d = 0.0;    // rad
  double dtheta_d = 0.0;   // rad/s
  double ddtheta_d = 0.0;  // rad/s²
};

// The controller's internal terms worth plotting (NaN-free; zero where a law has no such term).
struct ControlTerms {
  double e1 = 0.0;         // rad, θ − θd (Eq. 20)
  double s1 = 0.0;         // rad/s, ė1 + kp1·e1 (Eq. 21)
  double T_d_hat = 0.0;    // N·m, observer estimate T̂d (Eq. 9)
  double T_a_star = 0.0;   // N·m, desired transmission torque (Eq. 24)
  double theta_pmv = 0.0;  // rad, virtual motor angle (Eq. 28)
  double switching = 0.0;  // N·m, η1·sgn(s1) (or its boundary-layer version)
};

struct Command {
  double T_pm = 0.0;  // N·m, position-motor torque after the torque limit
  double T_sm = 0.0;  // N·m, stiffness-motor torque
  bool saturated = false;
  ControlTerms terms{};
};

}  // namespace vsa::control
