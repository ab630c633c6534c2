#include "vsa/core/signal.hpp"

#include <cmath>
#include <numbers>

namespace vsa {

double Signal::value(double t) const {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  switch (type) {
    case Type::kNone:
      return 0.0;
    case Type::kConstant:
      return offset + amplitude;
    case Type::kStep:
      return offset + (t >= t0 ? amplitude : 0.0);
    case Type::kSine:
      return offset + amplitude * std::sin(kTwoPi * frequency_hz * t + phase_rad);
    case Type::kChirp: {
      if (t < t0) return offset;
      const double tau = t - t0;
      const double k = (f1_hz - frequency_hz) / sweep_s;  // Hz/s
      const double phase = tau <= sweep_s
                               ? kTwoPi * (frequency_hz * tau + 0.5 * k * tau * tau)
                               : kTwoPi * (frequency_hz * sweep_s + 0.5 * k * sweep_s * sweep_s +
                                           f1_hz * (tau - sweep_s));
      return offset + amplitude * std::sin(phase);
    }
  }
  return 0.0;
}

SignalStepper::SignalStepper(const Signal& s, double h)
    : signal_(s), h_(h), omega_(2.0 * std::numbers::pi * s.frequency_hz) {
  cos_half_ = std::cos(0.5 * omega_ * h);
  sin_half_ = std::sin(0.5 * omega_ * h);
  cos_full_ = std::cos(omega_ * h);
  sin_full_ = std::sin(omega_ * h);
}

void SignalStepper::refresh(std::size_t n) {
  const double phase = omega_ * (static_cast<double>(n) * h_) + signal_.phase_rad;
  sin_ = std::sin(phase);
  cos_ = std::cos(phase);
  since_refresh_ = 0;
}

StepValues SignalStepper::general_step(std::size_t n) const {
  const double t = static_cast<double>(n) * h_;
  return {signal_.value(t), signal_.value(t + 0.5 * h_), signal_.value(t + h_)};
}

}  // namespace vsa
