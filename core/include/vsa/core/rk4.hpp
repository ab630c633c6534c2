#pragma once
// Classical fixed-step 4th-order Runge–Kutta (the paper's integrator, Section 3).
#include <cstddef>

#include "vsa/core/state.hpp"

namespace vsa {

namespace detail {
inline StateVector axpy(const StateVector& x, double a, const StateVector& k) {
  StateVector r;
  for (std::size_t i = 0; i < kStateSize; ++i) r[i] = x[i] + a * k[i];
  return r;
}
}  // namespace detail

// One step of size h from (t, x). f(t, x) → ẋ is called four times, twice at t + h/2.
template <class F>
inline StateVector rk4_step(F&& f, double t, const StateVector& x, double h) {
  const StateVector k1 = f(t, x);
  const StateVector k2 = f(t + 0.5 * h, detail::axpy(x, 0.5 * h, k1));
  const StateVector k3 = f(t + 0.5 * h, detail::axpy(x, 0.5 * h, k2));
  const StateVector k4 = f(t + h, detail::axpy(x, h, k3));
  StateVector r;
  const double w = h / 6.0;
  for (std::size_t i = 0; i < kStateSize; ++i) {
    r[i] = x[i] + w * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  }
  return r;
}

}  // namespace vsa
