// The linearised plant and controller, the sampled loop and its margins (issue 14, items 1, 2).
#include "vsa/core/linearise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "test_util.hpp"
#include "vsa/control/laws.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The Figure 7 study's DOB-SMC variant (the paper's gains; friction and gravity on).
Scenario fig7() {
  return load_study(test::study_path("fig7_tracking_constant_k.json")).variants.at(0).scenario;
}

// The plant without any damping: its poles and zeros lie on the imaginary axis.
Scenario undamped(double K, bool gravity) {
  Scenario s;
  s.plant.C = s.plant.C_pm = s.plant.C_a = 0.0;
  s.friction.enabled = false;
  s.gravity = gravity;
  s.stiffness = StiffnessProfile::constant(K);
  s.input = Signal{};
  return s;
}

// Closed forms of the undamped two-inertia plant: the motor J_pm drives the load J through K_a;
// the load has the spring k = K + k_g (+ δ0 in presliding) to ground (Eq. 1 with C = C_a =
// C_pm = 0). With the motor held (θ_pm = 0) the load sees K_a + k: ω_ar² = (K_a + k)/J. The
// poles are the roots λ = ω² of J_pm·J·λ² − (J_pm·(K_a + k) + J·K_a)·λ + K_a·k = 0.
struct TwoInertia {
  double antiresonance_hz, low_hz, high_hz;
};
TwoInertia closed_form(const PlantParams& p, double k) {
  const double b = p.J_pm * (p.K_a + k) + p.J * p.K_a;
  const double disc = std::sqrt(b * b - 4.0 * p.J_pm * p.J * p.K_a * k);
  const double lo = (b - disc) / (2.0 * p.J_pm * p.J), hi = (b + disc) / (2.0 * p.J_pm * p.J);
  return {std::sqrt((p.K_a + k) / p.J) / kTwoPi, std::sqrt(lo) / kTwoPi, std::sqrt(hi) / kTwoPi};
}

TEST(Linearise, UndampedPolesAndAntiresonanceAreTheTwoInertiaClosedFormsAsKAndKaMove) {
  for (double K : {10.0, 100.0, 400.0}) {
    for (double Ka_scale : {0.25, 1.0, 4.0}) {
      Scenario s = undamped(K, true);
      s.plant.K_a *= Ka_scale;
      OperatingPoint op;
      op.theta0_rad = 0.6;  // gravity stiffness m·g·L1·cos 0.6
      const LinearPlant lp = linearise_plant(s, op);
      const double k_g = s.plant.m * s.plant.g * s.plant.L1 * std::cos(0.6);
      EXPECT_DOUBLE_EQ(lp.k_g_Nm_per_rad, k_g);
      const TwoInertia cf = closed_form(s.plant, K + k_g);
      const ModalFrequencies m = modal_frequencies(lp);
      ASSERT_EQ(m.resonances_hz.size(), 2U) << K << " " << Ka_scale;
      ASSERT_EQ(m.antiresonances_hz.size(), 1U);
      EXPECT_NEAR(m.resonances_hz[0], cf.low_hz, 1e-7 * cf.low_hz) << K << " " << Ka_scale;
      EXPECT_NEAR(m.resonances_hz[1], cf.high_hz, 1e-7 * cf.high_hz) << K << " " << Ka_scale;
      EXPECT_NEAR(m.antiresonance_hz, cf.antiresonance_hz, 1e-7 * cf.antiresonance_hz);
      EXPECT_DOUBLE_EQ(m.resonance_hz, m.resonances_hz[1]);  // the one above the antiresonance
      for (const Root& r : plant_poles(lp)) EXPECT_NEAR(r.damping, 0.0, 1e-7);
      // T_pm → θ = K_a/Δ has no finite zero; T_pm → θ̇ = s·K_a/Δ one at s = 0.
      EXPECT_TRUE(plant_zeros(lp, LinearPlant::kTheta).empty());
      const auto zw = plant_zeros(lp, LinearPlant::kOmega);
      ASSERT_EQ(zw.size(), 1U);
      EXPECT_NEAR(std::abs(zw[0].s), 0.0, 1e-6);
    }
  }
}

TEST(Linearise, AStifferLoadSpringRaisesTheLowResonanceAndTheAntiresonance) {
  const Scenario soft = undamped(50.0, false), stiff = undamped(200.0, false);
  const ModalFrequencies a = modal_frequencies(linearise_plant(soft, {}));
  const ModalFrequencies b = modal_frequencies(linearise_plant(stiff, {}));
  // Low mode ≈ √(K/(J + J_pm)): doubling K twice doubles it (to within the coupling).
  EXPECT_NEAR(b.resonances_hz[0] / a.resonances_hz[0], 2.0, 2e-3);
  EXPECT_GT(b.antiresonance_hz, a.antiresonance_hz);
  // The transmission mode hardly moves with K: √(K_a·(1/J_pm + 1/J)).
  EXPECT_NEAR(b.resonances_hz[1] / a.resonances_hz[1], 1.0, 1e-3);
}

TEST(Linearise, PreslidingFrictionIsTheBristleSpringWithDampingDelta1PlusDelta2) {
  Scenario s = undamped(100.0, false);
  s.friction.enabled = true;
  const LinearPlant lp = linearise_plant(s, {});
  EXPECT_EQ(lp.friction, FrictionLinearisation::kPresliding);
  EXPECT_DOUBLE_EQ(lp.k_f_Nm_per_rad, s.friction.delta0);
  EXPECT_DOUBLE_EQ(lp.c_f_Nms_per_rad, s.friction.delta1 + s.friction.delta2);
  s.friction.delta1 = s.friction.delta2 = 0.0;  // undamped again: the closed form with K + δ0
  const ModalFrequencies m = modal_frequencies(linearise_plant(s, {}));
  const TwoInertia cf = closed_form(s.plant, 100.0 + s.friction.delta0);
  EXPECT_NEAR(m.antiresonance_hz, cf.antiresonance_hz, 1e-7 * cf.antiresonance_hz);
  EXPECT_NEAR(m.resonances_hz[0], cf.low_hz, 1e-7 * cf.low_hz);
}

TEST(Linearise, SlidingFrictionIsTheSlopeOfTheSteadyStateCurve) {
  Scenario s;
  const LuGre f = LuGre::make(s.friction);
  for (double v : {-3e-3, 1e-3, 1.5e-3, 0.5}) {
    OperatingPoint op;
    op.omega0_rad_s = v;
    const LinearPlant lp = linearise_plant(s, op);
    EXPECT_EQ(lp.friction, FrictionLinearisation::kSliding);
    // Steady sliding of Eq. 3: ż = 0 ⇒ T_f = g(v)·sgn v + δ2·v; its slope by central differences.
    auto steady = [&](double x) { return f.stribeck(x) * (x > 0 ? 1.0 : -1.0) + f.p.delta2 * x; };
    const double h = 1e-7 * std::abs(v);
    const double slope = (steady(v + h) - steady(v - h)) / (2.0 * h);
    EXPECT_NEAR(lp.c_f_Nms_per_rad, slope, 1e-5 * std::abs(slope) + 1e-9) << v;
    EXPECT_DOUBLE_EQ(lp.k_f_Nm_per_rad, 0.0);
  }
}

// T_pm → θ_pm, θ, θ̇ of the damped plant in closed form: with Z_L = J s² + (C + c_f + C_a)s +
// K_a + k, Z_M = J_pm s² + (C_pm + C_a)s + K_a and N = K_a + C_a·s,
// θ_pm/T = Z_L/Δ, θ/T = N/Δ, Δ = Z_M·Z_L − N².
TEST(Linearise, ResponseOfTheDampedPlantIsTheClosedFormTransferFunctions) {
  Scenario s;  // Table 1, friction in presliding, gravity at θ0 = 0.3
  OperatingPoint op;
  op.theta0_rad = 0.3;
  const LinearPlant lp = linearise_plant(s, op);
  const PlantParams& p = s.plant;
  const double k = 100.0 + s.friction.delta0 + p.m * p.g * p.L1 * std::cos(0.3);
  const double c = p.C + s.friction.delta1 + s.friction.delta2;
  const std::vector<double> f = log_grid(0.1, 5000.0, 50);
  const auto hpm = plant_response(lp, LinearPlant::kThetaPm, f);
  const auto ht = plant_response(lp, LinearPlant::kTheta, f);
  const auto hw = plant_response(lp, LinearPlant::kOmega, f);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const std::complex<double> sj(0.0, kTwoPi * f[i]);
    const auto ZL = p.J * sj * sj + (c + p.C_a) * sj + p.K_a + k;
    const auto ZM = p.J_pm * sj * sj + (p.C_pm + p.C_a) * sj + p.K_a;
    const auto N = p.K_a + p.C_a * sj;
    const auto D = ZM * ZL - N * N;
    EXPECT_LT(std::abs(hpm[i] / (ZL / D) - 1.0), 1e-9) << f[i];
    EXPECT_LT(std::abs(ht[i] / (N / D) - 1.0), 1e-9) << f[i];
    EXPECT_LT(std::abs(hw[i] / (sj * N / D) - 1.0), 1e-9) << f[i];
  }
}

TEST(Linearise, BodePhaseIsUnwrappedAcrossBothResonances) {
  const Scenario s = undamped(100.0, false);
  Scenario lightly = s;
  lightly.plant.C_a = 0.3;
  lightly.plant.C = 0.005;
  const PlantBode b = plant_bode(linearise_plant(lightly, {}), log_grid(0.1, 1e4, 2000));
  // θ/T_pm = (K_a + C_a·s)/Δ: 0° at DC, −180° past the load mode, −360° past the transmission
  // mode (less the lead of the zero at K_a/C_a): the wrapped phase at 10 kHz less one turn.
  EXPECT_NEAR(b.theta.phase_deg.front(), 0.0, 1.0);
  const double wrapped = std::arg(b.theta.h.back()) * 180.0 / std::numbers::pi;
  ASSERT_GT(wrapped, 0.0);
  EXPECT_NEAR(b.theta.phase_deg.back(), wrapped - 360.0, 1e-9);
  for (std::size_t i = 1; i < b.f_hz.size(); ++i) {
    EXPECT_LT(std::abs(b.theta.phase_deg[i] - b.theta.phase_deg[i - 1]), 180.0);
  }
}

// The linear controller is the law's derivative: finite differences of smc_law at the point.
TEST(Linearise, ControllerMatricesAreTheDerivativesOfTheDobSmcLaw) {
  Scenario s = fig7();
  ASSERT_EQ(s.controller.type, ControllerType::kDobSmc);
  const OperatingPoint op = start_point(s);
  const double T = 5e-4;
  const LinearController lc = linearise_controller(s, op, T);
  const ControllerModel host = controller_model(s);
  control::ControllerModel m;  // the portable law's copy of the nominal model
  m.J = host.J;
  m.C = host.C;
  m.mgL = host.mgL;
  m.K_a = host.K_a;
  m.C_a = host.C_a;
  m.J_pm = host.J_pm;
  m.C_pm = host.C_pm;
  m.stiffness = host.stiffness.core();
  const control::ReferenceSample r = s.reference.sample(0.0);
  // θ̇ = 1 mrad/s keeps s1 > 0 under every perturbation: sgn(s1) does not jump (the law is
  // affine in θ̇ and θ_pm, so its derivatives are those at θ̇ = 0).
  control::Measurement y0{0.0, op.theta0_rad, 1e-3, op.theta0_rad, 0.0, 0.0};
  control::DisturbanceObserver primed(s.controller.X, m.J);
  primed.advance(0.0, 0.0, T);  // initialised: z1 = 0
  auto law = [&](const control::Measurement& y, double& z1_next) {
    control::DisturbanceObserver obs = primed;
    const control::Command c = control::smc_law(s.controller, m, &obs, y, r, T);
    z1_next = obs.estimate(0.0);  // z1 after the update (T̂d at θ̇ = 0)
    return c.T_pm;
  };
  double z0 = 0.0;
  const double u0 = law(y0, z0);
  for (int i = 0; i < 4; ++i) {
    control::Measurement y = y0;
    const double h = 1e-7;
    double* field[] = {&y.theta, &y.omega, &y.theta_pm, &y.omega_pm};
    *field[i] += h;
    double z1 = 0.0;
    const double u1 = law(y, z1);
    EXPECT_NEAR((u1 - u0) / h, lc.Dc(0, i), 1e-5 * std::abs(lc.Dc(0, i)) + 1e-3) << i;
    EXPECT_NEAR((z1 - z0) / h, lc.Bc(0, i), 1e-5 * std::abs(lc.Bc(0, i)) + 1e-6) << i;
  }
  EXPECT_DOUBLE_EQ(lc.Ac(0, 0), std::exp(-T / (s.controller.X * m.J)));
  EXPECT_DOUBLE_EQ(lc.Cc(0, 0), 1.0);
  // A boundary layer adds its slope η1/φ to the reaching gain kp2.
  s.controller.switching = SwitchingFunction::kSat;
  const LinearController sat = linearise_controller(s, op, T);
  EXPECT_NEAR(sat.Dc(0, 1) - lc.Dc(0, 1), -s.controller.eta1 / s.controller.boundary_layer, 1e-9);
}

// The zero-order-hold discretisation against the nonlinear simulation of the same (linear,
// frictionless, gravity-free) plant under a constant torque for one period.
TEST(Linearise, DiscretisationIsTheSimulatedStepOverOnePeriod) {
  Scenario s;
  s.friction.enabled = false;
  s.gravity = false;
  s.input = Signal{Signal::Type::kConstant, 1.0};
  const double T = 5e-4;
  s.sim.duration = T;
  s.sim.output_dt = T;
  const std::vector<Sample> run = vsa::run(s);
  const DiscretePlant d = discretise(linearise_plant(s, {}), T);
  const Sample& e = run.back();
  const double x[] = {e.theta, e.omega, e.theta_pm, e.omega_pm};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(d.Bd(i), x[i], 1e-6 * std::abs(d.Bd(i))) << i;
}

// The delay margin is the extra delay the loop tolerates: loop.delay_periods·T below it is stable,
// above it unstable (to within one period, the resolution of the delay).
TEST(Linearise, DelayMarginSeparatesTheStableFromTheUnstableCommandDelays) {
  Scenario s = fig7();
  const double T = 4e-5;
  s.loop.sample_period = T;
  const Margins m0 = margins(sampled_loop(s, start_point(s)));
  ASSERT_TRUE(m0.stable);
  ASSERT_GT(m0.delay_margin_s, T);
  ASSERT_LT(m0.delay_margin_s, kMaxDelayPeriods * T) << "the delays tried must straddle it";
  int checked = 0;
  for (int d = 1; d <= kMaxDelayPeriods; ++d) {
    s.loop.delay_periods = d;
    const SampledLoop loop = sampled_loop(s, start_point(s));
    if (d * T < m0.delay_margin_s - T) {
      EXPECT_LT(loop.spectral_radius(), 1.0) << d;
      ++checked;
    } else if (d * T > m0.delay_margin_s + T) {
      EXPECT_GT(loop.spectral_radius(), 1.0) << d;
      ++checked;
    }
  }
  EXPECT_GE(checked, 7);
}

TEST(Linearise, GainMarginVanishesAtTheLinearSamplingLimit) {
  Scenario s = fig7();
  const OperatingPoint op = start_point(s);
  const double limit = linear_sampling_limit(s, op, 1e-4, 1e-3);
  const Margins below = margins(sampled_loop(s, op, limit * 0.98));
  const Margins above = margins(sampled_loop(s, op, limit * 1.02));
  EXPECT_TRUE(below.stable);
  EXPECT_FALSE(above.stable);
  EXPECT_GT(below.gain_margin_db, 0.0);
  EXPECT_LT(below.gain_margin_db, 1.0);
  EXPECT_LT(above.gain_margin_db, 0.0);
  RecordProperty("linear_limit_s", std::to_string(limit));
  RecordProperty("margin_estimate_s", std::to_string(margin_sampling_estimate(s, op, 1e-5)));
}

// The nonlinear Figure 7 run (DOB-SMC, friction and gravity on) tracks below its sampling limit
// and diverges above it; bisected on loop.sample_period in whole µs (the step sim.dt). A run of
// 1 s: just above the limit the growth is slow (at 533 µs the run diverges only at t = 0.47 s).
bool tracks(Scenario s, double T) {
  s.loop.sample_period = T;
  s.sim.duration = 1.0;
  s.sim.output_dt = 1e-3;
  try {
    for (const Sample& x : vsa::run(s)) {
      if (std::abs(x.e1) > 1e-2) return false;
    }
  } catch (const DivergenceError&) {
    return false;
  }
  return true;
}

TEST(Linearise, PredictedSamplingLimitAgreesWithTheNonlinearBisection) {
  const Scenario s = fig7();
  ASSERT_TRUE(tracks(s, 5e-4));   // known: 0.5 ms tracks
  ASSERT_FALSE(tracks(s, 1e-3));  // known: 1 ms diverges
  long lo = 500, hi = 1000;       // µs
  while (hi - lo > 1) {
    const long mid = (lo + hi) / 2;
    (tracks(s, static_cast<double>(mid) * 1e-6) ? lo : hi) = mid;
  }
  const double nonlinear = static_cast<double>(lo) * 1e-6;
  // The start (θ0 = θd(0), presliding) and the sliding the run spends nearly all its time in.
  const OperatingPoint start = start_point(s);
  OperatingPoint sliding = start;
  sliding.omega0_rad_s = 1.0;
  const double at_start = linear_sampling_limit(s, start, 1e-4, 1e-3);
  const double at_sliding = linear_sampling_limit(s, sliding, 1e-4, 1e-3);
  const double estimate = margin_sampling_estimate(s, start, 1e-5);
  RecordProperty("nonlinear_limit_s", std::to_string(nonlinear));
  RecordProperty("linear_limit_presliding_s", std::to_string(at_start));
  RecordProperty("linear_limit_sliding_s", std::to_string(at_sliding));
  RecordProperty("delay_margin_estimate_s", std::to_string(estimate));
  std::printf(
      "sampling limit: nonlinear %.4g s; linear %.5g s (presliding), %.5g s (sliding); "
      "2*delay margin %.4g s\n",
      nonlinear, at_start, at_sliding, estimate);
  // docs/model.md, "Frequency domain (issue 14)": the exact sampled linear loop within 1 %, the
  // half-period-delay estimate from the margins above it by less than 10 %.
  EXPECT_LT(std::abs(at_start / nonlinear - 1.0), 0.01);
  EXPECT_LT(std::abs(at_sliding / nonlinear - 1.0), 0.01);
  EXPECT_GT(estimate, nonlinear);
  EXPECT_LT(estimate / nonlinear, 1.10);
}

}  // namespace
}  // namespace vsa
