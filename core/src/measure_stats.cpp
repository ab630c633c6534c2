#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vsa/core/measure.hpp"

namespace vsa::measure {

WindowStats window_stats(std::span<const double> t_s, std::span<const double> y, double t0_s,
                         double t1_s) {
  if (t_s.size() != y.size()) throw std::invalid_argument("time and values differ in length");
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s)) {
    throw std::invalid_argument("the cursors must be finite times");
  }
  if (t1_s < t0_s) std::swap(t0_s, t1_s);
  // t ascending: the window is one contiguous run of samples.
  const auto first = std::lower_bound(t_s.begin(), t_s.end(), t0_s);
  const auto last = std::upper_bound(first, t_s.end(), t1_s);
  if (first == last) throw std::invalid_argument("no sample between the cursors");
  const std::size_t i0 = static_cast<std::size_t>(first - t_s.begin());
  const std::size_t i1 = static_cast<std::size_t>(last - t_s.begin());
  WindowStats s;
  s.count = i1 - i0;
  s.t0_s = t_s[i0];
  s.t1_s = t_s[i1 - 1];
  s.min = s.max = y[i0];
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = i0; i < i1; ++i) {
    if (!std::isfinite(y[i])) {
      throw std::invalid_argument("sample " + std::to_string(i) + " is not a finite number");
    }
    s.min = std::min(s.min, y[i]);
    s.max = std::max(s.max, y[i]);
    sum += y[i];
    sum_sq += y[i] * y[i];
  }
  const double n = static_cast<double>(s.count);
  s.mean = sum / n;
  s.rms = std::sqrt(sum_sq / n);
  s.peak_to_peak = s.max - s.min;
  return s;
}

}  // namespace vsa::measure
