#pragma once
// Before arming, the host simulates the scenario's sampled loop at the bench's actual rate, with
// the host's torque limit, and refuses gains that diverge or saturate
// (docs/protocol.md, "What the host checks"). The fast integrator setting keeps it to tens of ms.
#include <string>

#include "vsa/core/scenario.hpp"

namespace vsa::hw {

struct BenchLimits;

struct GainCheck {
  bool passed = false;
  std::string verdict;              // one line: why refused, or the figures that passed
  double rate_hz = 0.0;             // the control rate simulated
  double simulated_s = 0.0;         // s of the run simulated
  double saturated_fraction = 0.0;  // control instants at the torque limit
  double max_abs_e1_rad = 0.0;      // largest tracking error
};

// Saturated in more than this fraction of the control instants: refused.
inline constexpr double kMaxSaturatedFraction = 0.2;
// At most this much of the scenario is simulated (its first seconds hold the transients).
inline constexpr double kGainCheckSeconds = 2.0;

// `scenario` must be closed loop; its controller and reference are what the bench will run.
GainCheck check_gains_at_rate(const Scenario& scenario, double rate_hz, const BenchLimits& limits);

}  // namespace vsa::hw
