#pragma once
// Theory against experiment (the paper's Figure 12): simulate the reference and gains of a bench
// log with the core and line the simulation up with the log's armed rows, with the residual.
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/log.hpp"

namespace vsa::hw {

struct Overlay {
  std::vector<double> t;          // s since arming (the log's "t" column)
  std::vector<double> theta_rig;  // rad, measured
  std::vector<double> theta_sim;  // rad, simulated at the same instants
  std::vector<double> residual;   // rad, rig − simulation
  double rms = 0.0;               // rad
  double max_abs = 0.0;           // rad
};

// Runs `scenario` (its controller, reference and plant; the loop sampled at the log's mean
// period, the duration that of the log) and compares θ. Throws std::runtime_error if the log has
// no armed rows or lacks the columns; ScenarioError / DivergenceError from the core.
Overlay overlay_simulation(const BenchLog& log, const Scenario& scenario);

}  // namespace vsa::hw
