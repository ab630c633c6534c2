#pragma once
// Scope-grade measurements of a trace (issue 16), Qt-free: the statistics between two cursors and
// the amplitude spectrum or PSD of a window (Welch averaging, a window function of the user's
// choice, FFTW3), with the dominant peak — the number that puts a value on the "buffeting" of T_pm.
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace vsa::measure {

// Statistics of y over the samples with t0 ≤ t ≤ t1 (t ascending; the cursors in either order).
struct WindowStats {
  std::size_t count = 0;
  double t0_s = 0.0, t1_s = 0.0;  // the first and last sample in the window
  double min = 0.0, max = 0.0, mean = 0.0;
  double rms = 0.0;           // √(mean of y²), the offset included
  double peak_to_peak = 0.0;  // max − min
};
// Throws std::invalid_argument when t and y differ in length, a value is not finite, or no
// sample lies in the window.
WindowStats window_stats(std::span<const double> t_s, std::span<const double> y, double t0_s,
                         double t1_s);

enum class Window { kRectangular, kHann, kHamming, kBlackmanHarris, kFlatTop };
std::string_view to_string(Window w);
std::optional<Window> window_from_string(std::string_view name);  // "hann", "flattop", …

enum class Scaling {
  kAmplitude,  // single-sided amplitude: a sine of amplitude A reads A (exactly so with flat-top)
  kPsd,        // single-sided power spectral density, unit²/Hz: Σ PSD·Δf is the variance
};

struct SpectrumOptions {
  Window window = Window::kHann;
  Scaling scaling = Scaling::kAmplitude;
  int segments = 1;  // Welch: this many segments with 50 % overlap, their powers averaged
  // The peak is searched from this frequency up: above the tracking torque's own content (the
  // reference's few hertz) the peak of T_pm is its chattering.
  double peak_from_hz = 0.0;
};

struct Spectrum {
  std::vector<double> f_hz;    // bins 1 … len/2 (the DC bin is left out: the mean is removed)
  std::vector<double> value;   // per bin: amplitude (y's unit) or PSD (y's unit²/Hz)
  double resolution_hz = 0.0;  // bin spacing 1/(len·dt)
  double enbw_hz = 0.0;        // the window's equivalent noise bandwidth
  std::size_t segment_length = 0;
  int segments = 0;
  double peak_hz = 0.0;  // the bin of the largest value at or above peak_from_hz
  double peak_value = 0.0;
};

// y sampled every dt_s seconds. Throws std::invalid_argument for dt ≤ 0, a non-finite sample,
// segments < 1, or fewer than 16 samples per segment.
Spectrum spectrum(std::span<const double> y, double dt_s, const SpectrumOptions& options = {});

}  // namespace vsa::measure
