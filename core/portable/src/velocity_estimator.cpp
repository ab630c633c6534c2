#include "vsa/control/velocity_estimator.hpp"

namespace vsa::control {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}

VelocityEstimator::VelocityEstimator(double rad_per_count, double cutoff_Hz)
    : q_(rad_per_count), tau_s_(1.0 / (kTwoPi * cutoff_Hz)) {}

double VelocityEstimator::update(std::int64_t counts, std::uint32_t t_us) {
  if (!primed_) {
    primed_ = true;
    last_counts_ = counts;
    last_us_ = t_us;
    return omega_;
  }
  const std::uint32_t dt_us = t_us - last_us_;  // unsigned: a wrap of the clock is harmless
  if (dt_us == 0) return omega_;
  const double dt = static_cast<double>(dt_us) * 1e-6;
  const double raw = q_ * static_cast<double>(counts - last_counts_) / dt;
  omega_ += dt / (tau_s_ + dt) * (raw - omega_);
  last_counts_ = counts;
  last_us_ = t_us;
  return omega_;
}

}  // namespace vsa::control
