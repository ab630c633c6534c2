#include "vsa/core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsa {

StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double t_step,
                         double initial, double target, double band_fraction) {
  if (t.size() != y.size() || t.size() < 2) {
    throw std::invalid_argument("step_metrics needs two equally long series of 2+ samples");
  }
  const double delta = target - initial;
  if (delta == 0.0) throw std::invalid_argument("step_metrics: the step has zero size");
  const double band = band_fraction * std::abs(delta);
  StepMetrics m;
  // Response time: the last instant outside the band, then the first sample inside after it.
  std::size_t first = 0;
  while (first < t.size() && t[first] < t_step) ++first;
  std::size_t last_out = first;
  bool ever_out = false;
  double peak = 0.0;
  for (std::size_t i = first; i < t.size(); ++i) {
    if (std::abs(y[i] - target) > band) {
      last_out = i;
      ever_out = true;
    }
    peak = std::max(peak, (y[i] - target) / delta);  // beyond target, in step units
  }
  m.settled = last_out + 1 < t.size();
  m.response_time_s = ever_out && m.settled ? t[last_out + 1] - t_step : 0.0;
  m.overshoot_pct = 100.0 * peak;
  const double t_tail = t.back() - 0.1 * (t.back() - t_step);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = first; i < t.size(); ++i) {
    if (t[i] >= t_tail) {
      sum += y[i];
      ++n;
    }
  }
  m.stationary_error_pct =
      100.0 * std::abs(sum / static_cast<double>(n) - target) / std::abs(delta);
  return m;
}

double chattering_index(std::span<const Sample> samples, double t_skip) {
  double tv = 0.0;
  double t0 = -1.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i - 1].t < t_skip) continue;
    if (t0 < 0.0) t0 = samples[i - 1].t;
    tv += std::abs(samples[i].T_pm - samples[i - 1].T_pm);
  }
  const double span = samples.empty() || t0 < 0.0 ? 0.0 : samples.back().t - t0;
  return span > 0.0 ? tv / span : 0.0;
}

TrackingMetrics tracking_metrics(std::span<const Sample> samples, double t_skip) {
  TrackingMetrics m;
  double sum_e = 0.0, sum_o = 0.0, max_ref = 0.0;
  std::size_t n = 0;
  for (const Sample& s : samples) {
    if (s.t < t_skip) continue;
    sum_e += s.e1 * s.e1;
    const double o = s.T_d_hat - s.T_d;
    sum_o += o * o;
    m.max_abs_e1 = std::max(m.max_abs_e1, std::abs(s.e1));
    max_ref = std::max(max_ref, std::abs(s.theta_d));
    ++n;
  }
  if (n > 0) {
    m.rms_e1 = std::sqrt(sum_e / static_cast<double>(n));
    m.rms_observer_error = std::sqrt(sum_o / static_cast<double>(n));
  }
  m.max_rel_e1_pct = max_ref > 0.0 ? 100.0 * m.max_abs_e1 / max_ref : 0.0;
  m.chattering_Nm_per_s = chattering_index(samples, t_skip);
  return m;
}

}  // namespace vsa
