#include "fftw_plans.hpp"

#include <stdexcept>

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

}  // namespace vsa::fftw
