#include "fftw_plans.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vsa::fftw {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

void PlanDeleter::operator()(fftw_plan_s* p) const {
  const std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(p);
}

RealTransform::RealTransform(std::size_t n)
    : len(n),
      in(static_cast<double*>(fftw_malloc(sizeof(double) * n))),
      out(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)))) {
  if (!in || !out) throw std::runtime_error("FFTW could not allocate a transform of this length");
  const std::lock_guard lock(planner_mutex());
  plan.reset(fftw_plan_dft_r2c_1d(static_cast<int>(n), in.get(), out.get(), FFTW_ESTIMATE));
  if (!plan) throw std::runtime_error("FFTW could not plan a transform of this length");
}

std::size_t welch_segment_length(std::size_t n, int segments) {
  const auto k = static_cast<std::size_t>(segments);
  const std::size_t len = 2 * n / (k + 1);
  if (len < 16) {
    throw std::invalid_argument(std::to_string(n) + " samples in " + std::to_string(k) +
                                " segments are " + std::to_string(len) +
                                " per segment; at least 16 are needed");
  }
  return len;
}

// Periodic windows (the DFT's period: a sine on a bin reads exactly), as sums of cosines.
std::vector<double> window_values(measure::Window w, std::size_t len) {
  std::vector<double> a;  // w[i] = Σ_k (−1)^k a_k cos(2πk·i/len)
  switch (w) {
    case measure::Window::kRectangular:
      a = {1.0};
      break;
    case measure::Window::kHann:
      a = {0.5, 0.5};
      break;
    case measure::Window::kHamming:
      a = {0.54, 0.46};
      break;
    case measure::Window::kBlackmanHarris:  // 4-term, −92 dB side lobes
      a = {0.35875, 0.48829, 0.14128, 0.01168};
      break;
    case measure::Window::kFlatTop:  // the 5-term flat-top of ISO 18431-2 / MATLAB's flattopwin
      a = {0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368};
      break;
  }
  std::vector<double> v(len);
  for (std::size_t i = 0; i < len; ++i) {
    double x = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      x += sign * a[k] *
           std::cos((2.0 * std::numbers::pi) * static_cast<double>(k * i) /
                    static_cast<double>(len));
    }
    v[i] = x;
  }
  return v;
}

}  // namespace vsa::fftw
