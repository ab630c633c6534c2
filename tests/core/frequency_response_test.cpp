// The measured frequency response (issue 14, item 3): H1 with Welch averaging and coherence,
// against known systems, the linear model and the nonlinear simulation.
#include "vsa/core/frequency_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../scratch.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A reproducible uniform noise in [−1, 1) (64-bit LCG, top bits).
struct Noise {
  std::uint64_t x;
  double next() {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
};

double phase_deg(std::complex<double> h) {
  return std::arg(h) * 180.0 / std::numbers::pi;
}

TEST(Frf, H1OfAScaledOneSampleDelayIsTwoTimesEToTheMinusJOmegaDt) {
  const double dt = 1e-3;
  Noise noise{7};
  std::vector<double> u(20000), y(20000);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = noise.next();
  y[0] = 0.0;
  for (std::size_t i = 1; i < u.size(); ++i) y[i] = 2.0 * u[i - 1];
  const Frf r = estimate_frf(u, y, dt, 19);
  EXPECT_EQ(r.segments, 19);
  EXPECT_EQ(r.segment_length, 2000);
  EXPECT_DOUBLE_EQ(r.f_hz.front(), 1.0 / (2000 * dt));
  EXPECT_DOUBLE_EQ(r.f_hz.back(), 0.5 / dt);
  for (std::size_t k = 0; k + 1 < r.f_hz.size(); ++k) {
    const std::complex<double> expected = 2.0 * std::polar(1.0, -kTwoPi * r.f_hz[k] * dt);
    ASSERT_LT(std::abs(r.h[k] / expected - 1.0), 2e-3) << r.f_hz[k];
    ASSERT_GT(r.coherence[k], 0.999) << r.f_hz[k];
  }
}

// Output noise as strong as the signal: H1 stays unbiased, the coherence falls to about 1/2.
TEST(Frf, UncorrelatedOutputNoiseLowersTheCoherenceButNotH1) {
  Noise a{1}, b{2};
  std::vector<double> u(200000), y(200000);
  for (std::size_t i = 0; i < u.size(); ++i) {
    u[i] = a.next();
    y[i] = u[i] + b.next();
  }
  const Frf r = estimate_frf(u, y, 1e-3, 199);
  double coh = 0.0, gain = 0.0;
  for (std::size_t k = 0; k < r.h.size(); ++k) {
    coh += r.coherence[k];
    gain += std::abs(r.h[k]);
  }
  coh /= static_cast<double>(r.h.size());
  gain /= static_cast<double>(r.h.size());
  EXPECT_NEAR(coh, 0.5, 0.02);
  EXPECT_NEAR(gain, 1.0, 0.03);
}

TEST(Frf, RefusesMismatchedNonFiniteAndTooShortRecords) {
  std::vector<double> u(100, 1.0), y(99, 1.0);
  EXPECT_THROW(estimate_frf(u, y, 1e-3, 1), std::invalid_argument);
  y.push_back(std::nan(""));
  EXPECT_THROW(estimate_frf(u, y, 1e-3, 1), std::invalid_argument);
  y.back() = 1.0;
  EXPECT_THROW(estimate_frf(u, y, 1e-3, 20), std::invalid_argument);  // 9 samples a segment
  EXPECT_THROW(estimate_frf(u, y, 0.0, 1), std::invalid_argument);
  EXPECT_NO_THROW(estimate_frf(u, y, 1e-3, 1));
}

// The open-loop simulation with friction and gravity off (then Eq. 1 is linear) excited by a
// multisine: the H1 estimate at its lines equals the linear model of T_pm → θ.
Scenario multisine_run(double amplitude_Nm, bool friction) {
  Scenario s;
  s.friction.enabled = friction;
  s.gravity = false;
  s.input = Signal{};
  s.input.type = Signal::Type::kMultisine;
  s.input.amplitude = amplitude_Nm;
  s.input.frequency_hz = 2.0;
  s.input.f1_hz = 400.0;
  s.input.period_s = 0.5;  // lines every 2 Hz; the 1 s segments below leave every other bin empty
  s.sim.dt = 1e-5;
  s.sim.output_dt = 1e-4;
  s.sim.duration = 13.0;
  return s;
}

// Welch segments of 1 s (two periods) over the last 8 s: the first 5 s (the load mode's
// transient, time constant ≈ 0.75 s) are dropped.
Frf measure(const Scenario& s) {
  std::vector<double> u, y;
  for (const Sample& x : run(s)) {
    if (x.t < 5.0 - 1e-9 || u.size() == 80000) continue;
    u.push_back(x.T_pm);
    y.push_back(x.theta);
  }
  return estimate_frf(u, y, s.sim.output_dt, 15);
}

TEST(Frf, MultisineOnTheFrictionlessSimulationIsTheLinearModel) {
  const Scenario s = multisine_run(1.0, false);
  const Frf r = measure(s);
  ASSERT_EQ(r.segment_length, 10000);
  const LinearPlant lp = linearise_plant(s, {});
  double worst_db = 0.0, worst_deg = 0.0;
  int compared = 0;
  for (std::size_t k = 0; k < r.f_hz.size(); ++k) {
    const double f = r.f_hz[k];
    const bool line = f >= 2.0 - 1e-9 && f <= 400.0 + 1e-9 && std::fmod(std::round(f), 2.0) == 0;
    if (!line || r.coherence[k] <= 0.95) continue;
    const std::complex<double> model = plant_response(lp, LinearPlant::kTheta, {f})[0];
    worst_db = std::max(worst_db, std::abs(magnitude_db(r.h[k]) - magnitude_db(model)));
    double dp = phase_deg(r.h[k]) - phase_deg(model);
    dp -= 360.0 * std::round(dp / 360.0);
    worst_deg = std::max(worst_deg, std::abs(dp));
    ++compared;
  }
  RecordProperty("worst_db", std::to_string(worst_db));
  RecordProperty("worst_deg", std::to_string(worst_deg));
  std::printf("multisine FRF vs model at %d lines: worst %.3g dB, %.3g deg\n", compared, worst_db,
              worst_deg);
  EXPECT_GE(compared, 190);  // nearly every line is coherent
  EXPECT_LT(worst_db, 0.5);
  EXPECT_LT(worst_deg, 3.0);
}

// With LuGre friction the response depends on the amplitude: a small torque keeps the bristles in
// presliding (the load sits on the spring δ0 = 2600 N·m/rad besides K), a large one slides.
// Below the load mode, |θ/T_pm| of the small excitation follows the presliding model, the large
// one the frictionless model much more closely (docs/model.md, "Frequency domain").
TEST(Frf, WithFrictionTheResponseDependsOnTheAmplitude) {
  const Scenario small = multisine_run(0.02, true), large = multisine_run(20.0, true);
  const Frf a = measure(small), b = measure(large);
  const LinearPlant presliding = linearise_plant(small, {});
  Scenario off = large;
  off.friction.enabled = false;
  const LinearPlant frictionless = linearise_plant(off, {});
  double err_small_pre = 0.0, err_small_off = 0.0, err_large_pre = 0.0, err_large_off = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < a.f_hz.size(); ++k) {
    const double f = a.f_hz[k];
    if (f < 2.0 || f > 8.0 || std::fmod(std::round(f), 2.0) != 0) continue;
    const double pre = magnitude_db(plant_response(presliding, LinearPlant::kTheta, {f})[0]);
    const double fl = magnitude_db(plant_response(frictionless, LinearPlant::kTheta, {f})[0]);
    err_small_pre += std::abs(magnitude_db(a.h[k]) - pre);
    err_small_off += std::abs(magnitude_db(a.h[k]) - fl);
    err_large_pre += std::abs(magnitude_db(b.h[k]) - pre);
    err_large_off += std::abs(magnitude_db(b.h[k]) - fl);
    ++n;
  }
  ASSERT_EQ(n, 4);
  std::printf(
      "2-8 Hz mean |error| dB: small vs presliding %.2f, vs frictionless %.2f; large vs "
      "presliding %.2f, vs frictionless %.2f\n",
      err_small_pre / n, err_small_off / n, err_large_pre / n, err_large_off / n);
  EXPECT_LT(err_small_pre / n, 3.0);
  EXPECT_GT(err_small_off / n, 15.0);
  EXPECT_LT(err_large_off / n, err_large_pre / n);
}

class LogFile : public ::testing::Test {
 protected:
  std::filesystem::path path_ = vsa::test::unique_temp(
      std::string("vsa_frf_log_") + ::testing::UnitTest::GetInstance()->current_test_info()->name(),
      ".csv");
  void write(const std::string& text) { std::ofstream(path_) << text; }
  std::string error(const std::string& in = "T_pm", const std::string& out = "theta") {
    try {
      read_log_columns(path_.string(), in, out, 4);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  void TearDown() override { std::filesystem::remove(path_); }
};

TEST_F(LogFile, ReadsNamedColumnsOfAOneVariantRunWithQuotedLabels) {
  write(
      "variant,t,theta,T_pm\n\"a, b\",0,1,2\n\"a, b\",0.001,3,4\n\"a, b\",0.002,5,6\n\"a, "
      "b\",0.003,7,8\n");
  const LogColumns c = read_log_columns(path_.string(), "T_pm", "theta", 4);
  EXPECT_EQ(c.input, (std::vector<double>{2, 4, 6, 8}));
  EXPECT_EQ(c.output, (std::vector<double>{1, 3, 5, 7}));
  EXPECT_NEAR(c.dt_s, 1e-3, 1e-15);
}

TEST_F(LogFile, ABenchLogKeepsTheArmedRowsOnly) {
  write("t,armed,theta,T_meas\n0,0,9,9\n0,1,1,2\n0.001,1,3,4\n0.002,1,5,6\n0.003,1,7,8\n0,0,9,9\n");
  const LogColumns c = read_log_columns(path_.string(), "T_meas", "theta", 4);
  EXPECT_EQ(c.t.size(), 4U);
  EXPECT_EQ(c.output.front(), 1.0);
}

TEST_F(LogFile, RefusesMissingColumnsNaNsGapsShortLogsAndManyVariants) {
  write("t,theta\n0,1\n0.001,2\n0.002,3\n0.003,4\n");
  EXPECT_NE(error().find("no column 'T_pm' (columns: t, theta)"), std::string::npos) << error();
  write("t,theta,T_pm\n0,1,1\n0.001,nan,1\n0.002,3,1\n0.003,4,1\n");
  EXPECT_NE(error().find("row 3, column 'theta': 'nan' is not a finite number"), std::string::npos)
      << error();
  write("t,theta,T_pm\n0,1,1\n0.001,2,1\n0.003,3,1\n0.004,4,1\n");
  EXPECT_NE(error().find("time 't' is not uniform"), std::string::npos) << error();
  write("t,theta,T_pm\n0,1,1\n0.001,2,1\n0.002,3,1\n");
  EXPECT_NE(error().find("3 rows; at least 4"), std::string::npos) << error();
  write("variant,t,theta,T_pm\na,0,1,1\na,0.001,1,1\nb,0,1,1\nb,0.001,1,1\n");
  EXPECT_NE(error().find("more than one variant"), std::string::npos) << error();
  write("t,theta,T_pm\n0,1,1\n0,2,1\n0,3,1\n0,4,1\n");
  EXPECT_NE(error().find("does not increase"), std::string::npos) << error();
}

}  // namespace
}  // namespace vsa
