#pragma once
// θ̇ from encoder counts (issue 12): a real encoder gives angles only, so the rig core estimates
// θ̇ with this; it lives in the control core so that a simulated loop can use the same one. Backward
// difference of the counts over the measured sample interval, then a first-order low-pass with time
// constant τ = 1/(2π f_c), discretised by backward Euler (α = Δt/(τ + Δt), no exp() on the rig):
//
//   ω_raw[k] = q·(n[k] − n[k−1]) / Δt[k]        q = rad per count, Δt from the µs clock
//   ω̂[k]    = ω̂[k−1] + α[k]·(ω_raw[k] − ω̂[k−1])
//
// At low frequency ω̂ lags the true θ̇ by Δt/2 (the difference) + τ (the filter); a ramp is
// tracked with no steady-state error. Quantisation noise is at most √2·q/(√12·Δt)·√(α/(2−α))
// (white; successive errors are in fact correlated, so less). Numbers at the defaults are in
// docs/porting.md. Freestanding: no heap, no exceptions, nothing but arithmetic.
#include <cstdint>

namespace vsa::control {

inline constexpr double kDefaultVelocityCutoff_Hz = 500.0;

class VelocityEstimator {
 public:
  // rad_per_count: the encoder's resolution q; cutoff_Hz: f_c of the low-pass (> 0).
  VelocityEstimator(double rad_per_count, double cutoff_Hz);

  // A new sample: n counts at t_us (the port's clock; wraps handled). The first sample only
  // primes the estimator (ω̂ = 0); a sample at the same instant as the last one changes nothing.
  double update(std::int64_t counts, std::uint32_t t_us);
  double value_rad_s() const { return omega_; }
  void reset() { primed_ = false, omega_ = 0.0; }

 private:
  double q_;
  double tau_s_;
  bool primed_ = false;
  std::int64_t last_counts_ = 0;
  std::uint32_t last_us_ = 0;
  double omega_ = 0.0;
};

}  // namespace vsa::control
