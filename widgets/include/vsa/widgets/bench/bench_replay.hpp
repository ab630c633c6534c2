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

// Reads `csv` and its sidecar (<csv>.json, for the scenario) and simulates the scenario over it.
// Throws std::runtime_error (the file, a column, the sidecar) or what the core throws.
BenchReplay load_bench_replay(const std::string& csv);

}  // namespace vsa::widgets
