#include "vsa/core/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "vsa/core/metrics.hpp"

namespace vsa {

void write_csv_header(std::ostream& out, bool closed_loop, bool with_variant) {
  if (with_variant) out << "variant,";
  for (std::size_t i = 0; i < kOpenLoopColumns.size(); ++i) {
    out << (i ? "," : "") << kOpenLoopColumns[i];
  }
  if (closed_loop) {
    for (std::string_view c : kClosedLoopColumns) out << ',' << c;
  }
  out << '\n';
}

void write_csv_rows(std::ostream& out, std::span<const Sample> samples, bool closed_loop,
                    const std::string& variant) {
  char buf[64];
  for (const Sample& s : samples) {
    if (!variant.empty()) out << '"' << variant << "\",";
    for (std::size_t i = 0; i < kOpenLoopColumns.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.10g", i ? "," : "", column(s, kOpenLoopColumns[i]));
      out << buf;
    }
    if (closed_loop) {
      for (std::string_view c : kClosedLoopColumns) {
        std::snprintf(buf, sizeof buf, ",%.10g", column(s, c));
        out << buf;
      }
    }
    out << '\n';
  }
}

double transient_skip_s(const Scenario& scenario) {
  return std::min(0.5, 0.1 * scenario.sim.duration);
}

namespace {

nlohmann::json peak_of(std::span<const Sample> samples, double Sample::*field) {
  const auto it =
      std::max_element(samples.begin(), samples.end(),
                       [field](const Sample& a, const Sample& b) { return a.*field < b.*field; });
  const auto lo =
      std::min_element(samples.begin(), samples.end(),
                       [field](const Sample& a, const Sample& b) { return a.*field < b.*field; });
  return {{"max", (*it).*field}, {"t_max", it->t}, {"min", (*lo).*field}, {"t_min", lo->t}};
}

}  // namespace

nlohmann::json summarize(const Scenario& scenario, std::span<const Sample> samples) {
  nlohmann::json j;
  j["name"] = scenario.name;
  j["samples"] = samples.size();
  if (samples.empty()) return j;
  j["t_end"] = samples.back().t;
  j["theta"] = peak_of(samples, &Sample::theta);
  j["theta_pm"] = peak_of(samples, &Sample::theta_pm);
  j["omega"] = peak_of(samples, &Sample::omega);
  j["T_pm"] = peak_of(samples, &Sample::T_pm);
  if (!scenario.closed_loop()) return j;
  const double skip = transient_skip_s(scenario);
  const TrackingMetrics m = tracking_metrics(samples, skip);
  j["tracking"] = {{"t_skip", skip},
                   {"rms_e1", m.rms_e1},
                   {"max_abs_e1", m.max_abs_e1},
                   {"max_rel_e1_pct", m.max_rel_e1_pct},
                   {"chattering_Nm_per_s", m.chattering_Nm_per_s},
                   {"rms_observer_error_Nm", m.rms_observer_error}};
  if (scenario.reference.type == Reference::Type::kStep) {
    std::vector<double> t, y;
    for (const Sample& s : samples) {
      t.push_back(s.t);
      y.push_back(s.theta);
    }
    const Reference& r = scenario.reference;
    const StepMetrics sm = step_metrics(t, y, r.t0, r.offset, r.offset + r.amplitude);
    j["step"] = {{"response_time_s", sm.response_time_s},
                 {"stationary_error_pct", sm.stationary_error_pct},
                 {"overshoot_pct", sm.overshoot_pct},
                 {"settled", sm.settled}};
  }
  return j;
}

}  // namespace vsa
