// The paper's Section 3 claims, each measured on the shipped studies at the paper's setting
// (RK4, h = 1e-6, 4 s). docs/model.md tabulates the numbers these tests measure. One definition
// throughout: everything is measured after t = 1 s (the start-up transient), except the first
// peak (the first period's by its nature) and the half-period comparison, which holds in every
// period.
#include <gtest/gtest.h>

#include <map>

#include "test_util.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

using SampleRuns = std::map<std::string, std::vector<Sample>>;

// Each study is run once for the whole suite.
const SampleRuns& sample_runs_of(const std::string& file) {
  static std::map<std::string, SampleRuns> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  SampleRuns r;
  for (const Variant& v : load_study(test::study_path(file)).variants) r[v.label] = run(v.scenario);
  return cache[file] = std::move(r);
}

auto after(double t0) {
  return [t0](const Sample& s) { return s.t >= t0; };
}
auto within(double a, double b) {
  return [a, b](const Sample& s) { return s.t >= a && s.t < b; };
}

// Time of the largest θ within the first half period: when the first peak is reached.
double first_peak_time(const std::vector<Sample>& v) {
  double best = -1.0, t = 0.0;
  for (const Sample& s : v) {
    if (s.t < 0.5 && s.theta > best) {
      best = s.theta;
      t = s.t;
    }
  }
  return t;
}

constexpr double kSettled = 1.0;  // s: measurements start here

// Fraction of the time after kSettled during which the load nearly stands still (|θ̇| < 0.02
// rad/s): the friction hysteresis of the figures, where the load sticks at each reversal.
double dwell_fraction(const std::vector<Sample>& v) {
  std::size_t n = 0, all = 0;
  for (const Sample& s : v) {
    if (s.t < kSettled) continue;
    n += std::abs(s.omega) < 0.02;
    ++all;
  }
  return static_cast<double>(n) / static_cast<double>(all);
}

// Largest |x| after kSettled where `keep` holds for K.
double max_abs_where(const std::vector<Sample>& v, double Sample::*x, bool (*keep)(double K)) {
  double m = 0.0;
  for (const Sample& s : v) {
    if (s.t >= kSettled && keep(s.K)) m = std::max(m, std::abs(s.*x));
  }
  return m;
}
bool stiff(double K) {
  return K > 125.0;
}  // K = 100 + 50 sin 2πt: the stiff quarter
bool soft(double K) {
  return K < 75.0;
}  // and the soft one

TEST(Section3, FrictionLowersTheAmplitudeOfThetaAndThetaPm) {
  const SampleRuns& r = sample_runs_of("fig2_friction_constant_k.json");
  const auto& with = r.at("with friction");
  const auto& without = r.at("without friction");
  EXPECT_LT(test::max_abs(with, &Sample::theta, after(1.0)),
            test::max_abs(without, &Sample::theta, after(1.0)));
  EXPECT_LT(test::max_abs(with, &Sample::theta_pm, after(1.0)),
            test::max_abs(without, &Sample::theta_pm, after(1.0)));
}

TEST(Section3, FrictionDelaysThePeaks) {
  const SampleRuns& r = sample_runs_of("fig2_friction_constant_k.json");
  EXPECT_GT(first_peak_time(r.at("with friction")), first_peak_time(r.at("without friction")));
}

TEST(Section3, WithFrictionTheLoadDwellsNearZeroVelocityAtReversals) {
  const SampleRuns& r = sample_runs_of("fig2_friction_constant_k.json");
  EXPECT_GT(dwell_fraction(r.at("with friction")), 3.0 * dwell_fraction(r.at("without friction")));
}

TEST(Section3, ThetaAndThetaPmDifferBecauseTheTransmissionIsCompliant) {
  const auto& v = sample_runs_of("fig2_friction_constant_k.json").at("with friction");
  double worst = 0.0;
  for (const Sample& s : v) {
    if (s.t >= kSettled) worst = std::max(worst, std::abs(s.theta_pm - s.theta));
  }
  // The twist carries T_a ≈ 25 N·m peak: 25 / K_a = 1.8 mrad.
  EXPECT_GT(worst, 1.5e-3);
  EXPECT_LT(worst, 2.5e-3);
}

TEST(Section3, GravityLowersTheAmplitude) {
  for (const char* file : {"fig3_gravity_constant_k.json", "fig5_gravity_variable_k.json"}) {
    const SampleRuns& r = sample_runs_of(file);
    EXPECT_LT(test::max_abs(r.at("with gravity"), &Sample::theta, after(1.0)),
              test::max_abs(r.at("without gravity"), &Sample::theta, after(1.0)))
        << file;
  }
}

// K = 100 + 50·sin 2πt is stiffer than 100 in the first half of each period and softer in the
// second: |θ| is smaller, then larger, than at constant stiffness.
TEST(Section3, VariableStiffnessShrinksTheFirstHalfAndGrowsTheSecondHalf) {
  const auto& constant = sample_runs_of("fig2_friction_constant_k.json").at("with friction");
  const auto& variable = sample_runs_of("fig4_friction_variable_k.json").at("with friction");
  for (int p = 0; p < 4; ++p) {
    EXPECT_LT(test::max_abs(variable, &Sample::theta, within(p, p + 0.5)),
              test::max_abs(constant, &Sample::theta, within(p, p + 0.5)))
        << "period " << p;
    EXPECT_GT(test::max_abs(variable, &Sample::theta, within(p + 0.5, p + 1.0)),
              test::max_abs(constant, &Sample::theta, within(p + 0.5, p + 1.0)))
        << "period " << p;
  }
}

TEST(Section3, FrictionStillLowersTheAmplitudeAtVariableStiffness) {
  const SampleRuns& r = sample_runs_of("fig4_friction_variable_k.json");
  EXPECT_LT(test::max_abs(r.at("with friction"), &Sample::theta, after(1.0)),
            test::max_abs(r.at("without friction"), &Sample::theta, after(1.0)));
}

// Paper: "the hysteresis due to friction is reduced by gravity". The model agrees in direction:
// the dwell at the reversals is shorter with gravity, weakly at K = 100 (3.02 % against 3.04 %),
// by 11 % at variable K (4.03 % against 4.53 %).
TEST(Section3, GravityShortensTheFrictionDwell) {
  const SampleRuns& k100 = sample_runs_of("fig3_gravity_constant_k.json");
  EXPECT_LT(dwell_fraction(k100.at("with gravity")), dwell_fraction(k100.at("without gravity")));
  const SampleRuns& variable = sample_runs_of("fig5_gravity_variable_k.json");
  EXPECT_LT(dwell_fraction(variable.at("with gravity")),
            0.95 * dwell_fraction(variable.at("without gravity")));
}

// Paper (Figure 4, enlarged view A): the friction hysteresis is more obvious at variable
// stiffness. Model: the dwell is 4.03 % at variable K against 3.02 % at K = 100.
TEST(Section3, FrictionHysteresisIsLargerAtVariableStiffness) {
  EXPECT_GT(
      dwell_fraction(sample_runs_of("fig4_friction_variable_k.json").at("with friction")),
      1.2 * dwell_fraction(sample_runs_of("fig2_friction_constant_k.json").at("with friction")));
}

// Paper (Figure 4b): the velocity fluctuates less as K rises. Model: max |θ̇| is 1.15 rad/s
// where K > 125 against 3.23 rad/s where K < 75.
TEST(Section3, TheLoadVelocitySwingsLessWhereTheStiffnessIsHigh) {
  const auto& v = sample_runs_of("fig4_friction_variable_k.json").at("with friction");
  EXPECT_LT(max_abs_where(v, &Sample::omega, stiff), 0.5 * max_abs_where(v, &Sample::omega, soft));
}

// Paper (Figure 5a): gravity's effect is reduced at the high-stiffness point. Model: gravity moves
// θ by at most 0.93 mrad where K > 125 against 5.6 mrad where K < 75.
TEST(Section3, GravityMattersLessWhereTheStiffnessIsHigh) {
  const SampleRuns& r = sample_runs_of("fig5_gravity_variable_k.json");
  const auto& with = r.at("with gravity");
  const auto& without = r.at("without gravity");
  ASSERT_EQ(with.size(), without.size());
  std::vector<Sample> difference = with;
  for (std::size_t i = 0; i < with.size(); ++i) difference[i].theta -= without[i].theta;
  EXPECT_LT(max_abs_where(difference, &Sample::theta, stiff),
            0.3 * max_abs_where(difference, &Sample::theta, soft));
}

}  // namespace
}  // namespace vsa
