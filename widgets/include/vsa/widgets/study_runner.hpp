#pragma once
// A run as the plots and the Table 2 view show it: the model's workbench::RunResult with Qt
// strings. The study runs themselves are the model's (vsa/workbench/study_run.hpp).
#include <QString>
#include <nlohmann/json.hpp>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::widgets {

struct RunResult {
  QString label;
  std::vector<Sample> samples;
  QString error;                     // empty when the run completed
  nlohmann::json summary = nullptr;  // vsa::summarize of the run; null when not made
};

// The model's runs in the display form.
std::vector<RunResult> to_display(const std::vector<workbench::RunResult>& runs);

}  // namespace vsa::widgets
