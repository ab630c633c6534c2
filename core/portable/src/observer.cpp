#include "vsa/control/observer.hpp"

#include <cmath>

namespace vsa::control {

void DisturbanceObserver::set_gain(double X, double J) {
  X_ = X;
  L1_ = 1.0 / (X * J);  // Eq. 10: L1 = X⁻¹·J⁻¹
  cached_dt_ = -1.0;
}

void DisturbanceObserver::advance(double omega, double u, double dt) {
  const double p1 = omega / X_;  // Eq. 11
  if (!initialised_) {
    z1_ = p1;  // T̂d(0) = 0
    initialised_ = true;
  }
  if (dt != cached_dt_) {
    decay_ = std::exp(-L1_ * dt);
    cached_dt_ = dt;
  }
  // Eq. 9: ż1 = −L1·(z1 − p1) + L1·u  ⇒  z1⁺ = (p1 + u) + (z1 − p1 − u)·e^{−L1·dt}
  const double target = p1 + u;
  z1_ = target + (z1_ - target) * decay_;
}

}  // namespace vsa::control
