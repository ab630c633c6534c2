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

StepValues SignalStepper::sine_step(std::size_t n) {
  if (n != next_n_ || since_refresh_ >= kRefresh) {
    const double phase = omega_ * (static_cast<double>(n) * h_) + signal_.phase_rad;
    sin_ = std::sin(phase);
    cos_ = std::cos(phase);
    since_refresh_ = 0;
  }
  const double a = signal_.amplitude, o = signal_.offset;
  const double s_mid = sin_ * cos_half_ + cos_ * sin_half_;
  const double s_end = sin_ * cos_full_ + cos_ * sin_full_;
  const double c_end = cos_ * cos_full_ - sin_ * sin_full_;
  const StepValues v{o + a * sin_, o + a * s_mid, o + a * s_end};
  sin_ = s_end;
  cos_ = c_end;
  next_n_ = n + 1;
  ++since_refresh_;
  return v;
}

StepValues SignalStepper::general_step(std::size_t n) const {
  const double t = static_cast<double>(n) * h_;
  return {signal_.value(t), signal_.value(t + 0.5 * h_), signal_.value(t + h_)};
}

}  // namespace vsa
