#pragma once
// The LMI condition of Eq. 18 for the disturbance observer gain (Eq. 10): X + Xᵀ − Xᵀ J̇ X ≥ Ω,
// for the scalar X the controller uses.

namespace vsa::control {

// Feasible interval of a scalar X for ‖J̇‖ ≤ ξ: 2X − ξX² ≥ Ω, i.e.
// X ∈ [(1 − √(1 − ξΩ))/ξ, (1 + √(1 − ξΩ))/ξ]; for ξ = 0 the upper end is +∞.
struct LmiRange {
  bool feasible = false;
  double lo = 0.0;
  double hi = 0.0;
};
LmiRange lmi_feasible_range(double xi, double Omega);
bool lmi_feasible(double X, double xi, double Omega);

}  // namespace vsa::control
