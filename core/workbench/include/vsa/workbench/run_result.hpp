#pragma once
// One simulated run of the workbench: a study variant, the live run or the pinned reference.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"

namespace vsa::workbench {

struct RunResult {
  std::string label;
  std::vector<Sample> samples;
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
