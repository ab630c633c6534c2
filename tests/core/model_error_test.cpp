// controller.model_J_ratio: the controller's nominal load inertia J_model = ratio · J. At 1 the run
// is the one without the key, bit for bit; at 2 the observer's estimate T̂d carries the inertia
// error. From Eq. 9–11, T̂d = z1 − θ̇/X follows dT̂d/dt = L1·(u − J_model·θ̈ − T̂d), L1 = 1/(X·J_model),
// with u = T_a − C·θ̇ − G2 − T_vs = J·θ̈ + T_d: T̂d is the first-order lag F of
// T_d − (J_model − J)·θ̈.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_util.hpp"
#include "vsa/core/controller.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

// Figure 7's DOB-SMC for 1 s at 10 µs, samples every 0.1 ms.
Scenario fig7_with(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"sim.dt=1e-5", "sim.duration=1", "sim.output_dt=1e-4"};
  all.insert(all.end(), sets.begin(), sets.end());
  return load_study(test::study_path("fig7_tracking_constant_k.json"), all).variants.at(0).scenario;
}

std::vector<Sample> run_all(const Scenario& s) {
  Simulation sim(ValidatedScenario::check(s, "test"));
  std::vector<Sample> out{sim.current()};
  while (!sim.finished()) out.push_back(sim.advance());
  return out;
}

TEST(ModelError, RatioOneIsTheRunWithoutTheKeyBitForBit) {
  const Scenario plain = fig7_with();
  const Scenario one = fig7_with({"controller.model_J_ratio=1"});
  EXPECT_EQ(plain.model_J_ratio, 1.0);
  EXPECT_EQ(controller_model(one).J, plain.plant.J);
  const std::vector<Sample> a = run_all(plain), b = run_all(one);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].theta, b[i].theta) << i;
    ASSERT_EQ(a[i].T_pm, b[i].T_pm) << i;
    ASSERT_EQ(a[i].T_d_hat, b[i].T_d_hat) << i;
  }
}

TEST(ModelError, RatioTwoPutsTheInertiaErrorIntoTheObserversEstimate) {
  const Scenario s = fig7_with({"controller.model_J_ratio=2"});
  const ControllerModel m = controller_model(s);
  ASSERT_EQ(m.J, 2.0 * s.plant.J);
  const std::vector<Sample> run = run_all(s);
  // F applied to T_d and to θ̈ (as L1·(θ̇ − F θ̇): no differentiation), input held over each
  // 0.1 ms between samples (L1·Δt ≈ 7e-4).
  const double L1 = 1.0 / (s.controller.X * m.J);
  double f_td = 0.0, f_omega = run[0].omega;
  double worst_with = 0.0, worst_without = 0.0, term_peak = 0.0;
  for (std::size_t i = 1; i < run.size(); ++i) {
    const double h = run[i].t - run[i - 1].t;
    const double a = std::exp(-L1 * h);
    f_td = run[i].T_d + (f_td - run[i].T_d) * a;
    f_omega = run[i].omega + (f_omega - run[i].omega) * a;
    const double f_accel = L1 * (run[i].omega - f_omega);
    const double term = -(m.J - s.plant.J) * f_accel;  // −(J_model − J)·F θ̈
    if (run[i].t < 0.2) continue;                      // past the start's transient
    term_peak = std::max(term_peak, std::abs(term));
    worst_with = std::max(worst_with, std::abs(run[i].T_d_hat - (f_td + term)));
    worst_without = std::max(worst_without, std::abs(run[i].T_d_hat - f_td));
  }
  // The term peaks at 0.21 N·m (θ̈d peaks at 4π²·0.384 ≈ 15 rad/s²); the estimate follows
  // F(T_d) plus the term to 3e-4 N·m and, without the term, misses by its whole size.
  EXPECT_GT(term_peak, 0.1);
  EXPECT_LT(worst_with, 0.01 * term_peak);
  EXPECT_GT(worst_without, 0.9 * term_peak);
}

}  // namespace
}  // namespace vsa
