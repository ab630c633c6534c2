#include "vsa/core/friction.hpp"

#include <limits>

namespace vsa {

LuGre LuGre::make(const FrictionParams& p) {
  LuGre f;
  f.p = p;
  f.inv_v_s = 1.0 / p.v_s;
  f.delta0_over_Tc = p.delta0 / p.T_c;
  const double span = p.T_s - p.T_c;
  if (span > 0.0) {
    // Half an ulp of T_c, conservatively: ε/4·T_c (ε/2 is half an ulp at the top of the binade).
    const double negligible = 0.25 * std::numeric_limits<double>::epsilon() * p.T_c;
    f.cutoff_x2 = std::log(span / negligible);
  }  // else no Stribeck hump: g(v) = T_c everywhere and cutoff_x2 = 0
  return f;
}

}  // namespace vsa
