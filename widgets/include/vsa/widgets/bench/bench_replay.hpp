#pragma once
// A bench log opened again: the rig's armed rows as plot samples, and the simulation of the same
// scenario, reference and gains at the log's instants (theory against experiment, Figure 12).
// Qt-free; BenchPlot::showReplay draws it.
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/hardware/overlay.hpp"

namespace vsa::widgets {

struct BenchReplay {
  std::vector<Sample> rig;  // armed rows; T_cmd in Sample::T_pm, T_meas in Sample::T_a
  std::vector<Sample> sim;  // θ and e1 against the rig's θd; the other columns NaN
  hw::Overlay overlay;
};

// A value applied to the model by Identify… → Apply to model: the key (kIdentifiableKeys) and
// its estimate in the key's unit.
struct FittedValue {
  std::string key;
  double value = 0.0;
};

// Reads `csv` and its sidecar (<csv>.json, for the scenario) and simulates the scenario over it,
// with the `fitted` values in place of the sidecar's (the identified model against the rig).
// Throws std::runtime_error (the file, a column, the sidecar), std::logic_error for a key that
// is not a scenario key, or what the core throws (a fitted value out of its range).
BenchReplay load_bench_replay(const std::string& csv, const std::vector<FittedValue>& fitted = {});

}  // namespace vsa::widgets
