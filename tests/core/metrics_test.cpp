// Metric definitions checked on responses with textbook answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vsa/core/metrics.hpp"

namespace vsa {
namespace {

TEST(Metrics, FirstOrderStepSettlesAtTauLn50) {
  const double tau = 0.01;
  std::vector<double> t, y;
  for (int i = 0; i <= 200000; ++i) {
    const double ti = i * 1e-6;
    t.push_back(ti);
    y.push_back(ti < 0.02 ? 0.0 : 2.0 * (1.0 - std::exp(-(ti - 0.02) / tau)));
  }
  const StepMetrics m = step_metrics(t, y, 0.02, 0.0, 2.0);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.response_time_s, tau * std::log(50.0), 2e-6);
  EXPECT_NEAR(m.overshoot_pct, 0.0, 1e-12);
  EXPECT_LT(m.stationary_error_pct, 1e-3);
}

TEST(Metrics, UnderdampedSecondOrderOvershootAndSettling) {
  const double zeta = 0.5, wn = 10.0, wd = wn * std::sqrt(1 - zeta * zeta);
  std::vector<double> t, y;
  for (int i = 0; i <= 300000; ++i) {
    const double ti = i * 1e-5;
    t.push_back(ti);
    y.push_back(1.0 -
                std::exp(-zeta * wn * ti) *
                    (std::cos(wd * ti) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * ti)));
  }
  const StepMetrics m = step_metrics(t, y, 0.0, 0.0, 1.0);
  EXPECT_NEAR(m.overshoot_pct, 100.0 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)), 1e-3);
  // The 2 % settling time lies below the envelope bound and above it less half a period.
  const double envelope = std::log(50.0 / std::sqrt(1 - zeta * zeta)) / (zeta * wn);
  EXPECT_LE(m.response_time_s, envelope);
  EXPECT_GE(m.response_time_s, envelope - M_PI / wd);
}

TEST(Metrics, NeverSettlingIsReported) {
  const std::vector<double> t = {0, 1, 2, 3}, y = {0, 0.5, 0.5, 0.5};
  EXPECT_FALSE(step_metrics(t, y, 0.0, 0.0, 1.0).settled);
  EXPECT_NEAR(step_metrics(t, y, 0.0, 0.0, 1.0).stationary_error_pct, 50.0, 1e-12);
}

TEST(Metrics, ChatteringIndexIsTotalVariationPerSecond) {
  std::vector<Sample> v(1001);
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].t = i * 1e-3;
    v[i].T_pm = (i % 2 ? 0.1 : -0.1);
  }
  EXPECT_NEAR(chattering_index(v, 0.0), 0.2 * 1000, 1e-9);
  for (Sample& s : v) s.T_pm = 3.0;
  EXPECT_EQ(chattering_index(v, 0.0), 0.0);
}

TEST(Metrics, TrackingMetricsSkipTheTransient) {
  std::vector<Sample> v(100);
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].t = i * 0.01;
    v[i].theta_d = 1.0;
    v[i].e1 = v[i].t < 0.5 ? 1.0 : 0.01;
  }
  const TrackingMetrics m = tracking_metrics(v, 0.5);
  EXPECT_NEAR(m.max_abs_e1, 0.01, 1e-15);
  EXPECT_NEAR(m.rms_e1, 0.01, 1e-15);
  EXPECT_NEAR(m.max_rel_e1_pct, 1.0, 1e-12);
}

}  // namespace
}  // namespace vsa
