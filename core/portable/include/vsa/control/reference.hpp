#pragma once
// Desired load trajectory θd(t) with analytic derivatives (needed by Eq. 22–24).
#include "vsa/control/signals.hpp"

namespace vsa::control {

struct Reference {
  enum class Type { kNone, kConstant, kStep, kSine };
  Type type = Type::kSine;
  // Paper: θd = 11π/90·sin(2πt − π/2) + 11π/90.
  double amplitude = 11.0 * 3.14159265358979323846 / 90.0;  // rad
  double offset = 11.0 * 3.14159265358979323846 / 90.0;     // rad
  double frequency_hz = 1.0;
  double phase_rad = -3.14159265358979323846 / 2.0;
  double t0 = 0.0;  // s, step time

  ReferenceSample sample(double t_s) const;
};

}  // namespace vsa::control
