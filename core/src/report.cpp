#include "vsa/core/report.hpp"

#include <algorithm>
#include <array>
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

// Extremes of a few columns and their times, in one pass: a Sample spans several cache lines, so
// one pass per column and extreme would read the whole run eight times.
template <std::size_t N>
std::array<nlohmann::json, N> peaks_of(std::span<const Sample> samples,
                                       const std::array<double Sample::*, N>& fields) {
  std::array<const Sample*, N> hi{}, lo{};
  hi.fill(&samples.front());
  lo.fill(&samples.front());
  for (const Sample& s : samples) {
    for (std::size_t k = 0; k < N; ++k) {
      if (s.*fields[k] > (*hi[k]).*fields[k]) hi[k] = &s;
      if (s.*fields[k] < (*lo[k]).*fields[k]) lo[k] = &s;
    }
  }
  std::array<nlohmann::json, N> out;
  for (std::size_t k = 0; k < N; ++k) {
    out[k] = {{"max", (*hi[k]).*fields[k]},
              {"t_max", hi[k]->t},
              {"min", (*lo[k]).*fields[k]},
              {"t_min", lo[k]->t}};
  }
  return out;
}

}  // namespace

nlohmann::json summarize(const Scenario& scenario, std::span<const Sample> samples) {
  nlohmann::json j;
  j["name"] = scenario.name;
  j["samples"] = samples.size();
  if (samples.empty()) return j;
  j["t_end"] = samples.back().t;
  const auto peaks =
      peaks_of<4>(samples, {&Sample::theta, &Sample::theta_pm, &Sample::omega, &Sample::T_pm});
  j["theta"] = peaks[0];
  j["theta_pm"] = peaks[1];
  j["omega"] = peaks[2];
  j["T_pm"] = peaks[3];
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
