#pragma once
// Stiffness K of the variable stiffness mechanism and its elastic torque T_vs = ∫₀^θ K(θ', t) dθ'
// (Eq. 1, last row; Eq. 2 for the mechanism), as the controller evaluates it for Eq. 24. The host's
// vsa::StiffnessProfile (the plant's) runs the same functions. docs/model.md explains every
// interpretation.
#include <cstddef>

namespace vsa::control {

enum class StiffnessMode { kConstant, kSine, kMechanism, kTable };

// Which angle drives an angle-dependent stiffness (mechanism or table in θ).
enum class StiffnessDrive {
  kLoadAngle,   // K(θ): the paper's experiment (Section 4.4)
  kChainAngle,  // K(θ_1): the ball-screw / cam angle of the stiffness-motor chain
};

// Geometry of the cantilever-beam / eccentric-cam mechanism of Eq. 2 (SI units).
// Defaults give K from 0 to ≈200 N·m/rad over the cam's stroke (docs/model.md).
struct MechanismGeometry {
  double E = 2.0e11;                       // Pa, Young's modulus of the (steel) beam
  double width = 0.02;                     // m, beam width b   → I = b·t³/12
  double thick = 0.005;                    // m, beam thickness t
  double l = 0.031;                        // m, free length of the beam
  double e = 0.01;                         // m, eccentric distance of the cam
  double r_t = 0.005;                      // m, roller radius
  double r = 0.02;                         // m, roller centre to cam axis
  double h = 0.01;                         // m, maximum travel of the push rod
  double theta0 = 3.14159265358979323846;  // rad, cam angle at the maximum extending stroke

  double inertia_moment() const { return width * thick * thick * thick / 12.0; }  // m⁴
  // K per radian of cam angle on the rising flank (Eq. 2): (12EI/l³)(e − r_t·e/r)·h/θ0².
  double slope() const;                                             // N·m/rad²
  double peak_stiffness() const { return slope() * theta0 / 2.0; }  // N·m/rad
};

// A piecewise-linear K over time or over an angle, held constant beyond its ends, in arrays the
// caller owns (no heap here: the host points it at its vectors, a rig at static arrays). area[i]
// is ∫_{x0}^{x_i} K, filled by table_areas(). A NaN time or angle (a diverged state) gives a NaN
// K and T_vs, never a value read outside the table.
struct StiffnessTableView {
  bool over_time = true;         // true: K(t); false: K(angle)
  const double* x = nullptr;     // s or rad, strictly increasing
  const double* K = nullptr;     // N·m/rad, ≥ 0
  const double* area = nullptr;  // N·m (over an angle) or N·m·s/rad (over time)
  std::size_t size = 0;
};

// Why a table of n points (x, K) cannot be used, or nullptr.
const char* table_problem(const double* x, std::size_t n_x, std::size_t n_K);
// area[i] = ∫_{x0}^{x_i} K by the trapezoid rule (exact for the piecewise-linear K); n ≥ 1.
void table_areas(const double* x, const double* K, std::size_t n, double* area);

// Every parameter of a profile, whatever its mode.
struct StiffnessParams {
  StiffnessMode mode = StiffnessMode::kConstant;
  StiffnessDrive drive = StiffnessDrive::kLoadAngle;
  double K0 = 100.0;          // N·m/rad
  double amplitude = 0.0;     // N·m/rad
  double frequency_hz = 0.0;  // Hz
  double phase_rad = 0.0;     // rad
  MechanismGeometry geometry{};
  StiffnessTableView table{};  // used by kTable only; must pass table_problem()
};

class StiffnessProfile {
 public:
  static StiffnessProfile from_params(const StiffnessParams& params);
  static StiffnessProfile constant(double K0_Nm_per_rad);
  // K0 + A·sin(2π·f·t + phase)
  static StiffnessProfile sine(double K0, double amplitude, double frequency_hz, double phase_rad);
  static StiffnessProfile mechanism(const MechanismGeometry& geometry, StiffnessDrive drive);

  StiffnessMode mode() const { return mode_; }
  StiffnessDrive drive() const { return drive_; }
  // True when K varies with an angle of the plant (then T_vs is the integral of K over θ or uses
  // θ_1).
  bool angle_dependent() const;
  bool time_dependent() const;

  // K in N·m/rad at time t (s); theta is the load angle θ, theta1 the chain angle θ_1 (rad).
  double stiffness(double t, double theta, double theta1) const {
    return mode_ == StiffnessMode::kConstant ? K0_ : stiffness_slow(t, theta, theta1);
  }
  // T_vs = ∫₀^θ K dθ' in N·m, with K evaluated at the same t and θ_1.
  double elastic_torque(double t, double theta, double theta1) const {
    return mode_ == StiffnessMode::kConstant ? K0_ * theta : elastic_torque_slow(t, theta, theta1);
  }

 private:
  double stiffness_slow(double t, double theta, double theta1) const;
  double elastic_torque_slow(double t, double theta, double theta1) const;
  double mechanism_k(double angle) const;
  double mechanism_integral(double angle) const;  // ∫₀^angle K
  double table_k(double x) const;
  double table_integral(double x) const;  // ∫_{x0}^{x} K (constant extension)

  StiffnessMode mode_ = StiffnessMode::kConstant;
  StiffnessDrive drive_ = StiffnessDrive::kLoadAngle;
  double K0_ = 100.0;
  double amplitude_ = 0.0;
  double phase_rad_ = 0.0;
  double omega_ = 0.0;  // 2π·f, rad/s
  double theta0_ = 0.0;
  double slope_ = 0.0;  // MechanismGeometry::slope()
  StiffnessTableView table_{};
};

}  // namespace vsa::control
