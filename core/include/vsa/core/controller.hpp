#pragma once
// Controllers: objects with update(measurement, reference, dt) → command. They know the plant only
// through their own nominal model (ControllerModel), never through the simulation's state.
#include <memory>
#include <string>

#include "vsa/core/reference.hpp"
#include "vsa/core/stiffness.hpp"

namespace vsa {

// What the sensors report at one control instant (rig encoders or the simulated sensor model).
struct Measurement {
  double t = 0.0;         // s
  double theta = 0.0;     // rad, load encoder
  double omega = 0.0;     // rad/s
  double theta_pm = 0.0;  // rad, position-motor encoder
  double omega_pm = 0.0;  // rad/s
  double theta1 = 0.0;    // rad, stiffness-chain angle (for a chain-driven K)
};

// The controller's internal terms worth plotting (NaN-free; zero where a law has no such term).
struct ControlTerms {
  double e1 = 0.0;         // rad, θ − θd (Eq. 20)
  double s1 = 0.0;         // rad/s, ė1 + kp1·e1 (Eq. 21)
  double T_d_hat = 0.0;    // N·m, observer estimate T̂d (Eq. 9)
  double T_a_star = 0.0;   // N·m, desired transmission torque (Eq. 24)
  double theta_pmv = 0.0;  // rad, virtual motor angle (Eq. 28)
  double switching = 0.0;  // N·m, η1·sgn(s1) (or its boundary-layer version)
};

struct Command {
  double T_pm = 0.0;  // N·m, position-motor torque after the torque limit
  double T_sm = 0.0;  // N·m, stiffness-motor torque
  bool saturated = false;
  ControlTerms terms{};
};

enum class ControllerType { kNone, kPd, kSmc, kDobSmc };
enum class SwitchingFunction { kSign, kSat, kTanh };

// Nominal model the model-based laws use (Eq. 24, 29); a copy of the plant's parameters by default.
struct ControllerModel {
  double J = 1.8433e-2, C = 5e-3;     // kg·m², N·m·s/rad
  double mgL = 0.2212 * 9.81 * 0.25;  // N·m, m·g·L1 (0 when gravity compensation is off)
  double K_a = 1.3752e4, C_a = 0.3;   // N·m/rad, N·m·s/rad
  double J_pm = 5.2736e-5, C_pm = 4.5e-2;
  StiffnessProfile stiffness = StiffnessProfile::constant(100.0);
};

struct ControllerGains {
  ControllerType type = ControllerType::kDobSmc;
  double kp1 = 1500.0;  // 1/s, sliding-surface slope (Eq. 21)
  double kp2 = 50.0;    // N·m·s/rad, reaching gain (Eq. 24)
  double eta1 = 0.1;    // N·m, switching gain η1
  double X = 3.9;       // observer matrix X (Eq. 10, 11), scalar here
  double xi = 0.5;      // bound ξ on ‖J̇‖ (Eq. 18)
  double Omega = 0.1;   // Ω of Eq. 18
  SwitchingFunction switching = SwitchingFunction::kSign;
  double boundary_layer = 0.01;  // rad/s, φ for sat(s1/φ) or tanh(s1/φ)
  double Kp = 400.0;             // N·m/rad, PD proportional gain
  double Kd = 4.0;               // N·m·s/rad, PD derivative gain
  double torque_limit_Nm = 0.0;  // |T_pm| limit, 0 = none
};

class Controller {
 public:
  virtual ~Controller() = default;
  // dt is the time since the previous update in s (the control period).
  virtual Command update(const Measurement& y, const ReferenceSample& r, double dt) = 0;
  virtual void reset() = 0;
  // Live tuning: new gains take effect at the next update; the internal state is kept.
  virtual void set_gains(const ControllerGains& gains) = 0;
  virtual void set_model(const ControllerModel& model) = 0;
};

// Factory for the three laws; throws std::invalid_argument for bad gains (names the gain).
std::unique_ptr<Controller> make_controller(const ControllerGains& gains,
                                            const ControllerModel& model);

// Throws std::invalid_argument naming the first gain that is non-finite, non-positive, or
// LMI-infeasible (X outside the range of Eq. 18 for ξ and Ω).
void validate_gains(const ControllerGains& gains);

std::string to_string(ControllerType type);

}  // namespace vsa
