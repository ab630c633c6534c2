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

}  // namespace vsa
