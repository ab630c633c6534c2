// Stiffness profiles and T_vs = ∫₀^θ K dθ'.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "vsa/core/stiffness.hpp"

namespace vsa {
namespace {

double quadrature(const StiffnessProfile& p, double theta, double t = 0.0) {
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += p.stiffness(t, (i + 0.5) * theta / n, 0.0);
  return sum * theta / n;
}

TEST(Stiffness, ConstantAndSineGiveKTimesTheta) {
  const auto c = StiffnessProfile::constant(100.0);
  EXPECT_DOUBLE_EQ(c.elastic_torque(3.0, 0.2, 0.0), 20.0);
  const auto s = StiffnessProfile::sine(100.0, 50.0, 1.0, 0.0);
  EXPECT_NEAR(s.stiffness(0.25, 0.0, 0.0), 150.0, 1e-12);
  EXPECT_NEAR(s.stiffness(0.75, 0.0, 0.0), 50.0, 1e-12);
  EXPECT_NEAR(s.elastic_torque(0.25, 0.1, 0.0), 15.0, 1e-12);
  EXPECT_TRUE(s.time_dependent());
  EXPECT_FALSE(s.angle_dependent());
}

TEST(Stiffness, MechanismSpansZeroTo200AndIsATriangleOverTheStroke) {
  const MechanismGeometry g;
  const auto p = StiffnessProfile::mechanism(g, StiffnessDrive::kLoadAngle);
  EXPECT_NEAR(g.peak_stiffness(), 200.0, 2.0);
  EXPECT_DOUBLE_EQ(p.stiffness(0, 0.0, 0), 0.0);
  EXPECT_NEAR(p.stiffness(0, std::numbers::pi / 2, 0), g.peak_stiffness(), 1e-9);
  EXPECT_NEAR(p.stiffness(0, std::numbers::pi, 0), 0.0, 1e-9);
  // Eq. 2's two branches, at θ0 = π: K = c·h·θ/θ0² below π/2, c·h·(θ0 − θ)/θ0² above.
  const double c = 12 * g.E * g.inertia_moment() / (g.l * g.l * g.l) * (g.e - g.r_t * g.e / g.r);
  EXPECT_NEAR(p.stiffness(0, 0.4, 0), c * g.h * 0.4 / (g.theta0 * g.theta0), 1e-9);
  EXPECT_NEAR(p.stiffness(0, 2.0, 0), c * g.h * (g.theta0 - 2.0) / (g.theta0 * g.theta0), 1e-9);
  EXPECT_DOUBLE_EQ(p.stiffness(0, -0.4, 0), p.stiffness(0, 0.4, 0));  // symmetric cam
}

TEST(Stiffness, MechanismTorqueIsTheIntegralOfK) {
  const auto p = StiffnessProfile::mechanism(MechanismGeometry{}, StiffnessDrive::kLoadAngle);
  for (double theta : {0.1, 0.7, 1.5, 2.5, 4.0, 7.5, -0.3, -2.2}) {
    EXPECT_NEAR(p.elastic_torque(0, theta, 0), quadrature(p, theta), 1e-5) << theta;
  }
}

TEST(Stiffness, ChainDrivenMechanismUsesTheta1) {
  const auto p = StiffnessProfile::mechanism(MechanismGeometry{}, StiffnessDrive::kChainAngle);
  EXPECT_TRUE(p.needs_chain());
  EXPECT_NEAR(p.elastic_torque(0, 0.2, std::numbers::pi / 2),
              0.2 * p.stiffness(0, 0, 1.5707963267948966), 1e-9);
}

TEST(Stiffness, TableInterpolatesAndIntegrates) {
  StiffnessTable t;
  t.over_time = false;
  t.x = {-1.0, 0.0, 0.5, 1.0};
  t.K = {50.0, 100.0, 200.0, 120.0};
  const auto p = StiffnessProfile::table(t, StiffnessDrive::kLoadAngle);
  EXPECT_DOUBLE_EQ(p.stiffness(0, 0.25, 0), 150.0);
  EXPECT_DOUBLE_EQ(p.stiffness(0, 3.0, 0), 120.0);  // held beyond the ends
  for (double theta : {0.3, 0.9, 1.7, -0.5, -2.0}) {
    EXPECT_NEAR(p.elastic_torque(0, theta, 0), quadrature(p, theta), 1e-6) << theta;
  }
  StiffnessTable bad = t;
  bad.x = {0.0, 0.0, 1.0, 2.0};
  EXPECT_THROW(StiffnessProfile::table(bad, StiffnessDrive::kLoadAngle), std::invalid_argument);
}

TEST(Stiffness, TableAtANanAngleIsNanWithoutReadingPastTheTable) {
  // A NaN angle compares false with every point: upper_bound returned end() and table_k read
  // x[n] and K[n] (found under ASan). K and T_vs are now NaN, read from nowhere.
  StiffnessTable t;
  t.over_time = false;
  t.x = {0.0, 1.0};
  t.K = {100.0, 200.0};
  const auto p = StiffnessProfile::table(t, StiffnessDrive::kLoadAngle);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(p.stiffness(0, nan, 0)));
  EXPECT_TRUE(std::isnan(p.elastic_torque(0, nan, 0)));
  t.over_time = true;
  const auto q = StiffnessProfile::table(t, StiffnessDrive::kLoadAngle);
  EXPECT_TRUE(std::isnan(q.stiffness(nan, 0.1, 0)));
  EXPECT_DOUBLE_EQ(q.stiffness(0.5, 0.1, 0), 150.0);
}

TEST(Stiffness, TableOverTimeScalesTheta) {
  StiffnessTable t;
  t.over_time = true;
  t.x = {0.0, 1.0};
  t.K = {100.0, 200.0};
  const auto p = StiffnessProfile::table(t, StiffnessDrive::kLoadAngle);
  EXPECT_DOUBLE_EQ(p.elastic_torque(0.5, 0.1, 0), 15.0);
}

}  // namespace
}  // namespace vsa
