#pragma once
// Classical fixed-step 4th-order Runge–Kutta (the paper's integrator, Section 3).
#include <cstddef>

#include "vsa/core/state.hpp"

namespace vsa {

namespace detail {
// x + a·k on the first N entries; the rest are copied (they are constant when inactive).
template <std::size_t N = kStateSize>
inline StateVector axpy(const StateVector& x, double a, const StateVector& k) {
  StateVector r = x;
  for (std::size_t i = 0; i < N; ++i) r[i] = x[i] + a * k[i];
  return r;
}
}  // namespace detail

// Stage times of one step: t (stage 0), t + h/2 (stage 1, twice), t + h (stage 2).
enum class Rk4Stage { kStart = 0, kMid = 1, kEnd = 2 };

// One step of size h from (t, x); f(stage, t, x) → ẋ. Knowing the stage lets the caller evaluate
// time-dependent inputs once per distinct stage time. Only the first N states are integrated: the
// plant's stiffness-chain states come last and stay constant when the chain is off.
template <std::size_t N = kStateSize, class F>
inline StateVector rk4_step_staged(F&& f, double t, const StateVector& x, double h) {
  static_assert(N <= kStateSize);
  const StateVector k1 = f(Rk4Stage::kStart, t, x);
  const StateVector k2 = f(Rk4Stage::kMid, t + 0.5 * h, detail::axpy<N>(x, 0.5 * h, k1));
  const StateVector k3 = f(Rk4Stage::kMid, t + 0.5 * h, detail::axpy<N>(x, 0.5 * h, k2));
  const StateVector k4 = f(Rk4Stage::kEnd, t + h, detail::axpy<N>(x, h, k3));
  StateVector r = x;
  const double w = h / 6.0;
  for (std::size_t i = 0; i < N; ++i) {
    r[i] = x[i] + w * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  }
  return r;
}

// One step of size h from (t, x) with f(t, x) → ẋ.
template <class F>
inline StateVector rk4_step(F&& f, double t, const StateVector& x, double h) {
  return rk4_step_staged([&f](Rk4Stage, double time, const StateVector& s) { return f(time, s); },
                         t, x, h);
}

}  // namespace vsa
