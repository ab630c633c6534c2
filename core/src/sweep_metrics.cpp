#include "vsa/core/sweep_metrics.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "vsa/core/sweep_spec.hpp"

namespace vsa::sweep {

namespace {

using enum MetricNeeds;

// The leaves of RunSummary::result() (docs/scenarios.md, "Summary"), peaks as "<column>.<leaf>".
constexpr std::array kMetrics = {
    Metric{"rms_e1", "/tracking/rms_e1", kClosedLoop, "rad"},
    Metric{"max_abs_e1", "/tracking/max_abs_e1", kClosedLoop, "rad"},
    Metric{"max_rel_e1_pct", "/tracking/max_rel_e1_pct", kClosedLoop, "%"},
    Metric{"chattering_Nm_per_s", "/tracking/chattering_Nm_per_s", kClosedLoop, "N·m/s"},
    Metric{"rms_observer_error_Nm", "/tracking/rms_observer_error_Nm", kClosedLoop, "N·m"},
    Metric{"response_time_s", "/step/response_time_s", kStep, "s"},
    Metric{"stationary_error_pct", "/step/stationary_error_pct", kStep, "%"},
    Metric{"overshoot_pct", "/step/overshoot_pct", kStep, "%"},
    Metric{"settled", "/step/settled", kStep, ""},
    Metric{"theta.max", "/theta/max", kAny, "rad"},
    Metric{"theta.min", "/theta/min", kAny, "rad"},
    Metric{"theta_pm.max", "/theta_pm/max", kAny, "rad"},
    Metric{"theta_pm.min", "/theta_pm/min", kAny, "rad"},
    Metric{"omega.max", "/omega/max", kAny, "rad/s"},
    Metric{"omega.min", "/omega/min", kAny, "rad/s"},
    Metric{"T_pm.max", "/T_pm/max", kAny, "N·m"},
    Metric{"T_pm.min", "/T_pm/min", kAny, "N·m"},
};

const Metric* find_metric(std::string_view name) {
  const auto it = std::find_if(kMetrics.begin(), kMetrics.end(),
                               [&](const Metric& m) { return m.name == name; });
  return it == kMetrics.end() ? nullptr : &*it;
}

bool is_step(const Scenario& s) {
  return s.closed_loop() && s.reference.type == Reference::Type::kStep;
}

}  // namespace

std::span<const Metric> metric_table() {
  return kMetrics;
}

std::string metric_names_text() {
  std::string text;
  for (const Metric& m : kMetrics) text += (text.empty() ? "" : ", ") + std::string(m.name);
  return text;
}

std::vector<std::string> default_metrics(const Scenario& base) {
  if (base.closed_loop()) return {"rms_e1", "max_abs_e1", "chattering_Nm_per_s"};
  return {"theta.max", "theta.min"};
}

void check_metrics(const std::vector<std::string>& names, const Scenario& base) {
  if (names.empty())
    throw SpecError("--metrics: no metric named (known: " + metric_names_text() + ")");
  std::set<std::string> seen;
  for (const std::string& name : names) {
    const Metric* m = find_metric(name);
    if (m == nullptr) {
      throw SpecError("--metrics: unknown metric '" + name + "' (known: " + metric_names_text() +
                      ")");
    }
    if (!seen.insert(name).second) throw SpecError("--metrics: '" + name + "' is named twice");
    if (m->needs == kClosedLoop && !base.closed_loop()) {
      throw SpecError("--metrics: '" + name + "' needs a closed-loop scenario (controller.type)");
    }
    if (m->needs == kStep && !is_step(base)) {
      throw SpecError("--metrics: '" + name +
                      "' needs a closed-loop step reference (reference.type step)");
    }
  }
}

std::string metric_text(const nlohmann::json& summary, std::string_view name) {
  const Metric* m = find_metric(name);
  const nlohmann::json& v = summary.at(nlohmann::json::json_pointer(std::string(m->pointer)));
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return number_text(v.get<double>());
}

}  // namespace vsa::sweep
