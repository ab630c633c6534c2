// The paper's Section 3 claims, each measured on the shipped studies at the paper's setting
// (RK4, h = 1e-6, 4 s). docs/model.md tabulates the numbers these tests measure.
#include <gtest/gtest.h>

#include <map>

#include "test_util.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

using Runs = std::map<std::string, std::vector<Sample>>;

// Each study is run once for the whole suite.
const Runs& runs_of(const std::string& file) {
  static std::map<std::string, Runs> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  Runs r;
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

// Fraction of the run during which the load nearly stands still (|θ̇| < 0.02 rad/s).
double dwell_fraction(const std::vector<Sample>& v) {
  std::size_t n = 0;
  for (const Sample& s : v) n += std::abs(s.omega) < 0.02;
  return static_cast<double>(n) / static_cast<double>(v.size());
}

TEST(Section3, FrictionLowersTheAmplitudeOfThetaAndThetaPm) {
  const Runs& r = runs_of("fig2_friction_constant_k.json");
  const auto& with = r.at("with friction");
  const auto& without = r.at("without friction");
  EXPECT_LT(test::max_abs(with, &Sample::theta, after(1.0)),
            test::max_abs(without, &Sample::theta, after(1.0)));
  EXPECT_LT(test::max_abs(with, &Sample::theta_pm, after(1.0)),
            test::max_abs(without, &Sample::theta_pm, after(1.0)));
}

TEST(Section3, FrictionDelaysThePeaks) {
  const Runs& r = runs_of("fig2_friction_constant_k.json");
  EXPECT_GT(first_peak_time(r.at("with friction")), first_peak_time(r.at("without friction")));
}

TEST(Section3, WithFrictionTheLoadDwellsNearZeroVelocityAtReversals) {
  const Runs& r = runs_of("fig2_friction_constant_k.json");
  EXPECT_GT(dwell_fraction(r.at("with friction")), 3.0 * dwell_fraction(r.at("without friction")));
}

TEST(Section3, ThetaAndThetaPmDifferBecauseTheTransmissionIsCompliant) {
  const auto& v = runs_of("fig2_friction_constant_k.json").at("with friction");
  double worst = 0.0;
  for (const Sample& s : v) worst = std::max(worst, std::abs(s.theta_pm - s.theta));
  // The twist carries T_a ≈ 25 N·m peak: 25 / K_a = 1.8 mrad.
  EXPECT_GT(worst, 1.5e-3);
  EXPECT_LT(worst, 2.5e-3);
}

TEST(Section3, GravityLowersTheAmplitude) {
  for (const char* file : {"fig3_gravity_constant_k.json", "fig5_gravity_variable_k.json"}) {
    const Runs& r = runs_of(file);
    EXPECT_LT(test::max_abs(r.at("with gravity"), &Sample::theta, after(1.0)),
              test::max_abs(r.at("without gravity"), &Sample::theta, after(1.0)))
        << file;
  }
}

// K = 100 + 50·sin 2πt is stiffer than 100 in the first half of each period and softer in the
// second: |θ| is smaller, then larger, than at constant stiffness.
TEST(Section3, VariableStiffnessShrinksTheFirstHalfAndGrowsTheSecondHalf) {
  const auto& constant = runs_of("fig2_friction_constant_k.json").at("with friction");
  const auto& variable = runs_of("fig4_friction_variable_k.json").at("with friction");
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
  const Runs& r = runs_of("fig4_friction_variable_k.json");
  EXPECT_LT(test::max_abs(r.at("with friction"), &Sample::theta, after(1.0)),
            test::max_abs(r.at("without friction"), &Sample::theta, after(1.0)));
}

}  // namespace
}  // namespace vsa
