#include "vsa/control/reference.hpp"

#include <cmath>

namespace vsa::control {

ReferenceSample Reference::sample(double t) const {
  switch (type) {
    case Type::kNone:
      return {};
    case Type::kConstant:
      return {offset + amplitude, 0.0, 0.0};
    case Type::kStep:
      // The derivatives of an ideal step are impulses; the laws see a jump in e1 instead.
      return {offset + (t >= t0 ? amplitude : 0.0), 0.0, 0.0};
    case Type::kSine: {
      const double w = 2.0 * 3.14159265358979323846 * frequency_hz;
      const double s = std::sin(w * t + phase_rad);
      const double c = std::cos(w * t + phase_rad);
      return {offset + amplitude * s, amplitude * w * c, -amplitude * w * w * s};
    }
  }
  return {};
}

}  // namespace vsa::control
