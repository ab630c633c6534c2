// The error-controlled integrator against the paper's fixed step, and live parameter updates.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"
#include "vsa/core/dopri5.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

// The fast setting that `vsa-sim bench` reports: DOPRI5, rtol 1e-5, atol 1e-7, steps ≤ 0.2 ms.
Scenario fast(Scenario s) {
  s.sim.integrator = IntegratorType::kDopri5;
  s.sim.rtol = 1e-5;
  s.sim.atol = 1e-7;
  s.sim.max_dt = 2e-4;
  return s;
}

TEST(Integrators, FastSettingStaysWithinOneMicroradianOfThePaperSetting) {
  const Study st = load_study(test::study_path("fig2_friction_constant_k.json"));
  for (const Variant& v : st.variants) {
    const std::vector<Sample> ref = run(v.scenario);
    Simulation quick(fast(v.scenario));
    std::vector<Sample> out{quick.current()};
    while (!quick.finished()) out.push_back(quick.advance());
    ASSERT_EQ(out.size(), ref.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      worst = std::max(worst, std::abs(out[i].theta - ref[i].theta));
    }
    EXPECT_LT(worst, 1e-6) << v.label;
    EXPECT_LT(quick.steps(), 40000u) << "steps are not tied to the output grid";
  }
}

TEST(Integrators, HermiteInterpolationIsThirdOrder) {
  // x(t) = sin t, ẋ = cos t on a step of size h: the midpoint error falls ~16× per halving.
  auto err = [](double h) {
    StateVector x0{}, f0{}, x1{}, f1{};
    x0[0] = std::sin(1.0);
    f0[0] = std::cos(1.0);
    x1[0] = std::sin(1.0 + h);
    f1[0] = std::cos(1.0 + h);
    return std::abs(hermite(x0, f0, x1, f1, h, 0.5)[0] - std::sin(1.0 + 0.5 * h));
  };
  EXPECT_NEAR(std::log2(err(0.1) / err(0.05)), 4.0, 0.1);
}

TEST(Integrators, ClosedLoopNeedsASamplePeriodWithDopri5) {
  Scenario s = fast(Scenario{});
  s.controller.type = ControllerType::kDobSmc;
  EXPECT_THROW(Simulation{s}, ScenarioError);
  s.loop.sample_period = 1e-4;
  s.sim.duration = 0.05;
  EXPECT_NO_THROW(run(s));
}

TEST(Simulation, LiveUpdateTogglesFrictionMidRun) {
  Scenario s;
  s.sim.duration = 2.0;
  s.sim.dt = 1e-5;
  s.sim.output_dt = 1e-3;
  Simulation sim(s);
  while (sim.time() < 0.999) sim.advance();
  Scenario frictionless = s;
  frictionless.friction.enabled = false;
  sim.update_scenario(frictionless);
  double T_f = 0.0;
  while (!sim.finished()) T_f = std::max(T_f, std::abs(sim.advance().T_f));
  EXPECT_EQ(T_f, 0.0);
  EXPECT_NEAR(sim.time(), 2.0, 1e-9);  // time went on, nothing restarted
  sim.reset();
  EXPECT_EQ(sim.time(), 0.0);
}

}  // namespace
}  // namespace vsa

namespace vsa {
namespace {

// The closed-loop fast setting (RK4, h = 2e-5 s, the controller updated every step) that a GUI
// re-runs while a slider moves: within 1 µrad of the paper setting on Figure 7's observer run.
TEST(Integrators, ClosedLoopFastSettingStaysWithinOneMicroradian) {
  const Scenario paper =
      load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  Scenario quick = paper;
  quick.sim.dt = 2e-5;
  const std::vector<Sample> a = run(paper), b = run(quick);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i].theta - b[i].theta));
  EXPECT_LT(worst, 1e-6);
}

TEST(Simulation, NoiseIsReproducibleAndQuantisationShowsInTheError) {
  Scenario s = load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  s.sim.duration = 0.5;
  s.loop.sample_period = 1e-5;
  s.loop.noise_rad_s = 1e-3;
  const std::vector<Sample> a = run(s), b = run(s);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].theta, b[i].theta);
  s.loop.seed = 2;
  EXPECT_NE(run(s).back().theta, a.back().theta);
  s.loop.noise_rad_s = 0.0;
  s.loop.encoder_bits = 12;  // 1.5 mrad per count
  double worst = 0.0;
  for (const Sample& x : run(s)) {
    if (x.t > 0.2) worst = std::max(worst, std::abs(x.e1));
  }
  EXPECT_GT(worst, 1e-4);                           // far above the ideal loop's µrad
  EXPECT_LT(worst, 2.0 * 3.14159265358979 / 4096);  // but within about a count
}

// loop.delay_periods = d: the motor gets each command d control periods after its sample. The
// first command (computed at t = 0 from the same initial state in both runs) is applied over
// (0, T] without delay and over (d·T, (d+1)·T] with it; before that the delayed motor gets zero.
TEST(Simulation, ADelayedCommandReachesTheMotorDPeriodsLater) {
  Scenario s = load_study(test::study_path("fig7_tracking_constant_k.json")).variants[0].scenario;
  s.sim.duration = 1e-3;  // five periods of delay at 10 kHz: before the delay destabilises it
  s.sim.output_dt = 1e-5;
  s.loop.sample_period = 1e-4;
  const std::vector<Sample> now = run(s);
  s.loop.delay_periods = 3;
  const std::vector<Sample> late = run(s);
  ASSERT_EQ(now.size(), late.size());
  const std::size_t per_period = 10;  // output samples per control period
  for (std::size_t i = 1; i <= 3 * per_period; ++i) EXPECT_EQ(late[i].T_pm, 0.0) << late[i].t;
  for (std::size_t i = 1; i <= per_period; ++i) {
    EXPECT_NE(now[i].T_pm, 0.0);
    EXPECT_EQ(late[i + 3 * per_period].T_pm, now[i].T_pm) << now[i].t;
  }
}

}  // namespace
}  // namespace vsa
