// The observer (Eq. 9–19), the LMI (Eq. 18), gain validation and the control laws.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vsa/core/controller.hpp"
#include "vsa/core/lmi.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

TEST(Lmi, ThePapersRangeForXiHalfAndOmegaTenth) {
  const LmiRange r = lmi_feasible_range(0.5, 0.1);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.lo, 0.0506, 5e-5);
  EXPECT_NEAR(r.hi, 3.9494, 5e-5);
  EXPECT_TRUE(lmi_feasible(3.9, 0.5, 0.1));
  EXPECT_FALSE(lmi_feasible(4.0, 0.5, 0.1));
  EXPECT_FALSE(lmi_feasible(0.05, 0.5, 0.1));
  EXPECT_FALSE(lmi_feasible_range(2.0, 1.0).feasible);  // ξΩ > 1
  EXPECT_TRUE(std::isinf(lmi_feasible_range(0.0, 0.1).hi));
}

TEST(Lmi, MatrixMarginAgreesWithTheScalarRangeAndRotations) {
  const Eigen::MatrixXd omega = 0.1 * Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd X(2, 2);
  X << 3.9, 0.0, 0.0, 1.0;
  EXPECT_GE(lmi_margin(X, 0.5, omega), 0.0);
  X(0, 0) = 4.0;
  EXPECT_LT(lmi_margin(X, 0.5, omega), 0.0);
  // A symmetric X with the same eigenvalues, rotated: same verdict.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::MatrixXd R(2, 2);
  R << c, -s, s, c;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(2, 2);
  D(0, 0) = 3.9;
  D(1, 1) = 0.2;
  EXPECT_NEAR(lmi_margin(R * D * R.transpose(), 0.5, omega), lmi_margin(D, 0.5, omega), 1e-12);
  // 1×1: the scalar condition 2X − ξX² − Ω.
  EXPECT_NEAR(
      lmi_margin(Eigen::MatrixXd::Constant(1, 1, 2.0), 0.5, Eigen::MatrixXd::Constant(1, 1, 0.1)),
      2 * 2.0 - 0.5 * 4.0 - 0.1, 1e-12);
}

TEST(Gains, InvalidGainsAreRefusedNamingTheGain) {
  ControllerGains g;
  auto message = [](const ControllerGains& gains) {
    try {
      validate_gains(gains);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(g), "");
  g.X = 5.0;
  EXPECT_NE(message(g).find("controller.X = 5 is LMI-infeasible"), std::string::npos) << message(g);
  // The bounds as text that reads back exactly (a value typed as printed is accepted).
  EXPECT_NE(message(g).find("<= X <= 3.9493588689617924"), std::string::npos) << message(g);
  g = {};
  g.kp1 = -1;
  EXPECT_NE(message(g).find("controller.kp1"), std::string::npos);
  g = {};
  g.eta1 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(g).find("controller.eta1"), std::string::npos);
  g = {};
  g.type = ControllerType::kPd;
  g.Kp = 0.0;
  EXPECT_NE(message(g).find("controller.Kp"), std::string::npos);
  EXPECT_THROW(make_controller(g, ControllerModel{}), std::invalid_argument);
}

// Regulation at θd = 0 with friction off: T_d is exactly the external disturbance.
Scenario observer_scenario(double X) {
  Scenario s;
  s.friction.enabled = false;
  s.input = Signal{};
  s.controller.type = ControllerType::kDobSmc;
  s.controller.X = X;
  s.reference.type = Reference::Type::kNone;
  s.disturbance = Signal{Signal::Type::kStep, 0.5, 0.0, 1.0, 0.0, 0.1};  // 0.5 N·m at t = 0.1 s
  s.sim.duration = 0.8;
  s.sim.output_dt = 1e-4;
  return s;
}

// Least-squares slope of ln|T̂d − T_d| while the error is between 0.3 and 1e-3 N·m (above the
// ~2e-5 N·m floor the switching term leaves).
double fitted_rate(const std::vector<Sample>& v) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (const Sample& s : v) {
    const double err = std::abs(s.T_d_hat - s.T_d);
    if (s.t <= 0.1 || err > 0.3 || err < 1e-3) continue;
    const double y = std::log(err);
    st += s.t;
    sy += y;
    stt += s.t * s.t;
    sty += s.t * y;
    ++n;
  }
  return -(n * sty - st * sy) / (n * stt - st * st);
}

TEST(Observer, EstimationErrorDecaysAtRateOneOverXJ) {
  for (double X : {3.9, 1.0}) {
    const Scenario s = observer_scenario(X);
    const std::vector<Sample> v = run(s);
    const double expected = observer_rate(X, s.plant.J);
    EXPECT_NEAR(fitted_rate(v), expected, 0.03 * expected) << "X = " << X;
    EXPECT_GE(fitted_rate(v), observer_guaranteed_rate(X, s.plant.J, s.controller.Omega));
    EXPECT_NEAR(v.back().T_d_hat, 0.5, 1e-3);  // it converged to the true disturbance
  }
}

TEST(Observer, SmallerFeasibleXConvergesFaster) {
  const double slow = fitted_rate(run(observer_scenario(3.9)));
  const double fast = fitted_rate(run(observer_scenario(1.0)));
  EXPECT_NEAR(fast / slow, 3.9, 0.1);  // rate ∝ 1/X (Eq. 16)
}

TEST(Controllers, SmcWithoutObserverReportsNoEstimate) {
  Scenario s = observer_scenario(3.9);
  s.controller.type = ControllerType::kSmc;
  for (const Sample& x : run(s)) ASSERT_EQ(x.T_d_hat, 0.0);
}

TEST(Controllers, TorqueLimitIsAppliedAndImpossibleReferencesAreRefused) {
  Scenario s;
  s.input = Signal{};
  s.controller.type = ControllerType::kDobSmc;
  s.controller.torque_limit_Nm = 60.0;  // the reference needs ≈ 40 N·m
  s.sim.duration = 0.2;
  for (const Sample& x : run(s)) ASSERT_LE(std::abs(x.T_pm), 60.0 + 1e-12);
  s.controller.torque_limit_Nm = 10.0;
  try {
    Simulation sim(s);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.torque_limit_Nm"), std::string::npos);
  }
}

TEST(Controllers, BoundaryLayerRemovesTheSwitchingChatter) {
  Scenario s;
  s.input = Signal{};
  s.controller.type = ControllerType::kDobSmc;
  s.sim.duration = 1.0;
  s.sim.output_dt = 1e-4;
  auto busy = [&](SwitchingFunction f) {
    s.controller.switching = f;
    double tv = 0;
    const auto v = run(s);
    for (std::size_t i = 5001; i < v.size(); ++i) tv += std::abs(v[i].T_pm - v[i - 1].T_pm);
    return tv;
  };
  EXPECT_LT(busy(SwitchingFunction::kTanh), 0.5 * busy(SwitchingFunction::kSign));
  EXPECT_LT(busy(SwitchingFunction::kSat), 0.5 * busy(SwitchingFunction::kSign));
}

// PD tracking of the paper's reference for 2 s.
Scenario pd_scenario() {
  Scenario s;
  s.input = Signal{};
  s.controller.type = ControllerType::kPd;
  s.controller.Kp = 1000;
  s.controller.Kd = 5;
  s.sim.duration = 2.0;
  s.sim.output_dt = 1e-3;
  return s;
}

TEST(Controllers, PdTracksWithTheLargeErrorOfAModelFreeLaw) {
  const Scenario s = pd_scenario();
  double worst = 0;
  for (const Sample& x : run(s)) {
    if (x.t > 0.5) worst = std::max(worst, std::abs(x.e1));
  }
  EXPECT_GT(worst, 0.01);  // the spring torque K·θ is uncompensated
  EXPECT_LT(worst, 0.1);
}

TEST(Controllers, LiveGainChangeTakesEffectWithoutRestart) {
  const Scenario s = pd_scenario();
  Simulation sim(s);
  while (sim.time() < 0.999) sim.advance();
  Scenario stiffer = s;
  stiffer.controller.Kp = 4000;
  sim.update_scenario(stiffer);
  double before = 0, after = 0;
  for (const Sample& x : run(s)) {
    if (x.t > 1.5) before = std::max(before, std::abs(x.e1));
  }
  while (!sim.finished()) {
    const Sample x = sim.advance();
    if (x.t > 1.5) after = std::max(after, std::abs(x.e1));
  }
  EXPECT_LT(after, 0.5 * before);
  Scenario bad = s;
  bad.controller.Kp = -1;
  EXPECT_THROW(sim.update_scenario(bad), ScenarioError);
}

// A live edit of the law type switches the running controller (the core's switching controller,
// no rebuild): PD's centiradian error becomes DOB-SMC's micro-radians.
TEST(Controllers, LiveEditOfTheLawTypeSwitchesTheRunningLaw) {
  const Scenario s = pd_scenario();
  Simulation sim(s);
  while (sim.time() < 0.999) sim.advance();
  Scenario dob = s;
  dob.controller.type = ControllerType::kDobSmc;
  sim.update_scenario(dob);
  EXPECT_EQ(sim.scenario().controller.type, ControllerType::kDobSmc);
  double after = 0;
  bool estimated = false;
  while (!sim.finished()) {
    const Sample x = sim.advance();
    if (x.t > 1.5) after = std::max(after, std::abs(x.e1));
    estimated |= x.T_d_hat != 0.0;  // PD has no observer: T̂d is the new law's
  }
  EXPECT_LT(after, 1e-4);
  EXPECT_TRUE(estimated);
}

TEST(Controllers, SampledLoopAtOneKilohertzCannotHoldThePapersGains) {
  Scenario s;
  s.input = Signal{};
  s.controller.type = ControllerType::kDobSmc;
  s.loop.sample_period = 1e-3;
  s.sim.duration = 1.0;
  s.sim.output_dt = 1e-3;
  // kp2/J ≈ 2700 rad/s is beyond what a 1 kHz zero-order hold can close: the loop goes unstable.
  EXPECT_THROW(run(s), DivergenceError);
  s.loop.sample_period = 1e-5;  // 100 kHz holds
  EXPECT_NO_THROW(run(s));
}

}  // namespace
}  // namespace vsa
