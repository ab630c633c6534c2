#include "vsa/core/friction.hpp"

#include <limits>

namespace vsa {

double lugre_cutoff_x2(const FrictionParams& f) {
  const double span = f.T_s - f.T_c;
  if (span <= 0.0) return 0.0;  // no Stribeck hump: g(v) = T_c everywhere
  // Half an ulp of T_c, conservatively: ε/4·T_c (ε/2 is half an ulp at the top of the binade).
  const double negligible = 0.25 * std::numeric_limits<double>::epsilon() * f.T_c;
  return std::log(span / negligible);
}

}  // namespace vsa
