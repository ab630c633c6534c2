#pragma once
// Run metrics. The paper does not define how it measured Table 2; the definitions here are
// documented in docs/model.md ("Metrics") and tested against textbook responses.
#include <span>
#include <vector>

#include "vsa/core/sample.hpp"

namespace vsa {

struct StepMetrics {
  double response_time_s = 0.0;       // from the step until |y − target| stays ≤ band·|Δ|
  double stationary_error_pct = 0.0;  // |mean(y over the last 10 %) − target| / |Δ| · 100
  double overshoot_pct = 0.0;         // max(0, largest excursion beyond target) / |Δ| · 100
  bool settled = false;               // false when y never stays within the band
};

// t and y sampled at increasing times; the step of size Δ = target − initial happens at t_step.
StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double t_step,
                         double initial, double target, double band_fraction = 0.02);

struct TrackingMetrics {
  double rms_e1 = 0.0;               // rad, after t_skip
  double max_abs_e1 = 0.0;           // rad, after t_skip
  double max_rel_e1_pct = 0.0;       // max |e1| / max |θd| · 100, after t_skip
  double chattering_Nm_per_s = 0.0;  // total variation of T_pm per second, after t_skip
  double rms_observer_error = 0.0;   // N·m, RMS of T̂d − T_d after t_skip
};

// Tracking metrics of a closed-loop run, ignoring the start-up transient before t_skip (s).
TrackingMetrics tracking_metrics(std::span<const Sample> samples, double t_skip);

// Σ|ΔT_pm| / (t_end − t_skip): how busy the motor torque is, in N·m/s.
double chattering_index(std::span<const Sample> samples, double t_skip);

}  // namespace vsa
