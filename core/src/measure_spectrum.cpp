#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fftw_plans.hpp"
#include "vsa/core/measure.hpp"

namespace vsa::measure {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Periodic windows (the DFT's period: a sine on a bin reads exactly), as sums of cosines.
std::vector<double> window_values(Window w, std::size_t len) {
  std::vector<double> a;  // w[i] = Σ_k (−1)^k a_k cos(2πk·i/len)
  switch (w) {
    case Window::kRectangular:
      a = {1.0};
      break;
    case Window::kHann:
      a = {0.5, 0.5};
      break;
    case Window::kHamming:
      a = {0.54, 0.46};
      break;
    case Window::kBlackmanHarris:  // 4-term, −92 dB side lobes
      a = {0.35875, 0.48829, 0.14128, 0.01168};
      break;
    case Window::kFlatTop:  // the 5-term flat-top of ISO 18431-2 / MATLAB's flattopwin
      a = {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368};
      break;
  }
  std::vector<double> v(len);
  for (std::size_t i = 0; i < len; ++i) {
    double x = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      x += sign * a[k] * std::cos(kTwoPi * static_cast<double>(k * i) / static_cast<double>(len));
    }
    v[i] = x;
  }
  return v;
}

}  // namespace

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
  const auto segments = static_cast<std::size_t>(options.segments);
  // Welch with 50 % overlap: `segments` segments of len cover (segments + 1)·len/2 samples.
  const std::size_t len = segments == 1 ? n : 2 * n / (segments + 1);
  if (len < 16) {
    throw std::invalid_argument(std::to_string(n) + " samples in " + std::to_string(segments) +
                                " segments are " + std::to_string(len) +
                                " per segment; at least 16 are needed");
  }
  const std::size_t hop = len / 2;
  const std::size_t bins = len / 2 + 1;
  const std::vector<double> w = window_values(options.window, len);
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
