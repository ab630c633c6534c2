#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fftw_plans.hpp"
#include "vsa/core/measure.hpp"

namespace vsa::measure {

std::string_view to_string(Window w) {
  switch (w) {
    case Window::kRectangular:
      return "rectangular";
    case Window::kHann:
      return "hann";
    case Window::kHamming:
      return "hamming";
    case Window::kBlackmanHarris:
      return "blackman-harris";
    case Window::kFlatTop:
      return "flattop";
  }
  return "hann";
}

std::optional<Window> window_from_string(std::string_view name) {
  for (Window w : {Window::kRectangular, Window::kHann, Window::kHamming, Window::kBlackmanHarris,
                   Window::kFlatTop}) {
    if (name == to_string(w)) return w;
  }
  return std::nullopt;
}

Spectrum spectrum(std::span<const double> y, double dt_s, const SpectrumOptions& options) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("sample period <= 0");
  if (options.segments < 1) throw std::invalid_argument("segments must be >= 1");
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw std::invalid_argument("sample " + std::to_string(i) + " is not a finite number");
    }
  }
  const std::size_t n = y.size();
  const std::size_t len = fftw::welch_segment_length(n, options.segments);
  const std::size_t hop = len / 2;
  const std::size_t bins = len / 2 + 1;
  const std::vector<double> w = fftw::window_values(options.window, len);
  double sum_w = 0.0, sum_w2 = 0.0;
  for (double v : w) {
    sum_w += v;
    sum_w2 += v * v;
  }
  const fftw::RealTransform fft(len);
  std::vector<double> power(bins, 0.0);  // Σ over segments of |X_k|²
  int used = 0;
  for (std::size_t start = 0; start + len <= n && used < options.segments; start += hop, ++used) {
    double mean = 0.0;  // each segment's mean removed: an offset must not leak into bin 1
    for (std::size_t i = 0; i < len; ++i) mean += y[start + i];
    mean /= static_cast<double>(len);
    for (std::size_t i = 0; i < len; ++i) fft.in.get()[i] = w[i] * (y[start + i] - mean);
    fft.execute();
    for (std::size_t k = 0; k < bins; ++k) {
      const double re = fft.out.get()[k][0], im = fft.out.get()[k][1];
      power[k] += re * re + im * im;
    }
  }
  const double fs = 1.0 / dt_s;
  Spectrum s;
  s.segment_length = len;
  s.segments = used;
  s.resolution_hz = fs / static_cast<double>(len);
  s.enbw_hz = s.resolution_hz * static_cast<double>(len) * sum_w2 / (sum_w * sum_w);
  for (std::size_t k = 1; k < bins; ++k) {
    const double p = power[k] / used;
    // Single-sided: every bin but Nyquist carries the power of its negative twin too.
    const double twice = (len % 2 == 0 && k == bins - 1) ? 1.0 : 2.0;
    // A sine of amplitude A on bin k has |X_k| = A·Σw/2; its power A²/2 spreads over the
    // window's ENBW, so the density is twice·|X_k|²/(fs·Σw²).
    const double v = options.scaling == Scaling::kAmplitude ? twice * std::sqrt(p) / sum_w
                                                            : twice * p / (fs * sum_w2);
    s.f_hz.push_back(static_cast<double>(k) * s.resolution_hz);
    s.value.push_back(v);
    if (s.f_hz.back() >= options.peak_from_hz && v > s.peak_value) {
      s.peak_value = v;
      s.peak_hz = s.f_hz.back();
    }
  }
  return s;
}

}  // namespace vsa::measure
