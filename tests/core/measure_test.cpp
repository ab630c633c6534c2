// Scope-grade measurements (issue 16): cursor statistics, spectra, triggered capture.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "vsa/core/measure.hpp"
#include "vsa/core/trigger.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

struct Trace {
  std::vector<double> t, y;
};

Trace sine(double f_hz, double amplitude, double offset, double dt, std::size_t n,
           double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Trace tr;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    tr.t.push_back(t);
    tr.y.push_back(offset + amplitude * std::sin(2 * kPi * f_hz * t) + noise * g(rng));
  }
  return tr;
}

}  // namespace

TEST(Measure, WindowStatsAreThoseOfTheSamplesBetweenTheCursors) {
  const Trace tr = sine(50.0, 2.0, 0.5, 1e-4, 20001);
  // Cursors in either order; exactly 10 periods from 0.1 s to 0.3 s.
  const auto s = vsa::measure::window_stats(tr.t, tr.y, 0.3, 0.1);
  EXPECT_EQ(s.count, 2001u);
  EXPECT_NEAR(s.t0_s, 0.1, 1e-12);
  EXPECT_NEAR(s.t1_s, 0.3, 1e-12);
  // Independently, by brute force over the same samples.
  double mn = 1e9, mx = -1e9, sum = 0, sq = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.t[i] < 0.1 || tr.t[i] > 0.3) continue;
    mn = std::min(mn, tr.y[i]);
    mx = std::max(mx, tr.y[i]);
    sum += tr.y[i];
    sq += tr.y[i] * tr.y[i];
    ++n;
  }
  EXPECT_EQ(s.count, n);
  EXPECT_DOUBLE_EQ(s.min, mn);
  EXPECT_DOUBLE_EQ(s.max, mx);
  EXPECT_NEAR(s.mean, sum / static_cast<double>(n), 1e-12);
  EXPECT_NEAR(s.rms, std::sqrt(sq / static_cast<double>(n)), 1e-12);
  EXPECT_DOUBLE_EQ(s.peak_to_peak, mx - mn);
  // And against the theory of a sine on an offset: mean 0.5, RMS √(0.5² + 2²/2), p-p 4.
  EXPECT_NEAR(s.mean, 0.5, 1e-3);
  EXPECT_NEAR(s.rms, std::sqrt(0.25 + 2.0), 1e-3);
  EXPECT_NEAR(s.peak_to_peak, 4.0, 1e-6);
}

TEST(Measure, WindowStatsRefuseAnEmptyWindowAndBadData) {
  const Trace tr = sine(50.0, 1.0, 0.0, 1e-3, 100);
  EXPECT_THROW(vsa::measure::window_stats(tr.t, tr.y, 5.0, 6.0), std::invalid_argument);
  EXPECT_THROW(vsa::measure::window_stats(tr.t, std::vector<double>(3, 0.0), 0.0, 1.0),
               std::invalid_argument);
  std::vector<double> bad = tr.y;
  bad[10] = std::nan("");
  EXPECT_THROW(vsa::measure::window_stats(tr.t, bad, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(vsa::measure::window_stats(tr.t, tr.y, std::nan(""), 1.0), std::invalid_argument);
}

TEST(Measure, TheSpectrumOfA137HertzSineInNoisePeaksAt137HertzWithinOneBin) {
  // 137 Hz, amplitude 0.8, noise σ 0.5, at 10 kHz for 2 s; Welch over 8 segments.
  const double dt = 1e-4;
  const Trace tr = sine(137.0, 0.8, 0.3, dt, 20000, 0.5, 7);
  for (auto w : {vsa::measure::Window::kHann, vsa::measure::Window::kBlackmanHarris,
                 vsa::measure::Window::kFlatTop, vsa::measure::Window::kHamming}) {
    vsa::measure::SpectrumOptions o;
    o.window = w;
    o.segments = 8;
    const auto s = vsa::measure::spectrum(tr.y, dt, o);
    EXPECT_EQ(s.segments, 8);
    EXPECT_EQ(s.segment_length, 4444u);
    EXPECT_NEAR(s.resolution_hz, 1.0 / (4444 * dt), 1e-9);
    EXPECT_LE(std::abs(s.peak_hz - 137.0), s.resolution_hz) << to_string(w);
  }
}

TEST(Measure, FlatTopReadsASinesAmplitudeAndThePsdHoldsTheVariance) {
  const double dt = 1e-4;
  // 137 Hz is not on a bin of 2 s: the flat-top window still reads the amplitude within 0.1 %.
  const Trace tr = sine(137.3, 0.8, 0.3, dt, 20000);
  vsa::measure::SpectrumOptions o;
  o.window = vsa::measure::Window::kFlatTop;
  const auto a = vsa::measure::spectrum(tr.y, dt, o);
  EXPECT_NEAR(a.peak_value, 0.8, 0.8e-3);
  // Parseval: Σ PSD·Δf = the variance of the samples (the sine's A²/2 plus the noise's σ²).
  const Trace noisy = sine(137.0, 0.8, 0.3, dt, 20000, 0.5, 3);
  double mean = 0, var = 0;
  for (double v : noisy.y) mean += v;
  mean /= static_cast<double>(noisy.y.size());
  for (double v : noisy.y) var += (v - mean) * (v - mean);
  var /= static_cast<double>(noisy.y.size());
  vsa::measure::SpectrumOptions p;
  p.window = vsa::measure::Window::kRectangular;
  p.scaling = vsa::measure::Scaling::kPsd;
  const auto d = vsa::measure::spectrum(noisy.y, dt, p);
  double total = 0;
  for (double v : d.value) total += v * d.resolution_hz;
  EXPECT_NEAR(total, var, 1e-9 * var);
  // With Hann and Welch, within the estimator's scatter (a few per cent).
  p.window = vsa::measure::Window::kHann;
  p.segments = 8;
  const auto h = vsa::measure::spectrum(noisy.y, dt, p);
  total = 0;
  for (double v : h.value) total += v * h.resolution_hz;
  EXPECT_NEAR(total, var, 0.05 * var);
  EXPECT_NEAR(h.enbw_hz, 1.5 * h.resolution_hz, 1e-9) << "Hann's ENBW is 1.5 bins";
}

TEST(Measure, TheSpectrumRefusesWhatItCannotTransform) {
  const std::vector<double> y(100, 1.0);
  EXPECT_THROW(vsa::measure::spectrum(y, 0.0), std::invalid_argument);
  vsa::measure::SpectrumOptions o;
  o.segments = 0;
  EXPECT_THROW(vsa::measure::spectrum(y, 1e-3, o), std::invalid_argument);
  o.segments = 20;  // 9 samples per segment
  EXPECT_THROW(vsa::measure::spectrum(y, 1e-3, o), std::invalid_argument);
  std::vector<double> bad = y;
  bad[5] = std::nan("");
  EXPECT_THROW(vsa::measure::spectrum(bad, 1e-3), std::invalid_argument);
  EXPECT_EQ(vsa::measure::window_from_string("flattop"), vsa::measure::Window::kFlatTop);
  EXPECT_FALSE(vsa::measure::window_from_string("kaiser").has_value());
}

namespace {

std::vector<vsa::Sample> e1_sine(double f_hz, double t_end, double dt) {
  std::vector<vsa::Sample> v;
  for (double t = 0.0; t <= t_end + 1e-12; t += dt) {
    vsa::Sample s;
    s.t = t;
    s.e1 = std::sin(2 * kPi * f_hz * t);
    v.push_back(s);
  }
  return v;
}

}  // namespace

TEST(Trigger, ARisingCrossingCapturesTheWindowWithTheAskedPreTrigger) {
  // e1 = sin(2π·10 t) crosses 0.5 rising at t = (1/12)/10 s + k/10 s.
  vsa::TriggerSettings ts;
  ts.level = 0.5;
  ts.window_s = 0.04;
  ts.pre_fraction = 0.25;
  ts.mode = vsa::TriggerMode::kSingle;
  vsa::TriggeredCapture cap(ts);
  const double dt = 1e-4;
  EXPECT_TRUE(cap.push(e1_sine(10.0, 0.5, dt)));
  EXPECT_EQ(cap.state(), vsa::TriggeredCapture::State::kIdle) << "single: one capture";
  EXPECT_EQ(cap.captures(), 1u);
  const double t_trig = 1.0 / 120.0;
  EXPECT_NEAR(cap.trigger_time(), t_trig, 1e-6) << "interpolated between samples";
  EXPECT_FALSE(cap.forced());
  const auto& c = cap.capture();
  ASSERT_FALSE(c.empty());
  // 0.25 of the 40 ms window before the trigger (clipped at t = 0: the record starts there).
  EXPECT_NEAR(c.front().t, std::max(0.0, t_trig - 0.01), dt);
  EXPECT_NEAR(c.back().t, t_trig + 0.03, dt);
}

TEST(Trigger, FallingEdgesNormalModeReArmsAndTheLevelIsCrossedDownward) {
  vsa::TriggerSettings ts;
  ts.level = 0.0;
  ts.edge = vsa::TriggerEdge::kFalling;
  ts.window_s = 0.02;
  ts.pre_fraction = 0.5;
  ts.mode = vsa::TriggerMode::kNormal;
  vsa::TriggeredCapture cap(ts);
  cap.push(e1_sine(10.0, 1.0, 1e-4));
  // Falling zero crossings at 0.05 + k·0.1 s: 10 in the first second, the last one's window ends
  // at 0.96 s, so all ten complete.
  EXPECT_EQ(cap.captures(), 10u);
  EXPECT_NEAR(cap.trigger_time(), 0.95, 1e-6);
  EXPECT_EQ(cap.state(), vsa::TriggeredCapture::State::kArmed);
  // Around a falling crossing: e1 > 0 before the trigger, < 0 after.
  for (const auto& s : cap.capture()) {
    if (s.t < cap.trigger_time() - 1e-4) {
      EXPECT_GT(s.e1, 0.0) << s.t;
    }
    if (s.t > cap.trigger_time() + 1e-4) {
      EXPECT_LT(s.e1, 0.0) << s.t;
    }
  }
}

TEST(Trigger, AutoModeCapturesAWindowWithoutATriggerAndForceTriggersOnAnEvent) {
  vsa::TriggerSettings ts;
  ts.level = 5.0;  // never reached
  ts.window_s = 0.1;
  ts.pre_fraction = 0.5;
  ts.mode = vsa::TriggerMode::kAuto;
  vsa::TriggeredCapture autocap(ts);
  autocap.push(e1_sine(10.0, 0.35, 1e-4));
  EXPECT_EQ(autocap.captures(), 3u) << "one per 0.1 s of no trigger";
  EXPECT_TRUE(autocap.forced());
  EXPECT_NEAR(autocap.capture().back().t - autocap.capture().front().t, 0.1, 2e-4);

  ts.mode = vsa::TriggerMode::kSingle;
  vsa::TriggeredCapture event(ts);
  auto samples = e1_sine(10.0, 0.3, 1e-4);
  const std::vector<vsa::Sample> before(samples.begin(), samples.begin() + 2001);  // to 0.2 s
  const std::vector<vsa::Sample> after(samples.begin() + 2001, samples.end());
  event.push(before);
  EXPECT_EQ(event.captures(), 0u);
  event.force();  // e.g. the e-stop at t = 0.2 s: the 50 ms before it are kept
  EXPECT_TRUE(event.push(after));
  EXPECT_TRUE(event.forced());
  EXPECT_NEAR(event.trigger_time(), 0.2, 1e-9);
  EXPECT_NEAR(event.capture().front().t, 0.15, 1e-4);
  EXPECT_NEAR(event.capture().back().t, 0.25, 1e-4);
  event.arm();
  EXPECT_EQ(event.state(), vsa::TriggeredCapture::State::kArmed);
}

TEST(Trigger, SettingsThatCannotCaptureAreRefused) {
  vsa::TriggerSettings ts;
  ts.window_s = 0.0;
  EXPECT_THROW(vsa::TriggeredCapture{ts}, std::invalid_argument);
  ts.window_s = 0.1;
  ts.pre_fraction = 1.5;
  EXPECT_THROW(vsa::TriggeredCapture{ts}, std::invalid_argument);
  ts.pre_fraction = 0.5;
  ts.level = std::nan("");
  EXPECT_THROW(vsa::TriggeredCapture{ts}, std::invalid_argument);
}

TEST(Measure, ThePeakSearchStartsWherePeakFromSays) {
  // A large 5 Hz tracking component and a small 2 kHz chatter: the peak above 100 Hz is the
  // chatter.
  const double dt = 1e-5;
  std::vector<double> y;
  for (int i = 0; i < 100000; ++i) {
    const double t = i * dt;
    y.push_back(3.0 * std::sin(2 * kPi * 5.0 * t) + 0.05 * std::sin(2 * kPi * 2000.0 * t));
  }
  vsa::measure::SpectrumOptions o;
  const auto all = vsa::measure::spectrum(y, dt, o);
  EXPECT_NEAR(all.peak_hz, 5.0, all.resolution_hz);
  o.peak_from_hz = 100.0;
  const auto chatter = vsa::measure::spectrum(y, dt, o);
  EXPECT_NEAR(chatter.peak_hz, 2000.0, chatter.resolution_hz);
  EXPECT_NEAR(chatter.peak_value, 0.05, 0.01) << "Hann on a bin: the amplitude";
}
