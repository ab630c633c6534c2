#pragma once
// LuGre friction on the load, Eq. 3.
#include <cmath>

#include "vsa/core/params.hpp"

namespace vsa {

struct LuGreRate {
  double dz;         // rad/s, ż11
  double torque_Nm;  // T_f1
};

// Stribeck level g(v) = T_c + (T_s − T_c)·exp(−(v/v_s)²). Beyond (v/v_s)² = cutoff_x2 the
// exponential term is below half an ulp of T_c, so skipping it returns the very same double
// (docs/model.md).
inline double lugre_stribeck(const FrictionParams& f, double v, double cutoff_x2) {
  const double x = v / f.v_s;
  const double x2 = x * x;
  if (x2 > cutoff_x2) return f.T_c;
  return f.T_c + (f.T_s - f.T_c) * std::exp(-x2);
}

// Eq. 3: ż = θ̇ − δ0·|θ̇|·z / g(θ̇),  T_f = δ0·z + δ1·ż + δ2·θ̇.
inline LuGreRate lugre_rate(const FrictionParams& f, double v, double z, double cutoff_x2) {
  const double g = lugre_stribeck(f, v, cutoff_x2);
  const double dz = v - f.delta0 * std::abs(v) * z / g;
  return {dz, f.delta0 * z + f.delta1 * dz + f.delta2 * v};
}

// (v/v_s)² beyond which exp(−(v/v_s)²)·(T_s − T_c) no longer changes T_c in double precision.
double lugre_cutoff_x2(const FrictionParams& f);

}  // namespace vsa
