#pragma once
// The exponentially convergent nonlinear disturbance observer of Eq. 9–11 (scalar load side):
//   ż1 = −L1·T̂d + L1·(T_a − C·θ̇ − G2 − T_vs),  T̂d = z1 − p1,  p1 = X⁻¹·θ̇,  L1 = X⁻¹·J⁻¹.
// No acceleration is measured: p1 absorbs the J·θ̈ term (Eq. 7, 11).

namespace vsa::control {

class DisturbanceObserver {
 public:
  DisturbanceObserver(double X, double J_kgm2) { set_gain(X, J_kgm2); }
  void set_gain(double X, double J_kgm2);
  void reset() { initialised_ = false; }

  // T̂d (N·m) for the current velocity θ̇ (rad/s), before this period's update (Eq. 9, 11).
  double estimate(double omega) const { return initialised_ ? z1_ - omega / X_ : 0.0; }

  // Advances z1 over dt (s) with the inputs held: the exact solution of the linear ODE for
  // constant p1 and u = T_a − C·θ̇ − G2 − T_vs (N·m), so the observer is stable for any dt.
  void advance(double omega, double u, double dt);

 private:
  double X_ = 1.0;
  double L1_ = 1.0;  // 1/(X·J), 1/s (Eq. 10)
  double z1_ = 0.0;
  bool initialised_ = false;
  double cached_dt_ = -1.0;
  double decay_ = 0.0;  // exp(−L1·dt)
};

}  // namespace vsa::control
