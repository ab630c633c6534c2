#pragma once
// The LMI condition of Eq. 18 for the disturbance observer gain (Eq. 10): X + Xᵀ − Xᵀ J̇ X ≥ Ω.
// The scalar range the controller's gain validation uses is the portable control core's.
#include <Eigen/Dense>
#include <string>

#include "vsa/control/lmi.hpp"

namespace vsa {

using control::lmi_feasible;
using control::lmi_feasible_range;
using control::LmiRange;

// "lo <= X <= hi" (or "X >= lo" for ξ = 0) with the shortest text that reads back as exactly lo
// and hi: a value typed as printed is feasible, by lmi_feasible, and one step beyond is not.
std::string lmi_bounds_text(const LmiRange& r);

// Smallest eigenvalue of X + Xᵀ − ξ·XᵀX − Ω: the worst case of Eq. 18 over every symmetric J̇ with
// ‖J̇‖ ≤ ξ (Xᵀ J̇ X ≤ ξ XᵀX). Feasible when ≥ 0. X and Ω are n×n, Ω symmetric positive definite.
double lmi_margin(const Eigen::MatrixXd& X, double xi, const Eigen::MatrixXd& Omega);

// Decay rate (1/s) of the observer error: ΔṪd = −X⁻¹J⁻¹ΔTd (Eq. 16) gives 1/(X·J).
inline double observer_rate(double X, double J) {
  return 1.0 / (X * J);
}
// Rate of ΔTd guaranteed by Eq. 19 alone: V = X²J·ΔTd², V̇ ≤ −Ω·ΔTd² ⇒ |ΔTd| decays ≥ Ω/(2X²J).
inline double observer_guaranteed_rate(double X, double J, double Omega) {
  return Omega / (2.0 * X * X * J);
}

}  // namespace vsa
