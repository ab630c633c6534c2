#pragma once
// Stiffness K of the variable stiffness mechanism and its elastic torque T_vs = ∫₀^θ K(θ', t) dθ'
// (Eq. 1, last row; Eq. 2 for the mechanism). docs/model.md explains every interpretation.
// The maths is the portable control core's (vsa/control/stiffness.hpp), which the controller uses
// for T_vs; this class adds the table's storage and the settings a scenario reads and writes.
#include <vector>

#include "vsa/control/stiffness.hpp"

namespace vsa {

using control::MechanismGeometry;
using control::StiffnessDrive;
using control::StiffnessMode;

// Piecewise-linear K over time or over an angle, held constant beyond its ends. A NaN time or
// angle (a diverged state) gives a NaN K and T_vs, never a value read outside the table.
struct StiffnessTable {
  bool over_time = true;     // true: K(t); false: K(angle)
  std::vector<double> x;     // s or rad, strictly increasing
  std::vector<double> K;     // N·m/rad, ≥ 0
  std::vector<double> area;  // ∫_{x0}^{x_i} K, filled by StiffnessProfile::table
};

// Every parameter of a profile as plain data, whatever its mode: what a scenario reads and writes
// key by key (core/src/keys.cpp) and keeps across a change of mode.
struct StiffnessSettings {
  StiffnessMode mode = StiffnessMode::kConstant;
  StiffnessDrive drive = StiffnessDrive::kLoadAngle;
  double K0 = 100.0;          // N·m/rad
  double amplitude = 0.0;     // N·m/rad
  double frequency_hz = 0.0;  // Hz
  double phase_rad = 0.0;     // rad
  MechanismGeometry geometry{};
  StiffnessTable table{};
};

class StiffnessProfile {
 public:
  StiffnessProfile() = default;
  // Copies and moves point the core's table at their own storage.
  StiffnessProfile(const StiffnessProfile& other);
  StiffnessProfile(StiffnessProfile&& other) noexcept;
  StiffnessProfile& operator=(const StiffnessProfile& other);
  StiffnessProfile& operator=(StiffnessProfile&& other) noexcept;
  ~StiffnessProfile() = default;

  // Never throws: a table it cannot use (fewer than two points, x not increasing) is kept and
  // named by table_problem(), which validate() refuses, so a scenario can be set key by key.
  static StiffnessProfile from_settings(StiffnessSettings settings);
  static StiffnessProfile constant(double K0_Nm_per_rad);
  // K0 + A·sin(2π·f·t + phase)
  static StiffnessProfile sine(double K0, double amplitude, double frequency_hz, double phase_rad);
  static StiffnessProfile mechanism(const MechanismGeometry& geometry, StiffnessDrive drive);
  // Throws std::invalid_argument for a table that table_problem() would name.
  static StiffnessProfile table(StiffnessTable table, StiffnessDrive drive);

  StiffnessSettings settings() const;
  // Why the table cannot be used, or nullptr (also when it is not used: another mode).
  const char* table_problem() const;

  StiffnessMode mode() const { return mode_; }
  StiffnessDrive drive() const { return drive_; }
  // True when K varies with an angle of the plant (then T_vs is the integral of K over θ or uses
  // θ_1).
  bool angle_dependent() const { return core_.angle_dependent(); }
  bool time_dependent() const { return core_.time_dependent(); }
  bool needs_chain() const { return angle_dependent() && drive_ == StiffnessDrive::kChainAngle; }

  // K in N·m/rad at time t (s); theta is the load angle θ, theta1 the chain angle θ_1 (rad).
  double stiffness(double t, double theta, double theta1) const {
    return core_.stiffness(t, theta, theta1);
  }
  // T_vs = ∫₀^θ K dθ' in N·m, with K evaluated at the same t and θ_1.
  double elastic_torque(double t, double theta, double theta1) const {
    return core_.elastic_torque(t, theta, theta1);
  }
  // The same profile for the portable control core; a table points into this profile's and is
  // valid while this profile lives unchanged.
  const control::StiffnessProfile& core() const { return core_; }

  // Parameters, for display and for scenarios.
  double K0() const { return K0_; }
  double amplitude() const { return amplitude_; }
  double frequency_hz() const { return frequency_hz_; }
  double phase_rad() const { return phase_rad_; }
  const MechanismGeometry& geometry() const { return geometry_; }
  const StiffnessTable& table_data() const { return table_; }

 private:
  void build_core();  // core_ from the parameters, its table pointing into table_

  StiffnessMode mode_ = StiffnessMode::kConstant;
  StiffnessDrive drive_ = StiffnessDrive::kLoadAngle;
  double K0_ = 100.0;
  double amplitude_ = 0.0;
  double frequency_hz_ = 0.0;
  double phase_rad_ = 0.0;
  MechanismGeometry geometry_{};
  StiffnessTable table_{};
  control::StiffnessProfile core_ = control::StiffnessProfile::constant(100.0);
};

}  // namespace vsa
