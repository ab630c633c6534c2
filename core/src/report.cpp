#include "vsa/core/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "vsa/core/metrics.hpp"

namespace vsa {

namespace {

// Whether the CSV of a run (closed loop or not) has column `c`.
bool in_csv(const SampleColumn& c, bool closed_loop) {
  return c.use == ColumnUse::kAlways || (closed_loop && c.use == ColumnUse::kClosedLoop);
}

}  // namespace

void write_csv_header(std::ostream& out, bool closed_loop, bool with_variant) {
  bool first = true;
  if (with_variant) {
    out << "variant";
    first = false;
  }
  for (const SampleColumn& c : kSampleColumns) {
    if (!in_csv(c, closed_loop)) continue;
    out << (first ? "" : ",") << c.name;
    first = false;
  }
  out << '\n';
}

void write_csv_rows(std::ostream& out, std::span<const Sample> samples, bool closed_loop,
                    const std::string& variant) {
  char buf[64];
  for (const Sample& s : samples) {
    if (!variant.empty()) out << '"' << variant << "\",";
    bool first = true;
    for (const SampleColumn& c : kSampleColumns) {
      if (!in_csv(c, closed_loop)) continue;
      std::snprintf(buf, sizeof buf, "%s%.10g", first ? "" : ",", s.*(c.member));
      first = false;
      out << buf;
    }
    out << '\n';
  }
}

double transient_skip_s(const Scenario& scenario) {
  return std::min(0.5, 0.1 * scenario.sim.duration);
}

RunSummary::RunSummary(const Scenario& scenario)
    : name_(scenario.name),
      closed_(scenario.closed_loop()),
      step_(scenario.closed_loop() && scenario.reference.type == Reference::Type::kStep),
      t_step_(scenario.reference.t0),
      initial_(scenario.reference.offset),
      target_(scenario.reference.offset + scenario.reference.amplitude),
      skip_(transient_skip_s(scenario)) {}

void RunSummary::add(const Sample& s) {
  // Peaks: the first sample, then strictly beyond (the earliest time of an extreme is kept).
  const double v[4] = {s.theta, s.theta_pm, s.omega, s.T_pm};
  for (std::size_t k = 0; k < 4; ++k) {
    Extreme& e = peaks_[k];
    if (n_ == 0 || v[k] > e.hi) {
      e.hi = v[k];
      e.t_hi = s.t;
    }
    if (n_ == 0 || v[k] < e.lo) {
      e.lo = v[k];
      e.t_lo = s.t;
    }
  }
  if (closed_) {
    // tracking_metrics and chattering_index, one sample at a time.
    if (s.t >= skip_) {
      sum_e_ += s.e1 * s.e1;
      const double o = s.T_d_hat - s.T_d;
      sum_o_ += o * o;
      max_abs_e1_ = std::max(max_abs_e1_, std::abs(s.e1));
      max_ref_ = std::max(max_ref_, std::abs(s.theta_d));
      ++n_track_;
    }
    if (n_ > 0 && prev_t_ >= skip_) {
      if (t0_chatter_ < 0.0) t0_chatter_ = prev_t_;
      tv_ += std::abs(s.T_pm - prev_T_pm_);
    }
    prev_t_ = s.t;
    prev_T_pm_ = s.T_pm;
  }
  if (step_ && s.t >= t_step_) {
    // step_metrics, one sample at a time.
    const double delta = target_ - initial_;
    const double band = 0.02 * std::abs(delta);
    if (std::abs(s.theta - target_) > band) {
      ever_out_ = true;
      pending_ = true;
    } else if (pending_) {
      t_after_out_ = s.t;
      pending_ = false;
    }
    peak_ = std::max(peak_, (s.theta - target_) / delta);
    ++n_step_;
    // The tail is the last tenth of [t_step, t_end]; its start only moves on as the run goes on,
    // so what is before it now (less a margin for rounding) is never in it.
    tail_.emplace_back(s.t, s.theta);
    const double bound = s.t - 0.1 * (s.t - t_step_) - 1e-9 * (std::abs(s.t) + 1.0);
    while (!tail_.empty() && tail_.front().first < bound) tail_.pop_front();
  }
  t_end_ = s.t;
  ++n_;
}

nlohmann::json RunSummary::result() const {
  nlohmann::json j;
  j["name"] = name_;
  j["samples"] = n_;
  if (n_ == 0) return j;
  j["t_end"] = t_end_;
  const char* names[4] = {"theta", "theta_pm", "omega", "T_pm"};
  for (std::size_t k = 0; k < 4; ++k) {
    const Extreme& e = peaks_[k];
    j[names[k]] = {{"max", e.hi}, {"t_max", e.t_hi}, {"min", e.lo}, {"t_min", e.t_lo}};
  }
  if (!closed_) return j;
  TrackingMetrics m;
  if (n_track_ > 0) {
    m.rms_e1 = std::sqrt(sum_e_ / static_cast<double>(n_track_));
    m.rms_observer_error = std::sqrt(sum_o_ / static_cast<double>(n_track_));
  }
  m.max_abs_e1 = max_abs_e1_;
  m.max_rel_e1_pct = max_ref_ > 0.0 ? 100.0 * m.max_abs_e1 / max_ref_ : 0.0;
  const double span = t0_chatter_ < 0.0 ? 0.0 : t_end_ - t0_chatter_;
  m.chattering_Nm_per_s = span > 0.0 ? tv_ / span : 0.0;
  j["tracking"] = {{"t_skip", skip_},
                   {"rms_e1", m.rms_e1},
                   {"max_abs_e1", m.max_abs_e1},
                   {"max_rel_e1_pct", m.max_rel_e1_pct},
                   {"chattering_Nm_per_s", m.chattering_Nm_per_s},
                   {"rms_observer_error_Nm", m.rms_observer_error}};
  if (!step_) return j;
  if (n_ < 2)
    throw std::invalid_argument("step_metrics needs two equally long series of 2+ samples");
  const double delta = target_ - initial_;
  if (delta == 0.0) throw std::invalid_argument("step_metrics: the step has zero size");
  StepMetrics sm;
  sm.settled = ever_out_ ? !pending_ : n_step_ >= 2;
  sm.response_time_s = ever_out_ && sm.settled ? t_after_out_ - t_step_ : 0.0;
  sm.overshoot_pct = 100.0 * peak_;
  const double t_tail = t_end_ - 0.1 * (t_end_ - t_step_);
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& [t, y] : tail_) {
    if (t >= t_tail) {
      sum += y;
      ++n;
    }
  }
  sm.stationary_error_pct =
      100.0 * std::abs(sum / static_cast<double>(n) - target_) / std::abs(delta);
  j["step"] = {{"response_time_s", sm.response_time_s},
               {"stationary_error_pct", sm.stationary_error_pct},
               {"overshoot_pct", sm.overshoot_pct},
               {"settled", sm.settled}};
  return j;
}

nlohmann::json summarize(const Scenario& scenario, std::span<const Sample> samples) {
  RunSummary r(scenario);
  for (const Sample& s : samples) r.add(s);
  return r.result();
}

}  // namespace vsa
