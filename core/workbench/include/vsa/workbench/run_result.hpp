#pragma once
// One simulated run of the workbench: a study variant, the live run or the pinned reference.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/workbench/trace_store.hpp"

namespace vsa::workbench {

struct RunResult {
  std::string label;
  // The run's samples: its envelope, and the raw samples in memory or in a temporary file for a
  // long run (a study recorded at every step). Copies of the result share them.
  TraceStore samples;
  std::string error;  // empty when the run completed
  // vsa::summarize of the run, made where the run was (on a study thread), so that the view does
  // not scan the samples again; null when not made.
  nlohmann::json summary = nullptr;
};

// One column of the metrics: a run's label and its vsa::summarize.
struct MetricsColumn {
  std::string label;
  nlohmann::json summary;
};

}  // namespace vsa::workbench
