#pragma once
// LuGre friction on the load, Eq. 3.
#include <cmath>

#include "vsa/core/params.hpp"

namespace vsa {

struct LuGreRate {
  double dz;         // rad/s, ż11
  double torque_Nm;  // T_f1
};

// Table 1's parameters with the constants the hot path needs, so that it divides only inside the
// Stribeck hump. Build with LuGre::make.
struct LuGre {
  FrictionParams p{};
  double inv_v_s = 0.0;         // s/rad
  double delta0_over_Tc = 0.0;  // 1/rad, δ0/g(v) where g(v) = T_c
  // (v/v_s)² beyond which (T_s − T_c)·exp(−(v/v_s)²) is below half an ulp of T_c: there
  // g(v) = T_c + (T_s − T_c)·exp(…) is the very same double as T_c (docs/model.md, "Speed").
  double cutoff_x2 = 0.0;

  static LuGre make(const FrictionParams& p);

  // Stribeck level g(v) = T_c + (T_s − T_c)·exp(−(v/v_s)²), N·m.
  double stribeck(double v) const {
    const double x = v * inv_v_s;
    const double x2 = x * x;
    if (x2 > cutoff_x2) return p.T_c;
    return p.T_c + (p.T_s - p.T_c) * std::exp(-x2);
  }

  // Eq. 3: ż = θ̇ − δ0·|θ̇|·z / g(θ̇),  T_f = δ0·z + δ1·ż + δ2·θ̇.
  LuGreRate rate(double v, double z) const {
    const double x = v * inv_v_s;
    const double x2 = x * x;
    const double k =
        x2 > cutoff_x2 ? delta0_over_Tc : p.delta0 / (p.T_c + (p.T_s - p.T_c) * std::exp(-x2));
    const double dz = v - k * (std::abs(v) * z);
    return {dz, (p.delta0 * z + p.delta2 * v) + p.delta1 * dz};
  }
};

}  // namespace vsa
