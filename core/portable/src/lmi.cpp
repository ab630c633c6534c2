#include "vsa/control/lmi.hpp"

#include <cmath>
#include <limits>

namespace vsa::control {

// Eq. 18 for a scalar X and ‖J̇‖ ≤ ξ: 2X − ξX² ≥ Ω.
LmiRange lmi_feasible_range(double xi, double Omega) {
  if (!(xi >= 0.0) || !(Omega > 0.0) || !std::isfinite(xi) || !std::isfinite(Omega)) return {};
  if (xi == 0.0) return {true, 0.5 * Omega, std::numeric_limits<double>::infinity()};
  const double disc = 1.0 - xi * Omega;
  if (disc < 0.0) return {};
  const double root = std::sqrt(disc);
  return {true, (1.0 - root) / xi, (1.0 + root) / xi};
}

bool lmi_feasible(double X, double xi, double Omega) {
  const LmiRange r = lmi_feasible_range(xi, Omega);
  return r.feasible && X >= r.lo && X <= r.hi;
}

}  // namespace vsa::control
