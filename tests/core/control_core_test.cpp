// The portable control core (core/portable, vsa::control): gain validation's error codes, the
// switching controller's refusal of bad gains and its law changes, the stiffness table a rig
// owns, and the host adapters' messages on top of the codes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "vsa/control/controller.hpp"
#include "vsa/control/gains.hpp"
#include "vsa/control/lmi.hpp"
#include "vsa/control/stiffness.hpp"
#include "vsa/core/controller.hpp"
#include "vsa/core/keys.hpp"

namespace vsa {
namespace {

using control::GainError;
using control::GainField;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Case {
  const char* what;
  ControllerGains gains;
  GainError error;
  GainField field;
};

ControllerGains with(ControllerType type, void (*edit)(ControllerGains&)) {
  ControllerGains g;
  g.type = type;
  edit(g);
  return g;
}

// One case per rule of validate_gains, in its order.
std::vector<Case> bad_gains() {
  using T = ControllerType;
  return {
      {"torque limit < 0", with(T::kDobSmc, [](ControllerGains& g) { g.torque_limit_Nm = -1; }),
       GainError::kNegative, GainField::kTorqueLimit},
      {"Kp = 0", with(T::kPd, [](ControllerGains& g) { g.Kp = 0; }), GainError::kNotPositive,
       GainField::kKp},
      {"Kd < 0", with(T::kPd, [](ControllerGains& g) { g.Kd = -1; }), GainError::kNegative,
       GainField::kKd},
      {"kp1 NaN", with(T::kSmc, [](ControllerGains& g) { g.kp1 = kNaN; }), GainError::kNotPositive,
       GainField::kKp1},
      {"kp2 = 0", with(T::kSmc, [](ControllerGains& g) { g.kp2 = 0; }), GainError::kNotPositive,
       GainField::kKp2},
      {"eta1 = inf",
       with(T::kSmc, [](ControllerGains& g) { g.eta1 = std::numeric_limits<double>::infinity(); }),
       GainError::kNegative, GainField::kEta1},
      {"boundary layer 0 with sat",
       with(T::kSmc,
            [](ControllerGains& g) {
              g.switching = SwitchingFunction::kSat;
              g.boundary_layer = 0;
            }),
       GainError::kNotPositive, GainField::kBoundaryLayer},
      {"xi < 0", with(T::kDobSmc, [](ControllerGains& g) { g.xi = -0.1; }), GainError::kNegative,
       GainField::kXi},
      {"Omega = 0", with(T::kDobSmc, [](ControllerGains& g) { g.Omega = 0; }),
       GainError::kNotPositive, GainField::kOmega},
      {"X = 0", with(T::kDobSmc, [](ControllerGains& g) { g.X = 0; }), GainError::kNotPositive,
       GainField::kX},
      {"xi*Omega > 1",
       with(T::kDobSmc,
            [](ControllerGains& g) {
              g.xi = 2.0;
              g.Omega = 1.0;
            }),
       GainError::kLmiNoSolution, GainField::kOmega},
      {"X above the LMI band", with(T::kDobSmc, [](ControllerGains& g) { g.X = 4.0; }),
       GainError::kLmiInfeasible, GainField::kX},
      {"X below the LMI band", with(T::kDobSmc, [](ControllerGains& g) { g.X = 0.05; }),
       GainError::kLmiInfeasible, GainField::kX},
  };
}

TEST(ControlCoreGains, EachRuleHasItsErrorCodeAndField) {
  for (const Case& c : bad_gains()) {
    const control::GainStatus s = control::validate_gains(c.gains);
    EXPECT_FALSE(s.ok()) << c.what;
    EXPECT_EQ(s.error, c.error) << c.what;
    EXPECT_EQ(s.field, c.field) << c.what;
  }
}

TEST(ControlCoreGains, TheLmiBandIsInclusiveAndGainsALawDoesNotReadAreNotChecked) {
  ControllerGains g;  // DOB-SMC, X = 3.9 inside [0.0506, 3.9494] for ξ = 0.5, Ω = 0.1 (Eq. 18)
  EXPECT_TRUE(control::validate_gains(g).ok());
  g.X = control::lmi_feasible_range(g.xi, g.Omega).hi;
  EXPECT_TRUE(control::validate_gains(g).ok());
  g.X = std::nextafter(g.X, 10.0);
  EXPECT_EQ(control::validate_gains(g).error, GainError::kLmiInfeasible);
  g.type = ControllerType::kSmc;  // SMC has no observer: X is not its gain
  EXPECT_TRUE(control::validate_gains(g).ok());
  g.kp1 = -1;
  g.type = ControllerType::kPd;
  EXPECT_TRUE(control::validate_gains(g).ok());
  g.type = ControllerType::kNone;  // a scenario without a controller
  g.Kp = 0;
  EXPECT_TRUE(control::validate_gains(g).ok());
}

TEST(ControlCoreGains, FieldNamesAreScenarioKeysAndHostMessagesNameThem) {
  for (const Case& c : bad_gains()) {
    const std::string key = std::string("controller.") + control::gain_name(c.field);
    EXPECT_NE(find_scenario_key(key), nullptr) << key;
    try {
      validate_gains(c.gains);
      ADD_FAILURE() << c.what << ": not refused by the host";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(key, 0), 0u) << c.what << ": " << e.what();
    }
  }
  EXPECT_EQ(control::gain_value(bad_gains()[1].gains, GainField::kKp), 0.0);
}

// A measurement with the load behind the reference and the transmission loaded, so that the
// observer sees a disturbance and every term of Eq. 24 is non-zero.
control::Measurement measurement(double t) {
  control::Measurement y;
  y.t = t;
  y.theta = 0.1 + 0.01 * t;
  y.omega = 0.2;
  y.theta_pm = y.theta + 0.002;
  y.omega_pm = 0.25;
  return y;
}

constexpr double kDt = 1e-4;  // s, the rig's 10 kHz

void run(control::Controller& c, int from, int n) {
  for (int i = from; i < from + n; ++i) {
    const double t = i * kDt;
    c.update(measurement(t), Reference{}.sample(t), kDt);
  }
}

void expect_same_command(const control::Command& a, const control::Command& b) {
  EXPECT_EQ(a.T_pm, b.T_pm);
  EXPECT_EQ(a.saturated, b.saturated);
  EXPECT_EQ(a.terms.T_d_hat, b.terms.T_d_hat);
  EXPECT_EQ(a.terms.s1, b.terms.s1);
}

control::Controller running(const ControllerGains& g) {
  control::Controller c;
  EXPECT_TRUE(c.set_gains(g).ok());
  run(c, 0, 100);
  return c;
}

TEST(ControlCoreController, WithoutGainsItCommandsNothing) {
  control::Controller c;
  EXPECT_EQ(c.type(), ControllerType::kNone);
  const control::Command cmd = c.update(measurement(0.0), Reference{}.sample(0.0), kDt);
  EXPECT_EQ(cmd.T_pm, 0.0);
  EXPECT_EQ(cmd.T_sm, 0.0);
}

TEST(ControlCoreController, RefusedGainsLeaveThePreviousGainsAndStateInForce) {
  const ControllerGains good;  // DOB-SMC
  std::vector<ControllerGains> refused;
  for (const Case& c : bad_gains()) refused.push_back(c.gains);
  ControllerGains none = good;
  none.type = ControllerType::kNone;
  refused.push_back(none);
  for (const ControllerGains& bad : refused) {
    control::Controller tuned = running(good);
    control::Controller untouched = running(good);
    const control::GainStatus s = tuned.set_gains(bad);
    EXPECT_FALSE(s.ok());
    if (bad.type == ControllerType::kNone) {
      EXPECT_EQ(s.error, GainError::kNoLaw);
    }
    EXPECT_EQ(tuned.type(), ControllerType::kDobSmc);
    EXPECT_EQ(tuned.gains().X, good.X);
    const double t = 100 * kDt;
    expect_same_command(tuned.update(measurement(t), Reference{}.sample(t), kDt),
                        untouched.update(measurement(t), Reference{}.sample(t), kDt));
  }
}

TEST(ControlCoreController, AnotherTypeResetsTheObserverTheSameTypeKeepsIt) {
  const ControllerGains dob;
  ControllerGains pd = dob;
  pd.type = ControllerType::kPd;
  const double t = 100 * kDt;

  control::Controller retuned = running(dob);
  control::Controller reference = running(dob);
  ControllerGains softer = dob;
  softer.kp2 = 20.0;
  ASSERT_TRUE(retuned.set_gains(softer).ok());
  const control::Command kept = retuned.update(measurement(t), Reference{}.sample(t), kDt);
  const control::Command ref = reference.update(measurement(t), Reference{}.sample(t), kDt);
  EXPECT_NE(kept.terms.T_d_hat, 0.0);
  EXPECT_EQ(kept.terms.T_d_hat, ref.terms.T_d_hat) << "same type: the estimate carries on";
  EXPECT_NE(kept.T_pm, ref.T_pm) << "the new kp2 is in force";

  control::Controller switched = running(dob);
  ASSERT_TRUE(switched.set_gains(pd).ok());
  EXPECT_EQ(switched.type(), ControllerType::kPd);
  run(switched, 100, 10);
  ASSERT_TRUE(switched.set_gains(dob).ok());
  control::Controller fresh;
  ASSERT_TRUE(fresh.set_gains(dob).ok());
  const double t2 = 110 * kDt;
  const control::Command after = switched.update(measurement(t2), Reference{}.sample(t2), kDt);
  EXPECT_EQ(after.terms.T_d_hat, 0.0) << "PD → DOB-SMC starts the observer from T̂d = 0";
  expect_same_command(after, fresh.update(measurement(t2), Reference{}.sample(t2), kDt));
}

TEST(ControlCoreController, PdIsTheLawOfItsGains) {
  ControllerGains pd;
  pd.type = ControllerType::kPd;
  pd.Kp = 100.0;
  pd.Kd = 2.0;
  control::Controller c;
  ASSERT_TRUE(c.set_gains(pd).ok());
  control::Measurement y;
  y.theta = 0.1;
  y.omega = 0.5;
  const control::Command cmd = c.update(y, control::ReferenceSample{}, kDt);
  EXPECT_DOUBLE_EQ(cmd.T_pm, -100.0 * 0.1 - 2.0 * 0.5);
}

TEST(HostSwitchingController, ThrowsForRefusedGainsAndKeepsTheRunningLaw) {
  const ControllerGains dob;
  SwitchingController host(dob, ControllerModel{});
  control::Controller core = running(dob);
  for (int i = 0; i < 100; ++i) {
    const double t = i * kDt;
    host.update(measurement(t), Reference{}.sample(t), kDt);
  }
  ControllerGains bad = dob;
  bad.X = 5.0;
  EXPECT_THROW(host.set_gains(bad), std::invalid_argument);
  const double t = 100 * kDt;
  expect_same_command(host.update(measurement(t), Reference{}.sample(t), kDt),
                      core.update(measurement(t), Reference{}.sample(t), kDt));
  ControllerGains none = dob;
  none.type = ControllerType::kNone;
  EXPECT_THROW(SwitchingController(none, ControllerModel{}), std::invalid_argument);
}

TEST(ControlCoreStiffness, ATableInTheRigsOwnArraysIntegratesToTvs) {
  // K(θ) from 50 to 150 N·m/rad over [0, 1] rad: T_vs(θ) = 50θ + 50θ² inside (Eq. 1).
  static const double x[] = {0.0, 1.0};
  static const double K[] = {50.0, 150.0};
  double area[2];
  ASSERT_EQ(control::table_problem(x, 2, 2), nullptr);
  control::table_areas(x, K, 2, area);
  control::StiffnessParams p;
  p.mode = control::StiffnessMode::kTable;
  p.table = {false, x, K, area, 2};
  const control::StiffnessProfile k = control::StiffnessProfile::from_params(p);
  EXPECT_TRUE(k.angle_dependent());
  EXPECT_DOUBLE_EQ(k.stiffness(0.0, 0.5, 0.0), 100.0);
  EXPECT_DOUBLE_EQ(k.elastic_torque(0.0, 0.5, 0.0), 50.0 * 0.5 + 50.0 * 0.25);
  EXPECT_DOUBLE_EQ(k.elastic_torque(0.0, 2.0, 0.0), 100.0 + 150.0 * 1.0);  // K held beyond
  EXPECT_TRUE(std::isnan(k.elastic_torque(0.0, kNaN, 0.0)));
  static const double unordered[] = {1.0, 1.0};
  EXPECT_NE(control::table_problem(unordered, 2, 2), nullptr);
  EXPECT_NE(control::table_problem(x, 1, 1), nullptr);
}

// The host's profile owns the table; the core's view must follow it through copies and moves.
TEST(ControlCoreStiffness, TheHostsTableProfileSurvivesItsOriginalAndAnAdaptersModel) {
  StiffnessTable table;
  table.over_time = false;
  table.x = {0.0, 1.0};
  table.K = {50.0, 150.0};
  StiffnessProfile copy = StiffnessProfile::constant(1.0);
  {
    StiffnessProfile original = StiffnessProfile::table(table, StiffnessDrive::kLoadAngle);
    copy = original;
    StiffnessProfile moved = std::move(original);
    original = StiffnessProfile::constant(2.0);  // the moved-from profile is reused
    EXPECT_DOUBLE_EQ(moved.elastic_torque(0.0, 0.5, 0.0), 37.5);
  }
  std::vector<double> scribble(64, -1.0);  // likely to reuse the freed storage
  EXPECT_DOUBLE_EQ(copy.elastic_torque(0.0, 0.5, 0.0), 37.5);
  EXPECT_DOUBLE_EQ(copy.core().elastic_torque(0.0, 0.5, 0.0), 37.5);

  ControllerGains g;
  auto model = std::make_unique<ControllerModel>();
  model->stiffness = copy;
  SwitchingController host(g, *model);
  model.reset();
  scribble.assign(64, -1.0);
  control::ControllerModel core_model;
  static const double x[] = {0.0, 1.0};
  static const double K[] = {50.0, 150.0};
  static double area[2];
  control::table_areas(x, K, 2, area);
  control::StiffnessParams p;
  p.mode = control::StiffnessMode::kTable;
  p.table = {false, x, K, area, 2};
  core_model.stiffness = control::StiffnessProfile::from_params(p);
  control::Controller core(core_model);
  ASSERT_TRUE(core.set_gains(g).ok());
  expect_same_command(host.update(measurement(0.0), Reference{}.sample(0.0), kDt),
                      core.update(measurement(0.0), Reference{}.sample(0.0), kDt));
}

}  // namespace
}  // namespace vsa
