// loop.velocity_source (issue 12): the controller's θ̇ and θ̇_pm from the plant ("ideal") or from
// the rig's control::VelocityEstimator over the quantised encoder counts ("encoder").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "test_util.hpp"
#include "vsa/control/velocity_estimator.hpp"
#include "vsa/core/controller.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Figure 7's LMIDOB+SMC at 10 kHz over the first 50 ms, one output per control instant.
Scenario sampled_fig7() {
  Scenario s = load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  s.loop.sample_period = 1e-4;
  s.sim.duration = 0.05;
  s.sim.output_dt = 1e-4;
  return s;
}

double max_abs_e1_after(const std::vector<Sample>& run, double t_skip) {
  double worst = 0.0;
  for (const Sample& x : run) {
    if (x.t > t_skip) worst = std::max(worst, std::abs(x.e1));
  }
  return worst;
}

// Replays the run's control instants through a controller of our own, as the rig would run them:
// the output at t_k = k·T holds the state at t_k and the command computed at t_(k−1) (instant k's
// control runs at the start of the following step). At the instants where `estimated(k)`, θ̇ and
// θ̇_pm come from estimators fed the counts (2^bits per turn, or 1 µrad each for bits = 0) at
// k·100 µs; they start afresh at the first instant of each such stretch.
using Instants = std::function<bool(std::size_t)>;
const Instants kNever = [](std::size_t) { return false; };
const Instants kAlways = [](std::size_t) { return true; };
std::vector<double> replayed_commands(const Scenario& s, const std::vector<Sample>& run,
                                      const Instants& estimated) {
  const std::unique_ptr<Controller> c = make_controller(s.controller, controller_model(s));
  const int bits = s.loop.encoder_bits;
  const double q = bits > 0 ? 2.0 * kPi / std::ldexp(1.0, bits) : 1e-6;
  auto quantised = [&](double angle) { return bits > 0 ? q * std::round(angle / q) : angle; };
  control::VelocityEstimator omega(q, s.loop.velocity_cutoff_Hz);
  control::VelocityEstimator omega_pm(q, s.loop.velocity_cutoff_Hz);
  std::vector<double> T_pm;
  for (std::size_t k = 0; k + 1 < run.size(); ++k) {
    const Sample& x = run[k];
    Measurement y{x.t, quantised(x.theta), x.omega, quantised(x.theta_pm), x.omega_pm, x.theta1};
    if (estimated(k)) {
      if (k == 0 || !estimated(k - 1)) omega.reset(), omega_pm.reset();
      const auto t_us = static_cast<std::uint32_t>(k * 100);  // T = 100 µs
      y.omega = omega.update(std::llround(y.theta / q), t_us);
      y.omega_pm = omega_pm.update(std::llround(y.theta_pm / q), t_us);
    }
    T_pm.push_back(c->update(y, s.reference.sample(x.t), s.loop.sample_period).T_pm);
  }
  return T_pm;
}

// The commands of the run, instant by instant (the output after each instant holds it).
std::vector<double> commands_of(const std::vector<Sample>& run) {
  std::vector<double> T_pm;
  for (std::size_t k = 1; k < run.size(); ++k) T_pm.push_back(run[k].T_pm);
  return T_pm;
}

TEST(VelocitySource, EncoderGivesTheControllerTheEstimatorsVelocityOfTheSameCounts) {
  Scenario s = sampled_fig7();
  s.loop.encoder_bits = 12;  // coarse: 1.5 mrad per count, so the estimate is far from θ̇
  s.loop.velocity_source = VelocitySource::kEncoder;
  s.loop.velocity_cutoff_Hz = 500.0;
  const std::vector<Sample> run = vsa::run(s);
  const std::vector<double> got = commands_of(run);
  const std::vector<double> estimated = replayed_commands(s, run, kAlways);
  const std::vector<double> ideal = replayed_commands(s, run, kNever);
  ASSERT_EQ(got.size(), 500u);
  ASSERT_EQ(estimated.size(), got.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k], estimated[k]) << "instant " << k;  // the same arithmetic: bit-identical
    differ += got[k] != ideal[k];
  }
  EXPECT_GT(differ, got.size() * 9 / 10);  // and not what the plant's θ̇ would command
}

TEST(VelocitySource, IdealGivesTheControllerThePlantsVelocityWhateverTheCutoff) {
  Scenario s = sampled_fig7();
  s.loop.encoder_bits = 12;
  const std::vector<Sample> run = vsa::run(s);
  const std::vector<double> got = commands_of(run);
  const std::vector<double> ideal = replayed_commands(s, run, kNever);
  ASSERT_EQ(ideal.size(), got.size());
  for (std::size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got[k], ideal[k]) << "instant " << k;
  s.loop.velocity_cutoff_Hz = 7.0;  // the estimator's setting does not reach an ideal loop
  const std::vector<Sample> again = vsa::run(s);
  ASSERT_EQ(again.size(), run.size());
  for (std::size_t k = 0; k < run.size(); ++k) ASSERT_EQ(again[k].theta, run[k].theta);
}

// An ideal encoder (bits = 0) gives the estimator the rig's own 1 µrad counts; the controller's
// angles stay unquantised.
TEST(VelocitySource, AnIdealEncoderIsCountedInMicroradiansAsOnTheRig) {
  Scenario s = sampled_fig7();
  s.loop.velocity_source = VelocitySource::kEncoder;
  s.loop.velocity_cutoff_Hz = 500.0;
  const std::vector<Sample> run = vsa::run(s);
  const std::vector<double> got = commands_of(run), estimated = replayed_commands(s, run, kAlways);
  ASSERT_EQ(estimated.size(), got.size());
  for (std::size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got[k], estimated[k]) << "instant " << k;
}

// The numbers of docs/model.md ("Velocity from the encoder"): Figure 7 at 10 kHz, max |e1| after
// 0.5 s is 5.77 µrad with the plant's θ̇ and 6.12 µrad with the estimator at f_c = 500 Hz; the
// bound is 2.5× the estimator's.
TEST(VelocitySource, TheEstimatorInTheLoopTracksFigure7At500Hz) {
  Scenario s = load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  s.loop.sample_period = 1e-4;
  s.loop.velocity_source = VelocitySource::kEncoder;
  s.loop.velocity_cutoff_Hz = 500.0;
  EXPECT_LT(max_abs_e1_after(vsa::run(s), 0.5), 2.5 * 6.12e-6);
}

// At f_c = 100 Hz (the default until issue 12 measured this) the filter's lag (τ = 1.6 ms) is too
// much for the paper's gains: a limit cycle of 0.15 rad and ±18 kN·m (docs/model.md), not
// tracking. The default, 500 Hz, tracks.
TEST(VelocitySource, ACutoffOf100HzIsTooLowForThePapersGainsAndTheDefaultTracks) {
  Scenario s = load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  s.loop.sample_period = 1e-4;
  s.sim.duration = 1.0;
  s.loop.velocity_source = VelocitySource::kEncoder;
  ASSERT_EQ(s.loop.velocity_cutoff_Hz, control::kDefaultVelocityCutoff_Hz);
  EXPECT_LT(max_abs_e1_after(vsa::run(s), 0.5), 2.5 * 6.12e-6);
  s.loop.velocity_cutoff_Hz = 100.0;
  EXPECT_GT(max_abs_e1_after(vsa::run(s), 0.5), 0.01);
}

TEST(VelocitySource, EncoderNeedsASampledLoop) {
  const nlohmann::json closed = {{"controller", {{"type", "pd"}}},
                                 {"loop", {{"velocity_source", "encoder"}}}};
  EXPECT_TRUE(test::error_of(closed).find("key 'loop.sample_period': must be >= 1e-06 s with "
                                          "loop.velocity_source = encoder") != std::string::npos)
      << test::error_of(closed);
  EXPECT_EQ(test::error_of(closed, {"loop.sample_period=1e-4"}), "");
  // Open loop has no controller to give a velocity to.
  EXPECT_EQ(test::error_of({{"loop", {{"velocity_source", "encoder"}}}}), "");
}

TEST(VelocitySource, TheCutoffIsCheckedOnlyWhenTheEstimatorRuns) {
  const nlohmann::json j = {{"controller", {{"type", "pd"}}},
                            {"loop", {{"sample_period", 1e-4}, {"velocity_cutoff_Hz", 0}}}};
  EXPECT_EQ(test::error_of(j), "");
  EXPECT_TRUE(test::error_of(j, {"loop.velocity_source=encoder"})
                  .find("key 'loop.velocity_cutoff_Hz': must be > 0") != std::string::npos)
      << test::error_of(j, {"loop.velocity_source=encoder"});
  EXPECT_TRUE(test::error_of(j, {"loop.velocity_source=estimated"}).find("loop.velocity_source") !=
              std::string::npos);
}

// A live edit of the source starts the estimators afresh at the next instant (it only primes them:
// θ̇ = 0 there) with the controller's state kept, as a rig whose estimator starts then: back on
// "encoder" after a stretch of "ideal", the last counts before the stretch do not count.
TEST(VelocitySource, ALiveSwitchToTheEncoderPrimesTheEstimatorsAtTheNextInstant) {
  Scenario ideal = sampled_fig7();
  ideal.loop.encoder_bits = 12;
  Scenario encoder = ideal;
  encoder.loop.velocity_source = VelocitySource::kEncoder;
  Simulation sim(encoder);
  std::vector<Sample> run{sim.current()};
  for (int i = 0; i < 100; ++i) run.push_back(sim.advance());
  sim.update_scenario(ideal);
  for (int i = 0; i < 100; ++i) run.push_back(sim.advance());
  sim.update_scenario(encoder);
  while (!sim.finished()) run.push_back(sim.advance());
  const std::vector<double> got = commands_of(run);
  const std::vector<double> expected =
      replayed_commands(encoder, run, [](std::size_t k) { return k < 100 || k >= 200; });
  ASSERT_EQ(expected.size(), got.size());
  for (std::size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got[k], expected[k]) << "instant " << k;
}

}  // namespace
}  // namespace vsa
