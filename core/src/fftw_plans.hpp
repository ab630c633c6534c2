#pragma once
// What the core's transforms (the measured FRF, the spectra) share: FFTW3 plans and buffers
// (FFTW's planner is not thread-safe, so every plan is made and destroyed under one process-wide
// lock), the Welch segment length and the window functions. Private to core/src: no public
// header names FFTW.
#include <fftw3.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "vsa/core/measure.hpp"

namespace vsa::fftw {

std::mutex& planner_mutex();

struct PlanDeleter {
  void operator()(fftw_plan_s* p) const;
};
struct BufferDeleter {
  void operator()(void* p) const { fftw_free(p); }
};
using Plan = std::unique_ptr<fftw_plan_s, PlanDeleter>;
template <class T>
using Buffer = std::unique_ptr<T, BufferDeleter>;

// A real-to-complex transform of `len` samples: `in` (len values) → `out` (len/2 + 1 bins).
// Throws std::runtime_error when FFTW cannot plan it.
struct RealTransform {
  explicit RealTransform(std::size_t len);
  std::size_t len;
  Buffer<double> in;
  Buffer<fftw_complex> out;
  Plan plan;
  void execute() const { fftw_execute(plan.get()); }
};

// Welch with 50 % overlap: `segments` (≥ 1) segments of the returned length cover
// (segments + 1)·len/2 of the n samples. Throws std::invalid_argument below 16 per segment.
std::size_t welch_segment_length(std::size_t n, int segments);

// The window's len values, periodic (a sine on a bin reads exactly).
std::vector<double> window_values(measure::Window w, std::size_t len);

}  // namespace vsa::fftw
