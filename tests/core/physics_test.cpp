// The plant of Eq. 1 obeys physics: energy, statics, friction laws and the integrator's order.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"
#include "vsa/core/friction.hpp"
#include "vsa/core/plant.hpp"
#include "vsa/core/rk4.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

// Largest relative energy drift over a run, sampled at every output.
double energy_drift(const Scenario& s) {
  const PlantModel m = plant_model(s);
  const double e0 = mechanical_energy(s.initial, m);
  Simulation sim(s);
  double worst = 0.0;
  while (!sim.finished()) {
    const Sample c = sim.advance();
    StateVector x{};
    x[kTheta] = c.theta;
    x[kOmega] = c.omega;
    x[kThetaPm] = c.theta_pm;
    x[kOmegaPm] = c.omega_pm;
    worst = std::max(worst, std::abs(mechanical_energy(x, m) - e0) / e0);
  }
  return worst;
}

TEST(Physics, EnergyIsConservedWithoutFrictionGravityAndDamping) {
  Scenario s = test::conservative_scenario();
  s.sim.duration = 1.0;
  s.initial[kTheta] = s.initial[kThetaPm] = 0.1;  // the 11.7 Hz load mode, √(K/J)/2π
  EXPECT_LT(energy_drift(s), 1e-10);
}

// RK4 is slightly dissipative: per step a mode of frequency ω keeps |R(ihω)|² ≈ 1 − (hω)⁶/72 of its
// energy. Exciting the 2.6 kHz transmission mode must lose no more than that over 1 s.
TEST(Physics, EnergyDriftOfTheStiffModeStaysWithinRk4Dissipation) {
  Scenario s = test::conservative_scenario();
  s.sim.duration = 1.0;
  s.initial[kOmegaPm] = 2.0;
  const PlantParams& p = s.plant;
  const double w = std::sqrt(p.K_a * (1.0 / p.J_pm + 1.0 / p.J));  // rad/s
  const double hw = s.sim.dt * w;
  const double bound = 1e6 * std::pow(hw, 6) / 72.0;  // 10⁶ steps
  const double drift = energy_drift(s);
  EXPECT_LT(drift, bound);
  EXPECT_LT(drift, 1e-6);
}

TEST(Physics, EnergyWithGravityIncludesThePotential) {
  Scenario s = test::conservative_scenario();
  s.gravity = true;
  s.stiffness = StiffnessProfile::constant(0.5);  // weak spring: gravity matters
  s.sim.duration = 0.5;
  s.initial[kTheta] = s.initial[kThetaPm] = 1.0;
  const PlantModel m = plant_model(s);
  const double e0 = mechanical_energy(s.initial, m);
  const std::vector<Sample> out = run(s);
  StateVector x{};
  x[kTheta] = out.back().theta;
  x[kOmega] = out.back().omega;
  x[kThetaPm] = out.back().theta_pm;
  x[kOmegaPm] = out.back().omega_pm;
  EXPECT_NEAR(mechanical_energy(x, m), e0, 1e-9 * e0);
  EXPECT_GT(std::abs(out.back().theta - 1.0), 1e-3);  // it did move
}

TEST(Physics, ConstantTorqueSettlesAtTheStaticDeflections) {
  Scenario s;
  s.friction.enabled = false;
  s.gravity = false;
  s.input = Signal{Signal::Type::kConstant, 10.0};
  s.plant.C = 1.0;  // settles in ~1 s; the static deflections do not depend on damping
  s.sim.duration = 6.0;
  s.sim.dt = 1e-5;
  s.sim.output_dt = 1e-2;
  const Sample end = run(s).back();
  const double T = 10.0, K = 100.0, Ka = s.plant.K_a;
  EXPECT_NEAR(end.theta, T / K, 1e-6 * T / K);
  EXPECT_NEAR(end.theta_pm - end.theta, T / Ka, 1e-6 * T / Ka);
  EXPECT_NEAR(end.omega, 0.0, 1e-6);
}

// LuGre in steady sliding: ż = 0 ⇒ z = g(v)/δ0·sgn v, so T_f = g(v)·sgn v + δ2·v (Stribeck curve).
TEST(Physics, LuGreAtConstantVelocityFollowsTheStribeckCurve) {
  const FrictionParams f;
  const LuGre lugre = LuGre::make(f);
  for (double v : {-0.05, -0.002, -0.0005, 0.0002, 0.001, 0.003, 0.01, 0.5, 2.0}) {
    double z = 0.0;
    const double rate = f.delta0 * std::abs(v) / f.T_c;  // 1/s, fastest decay of z
    const double h = 0.01 / rate;
    for (int i = 0; i < 5000; ++i) z += h * lugre.rate(v, z).dz;  // ≥ 40 time constants
    const double g = f.T_c + (f.T_s - f.T_c) * std::exp(-(v / f.v_s) * (v / f.v_s));
    const double expected = std::copysign(g, v) + f.delta2 * v;
    EXPECT_NEAR(lugre.rate(v, z).torque_Nm, expected, 1e-6) << "v = " << v;
  }
}

// Skipping the exponential beyond the cut-off changes nothing: the Stribeck level is the very
// double the full formula gives, and ż matches Eq. 3 as printed to rounding.
TEST(Physics, LuGreCutoffReturnsTheSameDouble) {
  const FrictionParams f;
  const LuGre lugre = LuGre::make(f);
  EXPECT_GT(lugre.cutoff_x2, 30.0);
  for (double v = -0.05; v < 0.05; v += 1e-6) {
    const double x = v * lugre.inv_v_s;
    const double full = f.T_c + (f.T_s - f.T_c) * std::exp(-x * x);
    ASSERT_EQ(lugre.stribeck(v), full) << "v = " << v;
    const double z = 1e-4;
    const double dz = v - f.delta0 * std::abs(v) * z / full;
    ASSERT_NEAR(lugre.rate(v, z).dz, dz, 1e-15 * std::max(1.0, std::abs(v))) << "v = " << v;
  }
}

// Below the break-away torque the load only preslides: it moves a fraction of a milliradian (the
// bristles deflect, ~T_s/δ0 = 0.13 mrad, plus the inertial overshoot of the step) and then sticks.
// Above it, it slides.
TEST(Physics, TorqueBelowStaticFrictionGivesBoundedPresliding) {
  Scenario s;
  s.gravity = false;
  s.stiffness = StiffnessProfile::constant(0.0);
  s.sim.dt = 1e-6;
  s.sim.duration = 1.0;
  s.sim.output_dt = 1e-3;
  s.input = Signal{Signal::Type::kConstant, 0.2};  // < T_c = 0.28 < T_s = 0.34
  const std::vector<Sample> below = run(s);
  const double bound = 10.0 * s.friction.T_s / s.friction.delta0;  // 1.3 mrad
  for (const Sample& x : below) ASSERT_LT(std::abs(x.theta), bound) << "t = " << x.t;
  EXPECT_NEAR(below.back().theta, below[500].theta, 1e-6);  // stuck after 0.5 s
  EXPECT_LT(std::abs(below.back().omega), 1e-5);
  s.input.amplitude = 0.5;  // > T_s
  const std::vector<Sample> above = run(s);
  EXPECT_GT(above.back().theta, 1.0);
  EXPECT_GT(above.back().omega, 1.0);
}

// RK4's global error falls 16× for each halving of h on a smooth run (a softer transmission and an
// initial motor speed excite the fast mode so that truncation, not rounding, dominates the error).
TEST(Physics, Rk4ConvergesAtFourthOrder) {
  Scenario s;
  s.friction.enabled = false;  // smooth right-hand side
  s.plant.K_a = 1000.0;
  s.initial[kOmegaPm] = 5.0;
  s.sim.duration = 0.1;
  s.sim.output_dt = 0.1;
  auto end_theta = [&](double h) {
    s.sim.dt = h;
    return run(s).back().theta_pm;
  };
  const double ref = end_theta(1e-6);
  const double e1 = std::abs(end_theta(1e-4) - ref);
  const double e2 = std::abs(end_theta(5e-5) - ref);
  const double e3 = std::abs(end_theta(2.5e-5) - ref);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.3);
}

TEST(Physics, SineAnchorMatchesStdSin) {
  for (double theta : {-2.0, -0.3, 0.0, 0.25, 1.4, 3.0}) {
    const SineAnchor a = SineAnchor::at(theta);
    for (double d : {-9e-4, -1e-6, 0.0, 3e-7, 5e-5, 9.9e-4, 0.1}) {
      EXPECT_NEAR(a.sin(theta + d), std::sin(theta + d), 4e-16) << theta << " + " << d;
      const SineAnchor b = a.moved_to(theta + d);
      EXPECT_NEAR(b.sin_theta, std::sin(theta + d), 4e-16);
      EXPECT_NEAR(b.cos_theta, std::cos(theta + d), 4e-16);
    }
  }
}

TEST(Physics, SignalStepperMatchesTheSignalAtEveryStage) {
  const Signal sine{Signal::Type::kSine, 25.0, 0.5, 1.0, 0.3};
  const double h = 1e-6;
  SignalStepper stepper(sine, h);
  for (std::size_t n = 0; n < 20000; ++n) {
    const double t = static_cast<double>(n) * h;
    const StepValues v = stepper.step(n);
    ASSERT_NEAR(v.start, sine.value(t), 1e-12) << n;
    ASSERT_NEAR(v.mid, sine.value(t + 0.5 * h), 1e-12) << n;
    ASSERT_NEAR(v.end, sine.value(t + h), 1e-12) << n;
  }
  const StepValues jump = stepper.step(123456);  // out of sequence: recomputed
  EXPECT_NEAR(jump.start, sine.value(0.123456), 1e-12);
}

TEST(Physics, OpenLoopRunMatchesAPlainRk4OfThePlant) {
  Scenario s;  // Figure 2 conditions, 0.05 s
  s.sim.duration = 0.05;
  s.sim.output_dt = 0.05;
  const PlantModel m = plant_model(s);
  StateVector x{};
  const double h = s.sim.dt;
  for (int n = 0; n < 50000; ++n) {
    auto f = [&](double t, const StateVector& y) {
      return plant_derivative(t, y, PlantInput{s.input.value(t), 0.0, 0.0}, m);
    };
    x = rk4_step(f, n * h, x, h);
  }
  const Sample end = run(s).back();
  EXPECT_NEAR(end.theta, x[kTheta], 1e-12);
  EXPECT_NEAR(end.omega, x[kOmega], 1e-10);
}

TEST(Physics, DivergenceStopsTheRunNamingTimeAndState) {
  Scenario s;
  s.sim.dt = 1e-3;  // far beyond RK4's stability limit for the 2.6 kHz transmission mode
  s.sim.output_dt = 1e-3;
  s.sim.duration = 1.0;
  try {
    run(s);
    FAIL() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("diverged at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("theta_pm="), std::string::npos) << what;
  }
}

// The stiffness-motor chain (Eq. 1 rows 3, 4 and 6) undamped and unforced, started with a twist:
// its energy ½J_sm θ̇_sm² + ½J_1 θ̇_1² + ½K_a1(θ_sm − θ_1)² is conserved but for RK4's own
// dissipation of its 6.4 kHz mode, (hω)⁶/72 per step (as above), and a twist of the chain does not
// leak into the load (constant K: the chain only sets K when it drives it).
TEST(Physics, TheUndampedStiffnessChainConservesItsEnergy) {
  Scenario s = test::conservative_scenario();
  s.chain.enabled = true;
  s.plant.C_sm = s.plant.C_a1 = s.plant.C_1 = 0.0;
  s.stiffness_input = Signal{};
  const PlantModel m = plant_model(s);
  StateVector x{};
  x[kThetaSm] = 0.01;  // rad of twist
  const double e0 = mechanical_energy(x, m);
  const double h = s.sim.dt;
  double worst = 0.0;
  const PlantParams& p = s.plant;
  const double w = std::sqrt(p.K_a1 * (1.0 / p.J_sm + 1.0 / p.J_1));  // rad/s
  const int steps = 20000;                                            // 20 ms, 128 periods
  const double bound = steps * std::pow(h * w, 6) / 72.0;
  for (int n = 0; n < steps; ++n) {
    auto f = [&](double t, const StateVector& y) { return plant_derivative(t, y, {}, m); };
    x = rk4_step(f, n * h, x, h);
    worst = std::max(worst, std::abs(mechanical_energy(x, m) - e0) / e0);
  }
  EXPECT_GT(std::abs(x[kTheta1]), 1e-4);  // the chain did move
  EXPECT_LT(worst, 1.05 * bound);
  EXPECT_GT(worst, 0.5 * bound);  // the formula, not luck: the drift is RK4's
  EXPECT_EQ(x[kTheta], 0.0);
}

// resources/studies/stiffness_chain_drive.json: a constant T_sm drives the chain at the closed-form
// T_sm / (C_sm + C_1) (T_r = 0), and K follows Eq. 2 on the cam angle θ_1 (its rising flank).
TEST(Physics, TheStiffnessChainDrivesKAtTheClosedFormRate) {
  const Study st = load_study(test::study_path("stiffness_chain_drive.json"));
  const Scenario& s = st.variants.at(0).scenario;
  ASSERT_TRUE(s.stiffness.needs_chain());
  const std::vector<Sample> v = run(s);
  const double rate = s.stiffness_input.offset / (s.plant.C_sm + s.plant.C_1);  // rad/s
  const Sample& a = v[v.size() / 4];
  const Sample& b = v[3 * v.size() / 4];
  EXPECT_NEAR((b.theta1 - a.theta1) / (b.t - a.t), rate, 1e-6 * rate);
  const double slope = s.stiffness.geometry().slope();
  for (const Sample* x : {&a, &b}) EXPECT_NEAR(x->K, slope * x->theta1, 1e-9 * x->K) << x->t;
  EXPECT_GT(v.back().K, 3.0 * v.front().K);  // the study sweeps K from 64 to 200 N·m/rad
}

}  // namespace
}  // namespace vsa
