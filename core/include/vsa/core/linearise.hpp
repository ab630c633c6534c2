#pragma once
// The plant of Eq. 1 and the position controller linearised at an operating point (issue 14):
// state-space models, poles and zeros, the sampled closed loop. docs/model.md, "Frequency domain
// (issue 14)", derives every entry and states every choice.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "vsa/core/scenario.hpp"

namespace vsa {

// How the LuGre friction of Eq. 3 enters the linear model.
enum class FrictionLinearisation {
  kOff,  // friction.enabled = false (or ignored): T_f1 = 0
  kPresliding,  // θ̇0 = 0: ż = θ̇, so T_f1 = δ0·(θ − θ0) + (δ1 + δ2)·θ̇ (a spring and a damper)
  kSliding,  // θ̇0 ≠ 0, quasi-static: T_f1 = (sgn θ̇0·g'(θ̇0) + δ2)·δθ̇ (Stribeck slope + δ2)
};
const char* friction_linearisation_name(FrictionLinearisation f);

struct OperatingPoint {
  double theta0_rad = 0.0;    // θ0: gravity m·g·L1·cos θ0 and K(θ0) act as springs
  double t0_s = 0.0;          // K frozen at K(t0, θ0, θ1_0)
  double theta1_rad = 0.0;    // θ_1 for a stiffness driven by the chain angle
  double omega0_rad_s = 0.0;  // θ̇0: 0 linearises friction in presliding, else in sliding
};

// The linear plant: ẋ = A·x + B·T_pm, y = C·x + D·T_pm with x = (δθ, δθ̇, δθ_pm, δθ̇_pm) and
// y = (θ_pm, θ, θ̇). The load sees the springs K_a (to the motor) and k_load = K + k_g + k_f
// (to ground) and the dampers C_a (to the motor) and c_load = C + c_f (to ground).
struct LinearPlant {
  enum Output { kThetaPm = 0, kTheta = 1, kOmega = 2 };
  static constexpr int kStates = 4;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d B = Eigen::Vector4d::Zero();
  Eigen::Matrix<double, 3, 4> C = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Vector3d D = Eigen::Vector3d::Zero();
  FrictionLinearisation friction = FrictionLinearisation::kOff;
  OperatingPoint point{};
  double K_Nm_per_rad = 0.0;     // K(t0, θ0): ∂T_vs/∂θ
  double k_g_Nm_per_rad = 0.0;   // m·g·L1·cos θ0 (0 with gravity off)
  double k_f_Nm_per_rad = 0.0;   // δ0 in presliding, else 0
  double c_f_Nms_per_rad = 0.0;  // δ1 + δ2 in presliding, g'·sgn + δ2 sliding, 0 off
  // The scenario's plant parameters (for the closed forms).
  PlantParams params{};
};

// Linearises the position chain of Eq. 1 (rows 1, 2; the stiffness-motor chain is not part of the
// model: θ_1 is frozen at point.theta1_rad). Friction is linearised in presliding when
// point.omega0_rad_s = 0 and in sliding otherwise; off when the scenario's friction is off.
LinearPlant linearise_plant(const Scenario& s, const OperatingPoint& point);

// A pole or zero s = −ζ·ω_n ± j·ω_n·√(1 − ζ²): its natural frequency ω_n/2π and damping ζ.
struct Root {
  std::complex<double> s;  // 1/s
  double frequency_hz = 0.0;
  double damping = 0.0;  // ζ = −Re s/|s| (1 for a real stable root, 0 on the imaginary axis)
};
std::vector<Root> plant_poles(const LinearPlant& p);
// The transmission zeros of T_pm → output (finite ones only), from the generalised eigenvalues of
// the Rosenbrock pencil [A B; C_i D_i] − s·[I 0; 0 0].
std::vector<Root> plant_zeros(const LinearPlant& p, LinearPlant::Output output);

// Antiresonances: the complex zero pairs of T_pm → θ_pm (the motor side); resonances: the complex
// pole pairs. Each list ascending in natural frequency (one entry per pair).
struct ModalFrequencies {
  std::vector<double> antiresonances_hz;
  std::vector<double> resonances_hz;
  // The classic two-inertia pair: the lowest antiresonance and the lowest resonance above it (the
  // transmission resonance of K_a); NaN when there is none.
  double antiresonance_hz = 0.0;
  double resonance_hz = 0.0;
};
ModalFrequencies modal_frequencies(const LinearPlant& p);

// The position controller linearised at the same point, in discrete time at period T:
//   x_c[k+1] = Ac·x_c[k] + Bc·y[k],  T_pm[k] = Cc·x_c[k] + Dc·y[k],  y = (θ, θ̇, θ_pm, θ̇_pm).
// DOB-SMC: x_c = z1 of the observer (Eq. 9) advanced exactly as the code does; SMC and PD have no
// state (Ac is 0×0). The switching term is dropped for sgn (its slope is 0 away from s1 = 0) and
// replaced by its boundary-layer slope η1/φ for sat and tanh. The torque limit is ignored.
struct LinearController {
  Eigen::MatrixXd Ac, Bc, Cc, Dc;
  double sample_period_s = 0.0;
  double switching_slope = 0.0;  // N·m·s/rad, ∂(switching)/∂s1 used
  std::string switching_note;    // how the switching term entered
};
LinearController linearise_controller(const Scenario& s, const OperatingPoint& point,
                                      double sample_period_s);

// The plant sampled with a zero-order hold at period T (exact: the matrix exponential of
// [A B; 0 0]·T): x[k+1] = Ad·x[k] + Bd·T_pm[k].
struct DiscretePlant {
  Eigen::Matrix4d Ad;
  Eigen::Vector4d Bd;
  double sample_period_s = 0.0;
};
DiscretePlant discretise(const LinearPlant& p, double sample_period_s);

// The sampled loop of a closed-loop scenario: plant, controller and the loop.delay_periods
// periods of delay the simulation adds between the controller's output and the motor.
struct SampledLoop {
  LinearPlant plant;
  DiscretePlant discrete;
  LinearController controller;
  int delay_periods = 0;
  // Closed-loop transition matrix of (x, x_c, the delayed commands).
  Eigen::MatrixXd closed_loop_matrix() const;
  // max |eig|: below 1 the sampled linear loop is stable.
  double spectral_radius() const;
  // L(e^{jωT}) = −z^{−d}·K(z)·P(z), broken at the plant input (T_pm), at f_hz.
  std::complex<double> loop_gain(double f_hz) const;
};
// The period is loop.sample_period, or sim.dt when the controller runs every step (0). Throws
// std::invalid_argument for an open-loop scenario.
SampledLoop sampled_loop(const Scenario& s, const OperatingPoint& point);
SampledLoop sampled_loop(const Scenario& s, const OperatingPoint& point, double sample_period_s);

// The operating point the closed-loop analysis uses: the reference at t = 0 (θ0 = θd(0),
// θ̇0 = 0: presliding), where the Figure 7 runs start and where they diverge when sampled slowly.
OperatingPoint start_point(const Scenario& s);

}  // namespace vsa
