// Bench sessions of hours (issue 13, item 2): the live plot keeps the last seconds raw and the
// whole session as a min/max envelope in fixed memory. A 2 h session at 1 kHz goes through the
// GUI's drain path faster than real time (each tick finds 50 s of samples waiting), and the
// whole-session view is asked for with the mouse and the keyboard, as a user does.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QTest>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>

#include "test_support.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/bench/bench_plot.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {
namespace {

constexpr double kRateHz = 1000.0;
constexpr double kRigT0S = 123.0;            // s, the rig clock at the first sample
constexpr std::uint64_t kSpikeAt = 600'000;  // t = 600 s
constexpr double kSpikeNm = 50.0;            // T_cmd, 25 × its usual amplitude
constexpr int kTorquePanel = 2, kTcmd = 0;

// The rig's sample i: the paper's kind of reference, a small tracking error, a torque of ±2 N·m,
// and a one-sample torque spike at t = 600 s.
hw::BenchSample rig_sample(std::uint64_t i) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double t = static_cast<double>(i) / kRateHz;
  hw::BenchSample b;
  b.rig_time = kRigT0S + t;
  b.t = t;
  b.seq = static_cast<std::uint16_t>(i);
  b.armed = true;
  b.theta_d = 0.5 * std::sin(kTwoPi * 0.2 * t);
  b.e1 = 1e-3 * std::sin(kTwoPi * 3.0 * t);
  b.theta = b.theta_d + b.e1;
  b.T_cmd = i == kSpikeAt ? kSpikeNm : 2.0 * std::sin(kTwoPi * 0.5 * t);
  b.T_meas = 0.98 * b.T_cmd;
  b.T_d_hat = 0.1 * std::cos(kTwoPi * 0.1 * t);
  return b;
}

// The virtual rig's place, faster than real time: run(n) is n samples taken by the rig since the
// last tick, waiting in its ring; pop_sample is the ring's end the GUI drains.
class FastRig {
 public:
  void run(std::uint64_t n) { taken_ += n; }
  bool pop_sample(hw::BenchSample& b) {
    if (popped_ == taken_) return false;
    b = rig_sample(popped_++);
    return true;
  }

 private:
  std::uint64_t taken_ = 0, popped_ = 0;
};

long vm_rss_kB() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// GUI timer ticks, each finding `per_tick` samples, until the plot has received `total`.
void run_session(BenchPlot& plot, FastRig& rig, std::uint64_t total, std::uint64_t per_tick,
                 long* rss_at_5_min_kB = nullptr) {
  while (plot.samplesReceived() < total) {
    rig.run(std::min(per_tick, total - plot.samplesReceived()));
    plot.drain(rig);
    QCoreApplication::processEvents();  // the queued replot: every tick draws, as in the GUI
    if (rss_at_5_min_kB != nullptr && *rss_at_5_min_kB == 0 &&
        plot.samplesReceived() >= 300 * static_cast<std::uint64_t>(kRateHz)) {
      *rss_at_5_min_kB = vm_rss_kB();
    }
  }
}

QCPGraph* graph(const BenchPlot& plot, int series, int panel, int column) {
  return static_cast<QCPGraph*>(plot.view()->plottable(series, panel, column));
}

TEST(BenchHistory, TwoHoursAt1kHzKeepTheWholeSessionInFlatMemory) {
#ifdef __SANITIZE_ADDRESS__
  // ASan holds freed blocks in its quarantine (256 MB by default) and pads every allocation: the
  // process's VmRSS grew 230 → 517 MB here under ASan, so it measures ASan, not the plot's memory.
  // The release run measures it.
  GTEST_SKIP() << "VmRSS under AddressSanitizer measures its quarantine, not the plot";
#endif
  constexpr std::uint64_t kSession = 7'200'000;  // 2 h at 1 kHz
  BenchPlot plot;
  plot.widget()->resize(1200, 800);
  plot.widget()->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(plot.widget()));
  FastRig rig;
  long rss_5_min_kB = 0;
  run_session(plot, rig, kSession, BenchPlot::kMaxSamplesPerDrain, &rss_5_min_kB);
  const long rss_2_h_kB = vm_rss_kB();
  ASSERT_EQ(plot.samplesReceived(), kSession);
  const double now = plot.plotted().back().t;
  EXPECT_NEAR(now, static_cast<double>(kSession - 1) / kRateHz, 1e-9);

  // (b) Resident memory after 2 h within 10 % of what it was after 5 min.
  ASSERT_GT(rss_5_min_kB, 0);
  std::printf(
      "VmRSS after 5 min: %ld kB, after 2 h: %ld kB; envelope %zu B in %zu buckets of %llu\n",
      rss_5_min_kB, rss_2_h_kB, plot.history().bytes(), plot.history().size(),
      static_cast<unsigned long long>(plot.history().width()));
  EXPECT_LE(std::abs(rss_2_h_kB - rss_5_min_kB), rss_5_min_kB / 10)
      << "VmRSS " << rss_5_min_kB << " kB after 5 min, " << rss_2_h_kB << " kB after 2 h";

  // (a) The envelope covers the whole session, 0 … 7200 s.
  const workbench::SessionEnvelope& env = plot.history();
  EXPECT_EQ(env.samples(), kSession);
  EXPECT_EQ(env.bucket(0).t0, 0.0);
  EXPECT_EQ(env.bucket(env.size() - 1).t1, now);

  // (c) The recent window is raw: every sample of its last kWindowS s, in every trace.
  std::uint64_t in_window = 0;
  for (std::uint64_t i = kSession; i-- > 0;) {
    if (rig_sample(i).rig_time - kRigT0S < now - BenchPlot::kWindowS) break;
    ++in_window;
  }
  EXPECT_GE(in_window, 10000u);  // 10 s at 1 kHz, both ends included but for rounding
  EXPECT_LE(in_window, 10001u);
  ASSERT_EQ(plot.plotted().size(), in_window);
  const int columns[] = {2, 1, 3};
  for (int panel = 0; panel < 3; ++panel) {
    for (int c = 0; c < columns[panel]; ++c) {
      EXPECT_EQ(plot.view()->pointCount(0, panel, c), static_cast<int>(in_window))
          << "panel " << panel << " column " << c;
    }
  }
  const auto last = graph(plot, 0, kTorquePanel, kTcmd)->data()->constEnd() - 1;
  EXPECT_EQ(last->key, now);
  EXPECT_EQ(last->value, rig_sample(kSession - 1).T_cmd);

  // The user asks for the whole session with a click: the time axis shows 0 … now, the torque
  // axis reaches the spike, and the drawn band has it at 600 s.
  QToolButton* whole = plot.wholeSessionButton();
  ASSERT_TRUE(whole->isVisible());
  QTest::mouseClick(whole, Qt::LeftButton);
  QCoreApplication::processEvents();
  EXPECT_TRUE(whole->isChecked());
  EXPECT_EQ(plot.view()->timeRange(), std::make_pair(0.0, now));
  const QCPRange torque = plot.view()->axisRect(kTorquePanel)->axis(QCPAxis::atLeft)->range();
  EXPECT_GT(torque.upper, kSpikeNm);
  ASSERT_GE(plot.historySeries(), 0);
  const QCPGraph* band = graph(plot, plot.historySeries(), kTorquePanel, kTcmd);
  EXPECT_TRUE(band->visible());
  const double bucket_s = static_cast<double>(env.width()) / kRateHz;
  int spikes = 0;
  for (auto it = band->data()->constBegin(); it != band->data()->constEnd(); ++it) {
    if (it->value == kSpikeNm) {
      ++spikes;
      EXPECT_NEAR(it->key, 600.0, bucket_s);
    }
  }
  EXPECT_EQ(spikes, 1) << "the spike at 600 s in the whole-session band";

  // Space on the focused button: back to the last kWindowS s, the spike out of the axis.
  whole->setFocus();
  QTest::keyClick(whole, Qt::Key_Space);
  QCoreApplication::processEvents();
  EXPECT_FALSE(whole->isChecked());
  EXPECT_EQ(plot.view()->timeRange(), std::make_pair(now - BenchPlot::kWindowS, now));
  EXPECT_LT(plot.view()->axisRect(kTorquePanel)->axis(QCPAxis::atLeft)->range().upper, kSpikeNm);
}

TEST(BenchHistory, TheBandHidesWithItsLiveTraceAndANewLinkStartsWithout) {
  BenchPlot plot;
  plot.widget()->resize(1000, 700);
  plot.widget()->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(plot.widget()));
  FastRig rig;
  run_session(plot, rig, 60'000, 1000);  // 60 s in ticks of 1 s
  ASSERT_GE(plot.historySeries(), 0) << "50 s have left the raw window";
  QCPGraph* live = graph(plot, 0, kTorquePanel, kTcmd);
  const QCPGraph* band = graph(plot, plot.historySeries(), kTorquePanel, kTcmd);
  ASSERT_TRUE(band->visible());
  // A click on T_cmd's legend entry hides the live trace and its band; a second shows both.
  QCPLegend* legend = plot.view()->legend(kTorquePanel);
  QCPPlottableLegendItem* entry = legend->itemWithPlottable(live);
  ASSERT_NE(entry, nullptr);
  QCustomPlot* cp = plot.view()->customPlot();
  QTest::mouseClick(cp, Qt::LeftButton, {}, entry->outerRect().center());
  QCoreApplication::processEvents();
  EXPECT_FALSE(live->visible());
  EXPECT_FALSE(band->visible());
  QTest::qWait(400);  // not a double click
  QTest::mouseClick(cp, Qt::LeftButton, {}, entry->outerRect().center());
  QCoreApplication::processEvents();
  EXPECT_TRUE(live->visible());
  EXPECT_TRUE(band->visible());

  plot.clear();
  EXPECT_EQ(plot.historySeries(), -1);
  EXPECT_EQ(plot.view()->seriesCount(), 1);
  EXPECT_TRUE(plot.history().empty());
  EXPECT_EQ(plot.view()->timeRange(), std::make_pair(0.0, BenchPlot::kWindowS));
}

TEST(BenchHistory, TheBenchTabShowsTheWholeSessionButtonAboveItsPlot) {
  BenchPanel panel;
  panel.resize(1200, 800);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  auto* whole = test::find<QToolButton>(panel, "bench.wholeSession");
  ASSERT_NE(whole, nullptr);
  EXPECT_TRUE(whole->isVisible());
  EXPECT_FALSE(whole->isChecked());
  const QPoint button = whole->mapTo(&panel, QPoint(0, whole->height()));
  EXPECT_LE(button.y(), panel.plot()->mapTo(&panel, QPoint(0, 0)).y());
}

}  // namespace
}  // namespace vsa::widgets
