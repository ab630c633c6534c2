// The excitations of a measured frequency response (issue 14, item 3): multisine and PRBS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>

#include "test_util.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/core/signal.hpp"

namespace vsa {
namespace {

Signal multisine(double f_lo, double f_hi, double period, double amplitude) {
  Signal s;
  s.type = Signal::Type::kMultisine;
  s.amplitude = amplitude;
  s.frequency_hz = f_lo;
  s.f1_hz = f_hi;
  s.period_s = period;
  return s;
}

TEST(Excitation, MultisineLinesAreTheHarmonicsOfItsPeriodInsideTheBand) {
  const std::vector<MultisineLine> l = multisine_lines(multisine(2.0, 400.0, 0.5, 1.0));
  ASSERT_EQ(l.size(), 200U);  // 2, 4, …, 400 Hz
  EXPECT_DOUBLE_EQ(l.front().frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(l.back().frequency_hz, 400.0);
  for (const MultisineLine& x : l) EXPECT_DOUBLE_EQ(x.amplitude, 1.0 / std::sqrt(200.0));
  EXPECT_TRUE(multisine_lines(multisine(3.1, 3.9, 1.0, 1.0)).empty());  // no harmonic of 1 Hz
  EXPECT_THROW(multisine_lines(multisine(1.0, 1e4, 1e5, 1.0)), std::invalid_argument);  // 1e9
  Signal bad;
  bad.type = Signal::Type::kPrbs;
  bad.prbs_order = 40;
  EXPECT_THROW(bad.value(1.0), std::invalid_argument);
}

// RMS over a period is that of a sine of the same amplitude; Schroeder's phases keep the crest
// factor low, where equal phases would peak at √(2N) times the RMS.
TEST(Excitation, SchroederMultisineHasTheRmsOfASineAndALowCrestFactor) {
  const Signal s = multisine(1.0, 100.0, 1.0, 2.0);  // 100 lines
  const int n = 20000;
  double sum2 = 0.0, peak = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = s.value(static_cast<double>(i) / n);
    sum2 += v * v;
    peak = std::max(peak, std::abs(v));
  }
  const double rms = std::sqrt(sum2 / n);
  EXPECT_NEAR(rms, 2.0 / std::sqrt(2.0), 1e-9);
  const double crest = peak / rms;
  EXPECT_LT(crest, 2.0);
  EXPECT_GT(crest, std::sqrt(2.0) - 1e-6);  // no signal beats a sine
  // Periodic in period_s and zero (plus offset) before t0.
  EXPECT_NEAR(s.value(0.123), s.value(1.123), 1e-9);
  Signal late = s;
  late.t0 = 1.0;
  late.offset = 0.5;
  EXPECT_DOUBLE_EQ(late.value(0.99), 0.5);
  EXPECT_NEAR(late.value(1.25), 0.5 + s.value(0.25), 1e-12);
}

// An independent Galois LFSR on the same polynomial: x^m mod p, top coefficient.
TEST(Excitation, EveryPrbsPolynomialGivesAMaximalLengthSequence) {
  for (int n = kMinPrbsOrder; n <= kMaxPrbsOrder; ++n) {
    const std::uint32_t p = prbs_polynomial(n);
    ASSERT_EQ(p >> n, 1U) << n;  // degree n
    std::uint32_t state = 1;
    std::uint64_t period = 0, ones = 0;
    do {
      ones += (state >> (n - 1)) & 1U;
      state <<= 1;
      if ((state >> n) & 1U) state ^= p;
      ++period;
    } while (state != 1 && period <= (std::uint64_t{1} << n));
    EXPECT_EQ(period, (std::uint64_t{1} << n) - 1) << "order " << n;
    EXPECT_EQ(ones, std::uint64_t{1} << (n - 1)) << "order " << n;  // an m-sequence's balance
  }
  EXPECT_THROW(prbs_bit(kMaxPrbsOrder + 1, 0), std::invalid_argument);
}

TEST(Excitation, PrbsBitsAreTheRegisterAtAnyIndexAndTheSignalHoldsEachForBitS) {
  const int n = 11;
  const std::uint32_t p = prbs_polynomial(n);
  std::uint32_t state = 1;
  for (std::uint64_t m = 0; m < 5000; ++m) {
    ASSERT_EQ(prbs_bit(n, m), static_cast<int>((state >> (n - 1)) & 1U)) << m;
    state <<= 1;
    if ((state >> n) & 1U) state ^= p;
  }
  Signal s;
  s.type = Signal::Type::kPrbs;
  s.prbs_order = n;
  s.bit_s = 1e-3;
  s.amplitude = 0.7;
  s.offset = 0.1;
  const double period = 2047 * 1e-3;
  for (double t : {0.0, 0.0004, 0.0123, 1.5, 2.0}) {
    const auto m = static_cast<std::uint64_t>(std::floor(t / 1e-3));
    EXPECT_DOUBLE_EQ(s.value(t), 0.1 + (prbs_bit(n, m) != 0 ? 0.7 : -0.7)) << t;
    EXPECT_DOUBLE_EQ(s.value(t), s.value(t + period)) << t;
  }
}

// The stepper (what the RK4 loop uses) equals the signal at every stage time, across its
// refreshes, a jump back and the start t0.
TEST(Excitation, StepperMatchesMultisineAndPrbsAtEveryStage) {
  Signal ms = multisine(5.0, 300.0, 0.2, 1.5);
  ms.t0 = 3e-4;
  Signal prbs;
  prbs.type = Signal::Type::kPrbs;
  prbs.prbs_order = 7;
  prbs.bit_s = 2.5e-4;
  prbs.amplitude = 1.0;
  const double h = 1e-5;
  for (const Signal& sig : {ms, prbs}) {
    SignalStepper st(sig, h);
    std::vector<std::size_t> steps;
    for (std::size_t n = 0; n < 3000; ++n) steps.push_back(n);
    steps.push_back(17);  // a jump back
    for (std::size_t n = 18; n < 400; ++n) steps.push_back(n);
    for (std::size_t n : steps) {
      const double t = static_cast<double>(n) * h;
      const StepValues v = st.step(n);
      ASSERT_NEAR(v.start, sig.value(t), 1e-9) << n;
      ASSERT_NEAR(v.mid, sig.value(t + 0.5 * h), 1e-9) << n;
      ASSERT_NEAR(v.end, sig.value(t + h), 1e-9) << n;
    }
  }
}

TEST(Excitation, ScenarioKeysSetTheExcitationsAndRefuseBadOnes) {
  const nlohmann::json j = {
      {"input",
       {{"type", "multisine"},
        {"amplitude_Nm", 1.0},
        {"frequency_hz", 2},
        {"f1_hz", 400},
        {"period_s", 0.5}}},
      {"disturbance", {{"type", "prbs"}, {"prbs_order", 9}, {"bit_s", 2e-3}}}};
  const Scenario s = parse_scenario(j, "ms.json");
  EXPECT_EQ(s.input.type, Signal::Type::kMultisine);
  EXPECT_DOUBLE_EQ(s.input.period_s, 0.5);
  EXPECT_EQ(s.disturbance.type, Signal::Type::kPrbs);
  EXPECT_EQ(s.disturbance.prbs_order, 9);
  EXPECT_DOUBLE_EQ(s.disturbance.bit_s, 2e-3);
  EXPECT_NE(test::error_of({{"input", {{"type", "prbs"}, {"prbs_order", 25}}}})
                .find("key 'input.prbs_order'"),
            std::string::npos);
  EXPECT_NE(test::error_of({{"input", {{"type", "multisine"}, {"period_s", 0}}}})
                .find("key 'input.period_s'"),
            std::string::npos);
  // Unused keys of another shape are not checked (the range applies while the key is in use).
  EXPECT_EQ(test::error_of({{"input", {{"type", "sine"}, {"prbs_order", 99}}}}), "");
}

}  // namespace
}  // namespace vsa
