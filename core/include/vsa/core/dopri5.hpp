#pragma once
// Dormand–Prince 5(4) embedded Runge–Kutta step with FSAL, for error-controlled integration.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vsa/core/state.hpp"

namespace vsa {

struct Dopri5Result {
  StateVector x;       // 5th-order solution at t + h
  StateVector f_end;   // f(t + h, x): the next step's first stage (FSAL)
  double error = 0.0;  // max_i |err_i| / (atol + rtol·max(|x_i|, |x_new_i|)); accept when ≤ 1
};

// One trial step of size h from (t, x) with k1 = f(t, x) already known.
template <class F>
inline Dopri5Result dopri5_step(F&& f, double t, const StateVector& x, const StateVector& k1,
                                double h, double rtol, double atol) {
  constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                   a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187,
                   a53 = 64448.0 / 6561, a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33,
                   a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656, b1 = 35.0 / 384,
                   b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  // b − b̂ (5th minus 4th order weights).
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  StateVector y;
  auto stage = [&](auto&& combine) {
    for (std::size_t i = 0; i < kStateSize; ++i) y[i] = x[i] + h * combine(i);
    return y;
  };
  const StateVector k2 = f(t + h / 5, stage([&](std::size_t i) { return a21 * k1[i]; }));
  const StateVector k3 =
      f(t + 3 * h / 10, stage([&](std::size_t i) { return a31 * k1[i] + a32 * k2[i]; }));
  const StateVector k4 = f(
      t + 4 * h / 5, stage([&](std::size_t i) { return a41 * k1[i] + a42 * k2[i] + a43 * k3[i]; }));
  const StateVector k5 = f(t + 8 * h / 9, stage([&](std::size_t i) {
                             return a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i];
                           }));
  const StateVector k6 =
      f(t + h, stage([&](std::size_t i) {
          return a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i];
        }));
  Dopri5Result r;
  for (std::size_t i = 0; i < kStateSize; ++i) {
    r.x[i] = x[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
  }
  r.f_end = f(t + h, r.x);
  for (std::size_t i = 0; i < kStateSize; ++i) {
    const double err =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * r.f_end[i]);
    const double scale = atol + rtol * std::max(std::abs(x[i]), std::abs(r.x[i]));
    r.error = std::max(r.error, std::abs(err) / scale);
  }
  return r;
}

// Cubic Hermite interpolation inside an accepted step [t0, t0 + h] from its end states and
// derivatives (FSAL gives f1 for free): third-order accurate, used for output instants only.
inline StateVector hermite(const StateVector& x0, const StateVector& f0, const StateVector& x1,
                           const StateVector& f1, double h, double s /* (t − t0)/h in [0, 1] */) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  StateVector r;
  for (std::size_t i = 0; i < kStateSize; ++i) {
    r[i] = h00 * x0[i] + h10 * h * f0[i] + h01 * x1[i] + h11 * h * f1[i];
  }
  return r;
}

// Step-size factor for the next trial after an error of `error` (order-5 controller, safety 0.9).
inline double dopri5_factor(double error) {
  if (error == 0.0) return 5.0;
  return std::clamp(0.9 * std::pow(error, -0.2), 0.2, 5.0);
}

}  // namespace vsa
