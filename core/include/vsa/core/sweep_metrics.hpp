#pragma once
// The metrics a sweep can report per point: the names `vsa-sim run --summary` already uses, read
// from the same RunSummary (vsa/core/report.hpp), so a sweep row and a run's summary agree.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"

namespace vsa::sweep {

enum class MetricNeeds { kAny, kClosedLoop, kStep };

struct Metric {
  std::string_view name;     // "rms_e1", "theta.max"
  std::string_view pointer;  // where RunSummary::result() has it: "/tracking/rms_e1"
  MetricNeeds needs = MetricNeeds::kAny;
  std::string_view unit;  // "rad", "N·m/s"…; empty for a flag (true/false)
};

std::span<const Metric> metric_table();
// "rms_e1, max_abs_e1, …": for messages and docs.
std::string metric_names_text();
// rms_e1, max_abs_e1, chattering_Nm_per_s in closed loop; theta.max, theta.min otherwise.
std::vector<std::string> default_metrics(const Scenario& base);
// Throws SpecError for an unknown name (listing the known ones), a name given twice, or a metric
// the base cannot have (tracking metrics of an open-loop run, step metrics without a step).
void check_metrics(const std::vector<std::string>& names, const Scenario& base);
// The metric's value in a summary as text (number_text for numbers, true/false for a flag).
std::string metric_text(const nlohmann::json& summary, std::string_view name);

}  // namespace vsa::sweep
