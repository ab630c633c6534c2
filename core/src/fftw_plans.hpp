#pragma once
// FFTW3 plans and buffers for the core's transforms (the measured FRF, the spectra): FFTW's
// planner is not thread-safe, so every plan is made and destroyed under one process-wide lock.
// Private to core/src: no public header names FFTW.
#include <fftw3.h>

#include <cstddef>
#include <memory>
#include <mutex>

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

}  // namespace vsa::fftw
