// Triggered capture on the Live tab (issue 16, item 1) as a user meets it: the Trigger row above
// the plot set with clicks and keys, a run, and the plot showing the capture's window with the
// trigger instant and the level marked; single mode stops after one capture until Arm; normal
// mode captures every crossing and waits between them; auto mode free-runs until one; the
// falling and either edges trigger where rising does not.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/trigger_bar.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

constexpr double kDurationS = 1.0;
constexpr double kWindowS = 0.2;
constexpr double kPre = 0.25;

// Runs the scenario (Space, as the user does) and waits until the live plot has drawn all of it.
void run_to_end(MainWindow& w) {
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 20000));
  QTest::qWait(100);  // the last drain
}

// The live plot's e1 trace.
PlotView::TraceRef e1_trace(const PlotView& live) {
  for (const PlotView::TraceRef& r : live.measurableTraces()) {
    if (r.sample_column == QStringLiteral("e1")) return r;
  }
  ADD_FAILURE() << "no e1 trace on the Live plot";
  return {};
}

// A level e1 first crosses rising at a time with a whole window around it: halfway between the
// largest e1 before the window's pre-trigger part could hold and the largest e1 of the run before
// the window's end must fit. NaN when e1 never rises above its start there.
double level_crossed_once_with_room(const std::vector<double>& t, const std::vector<double>& e1) {
  const double early_end_s = kPre * kWindowS + 0.01;
  const double late_end_s = kDurationS - (1.0 - kPre) * kWindowS - 0.01;
  double early_max = -INFINITY, max = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= early_end_s) early_max = std::max(early_max, e1[i]);
    if (t[i] > early_end_s && t[i] <= late_end_s) max = std::max(max, e1[i]);
  }
  return max > early_max ? 0.5 * (early_max + max) : std::nan("");
}

void type_into(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

// Chooses the combo box's item `text` with the keyboard, as a user does.
void choose(QComboBox* box, const QString& text) {
  box->setFocus();
  const int target = box->findText(text);
  ASSERT_GE(target, 0) << text.toStdString();
  while (box->currentIndex() < target) QTest::keyClick(box, Qt::Key_Down);
  while (box->currentIndex() > target) QTest::keyClick(box, Qt::Key_Up);
}

struct Bar {
  QComboBox* column;
  QDoubleSpinBox* level;
  QComboBox* edge;
  QComboBox* mode;
  QSpinBox* pre;
  QDoubleSpinBox* window;
  QPushButton* run;
  QLabel* status;
};

// The Live tab's Trigger row (the Bench tab has one of its own).
Bar bar_of(const MainWindow& w) {
  const TriggerBar& t = *test::find<PlotTabs>(w)->liveTrigger();
  return {
      test::find<QComboBox>(t, "trigger.column"), test::find<QDoubleSpinBox>(t, "trigger.level"),
      test::find<QComboBox>(t, "trigger.edge"),   test::find<QComboBox>(t, "trigger.mode"),
      test::find<QSpinBox>(t, "trigger.pre"),     test::find<QDoubleSpinBox>(t, "trigger.window"),
      test::find<QPushButton>(t, "trigger.run"),  test::find<QLabel>(t, "trigger.status")};
}

// A first run without a trigger, to find a level e1 reaches; then the Trigger row set to e1
// rising through it, pre-trigger 25 %, window kWindowS, in `mode`.
double set_up(MainWindow& w, const QString& mode) {
  w.model().open_default();
  test::show_active(w);
  EXPECT_TRUE(test::applied(w.model(),
                            {"duration", [](Scenario& s) { s.sim.duration = kDurationS; }, true}));
  w.model().set_speed(0.0);
  run_to_end(w);
  PlotView* live = test::find<PlotView>(w, "plot.live");
  std::vector<double> t, e1;
  live->rawWindow(e1_trace(*live), 0.0, kDurationS, t, e1);
  const double level = level_crossed_once_with_room(t, e1);
  EXPECT_TRUE(std::isfinite(level)) << "e1 of the default scenario never rises";

  const Bar b = bar_of(w);
  choose(b.column, QStringLiteral("e1"));
  choose(b.edge, QStringLiteral("rising"));
  choose(b.mode, mode);
  type_into(b.level, QString::number(level, 'g', 6));
  type_into(b.pre, QStringLiteral("25"));
  type_into(b.window, QString::number(kWindowS));
  EXPECT_NEAR(b.level->value(), level, 1e-5 * std::abs(level));  // typed to 6 digits
  EXPECT_EQ(b.pre->value(), 25);
  EXPECT_DOUBLE_EQ(b.window->value(), kWindowS);
  QTest::mouseClick(b.run, Qt::LeftButton);
  return b.level->value();
}

TEST(Trigger, E1RisingThroughALevelIsShownWithTheAskedPreTrigger) {
  MainWindow w;
  const double level = set_up(w, QStringLiteral("normal"));
  ASSERT_FALSE(HasFailure());
  const Bar b = bar_of(w);
  EXPECT_TRUE(b.status->text().startsWith(QStringLiteral("armed")))
      << b.status->text().toStdString();
  run_to_end(w);

  const TriggerBar* trigger = test::find<PlotTabs>(w)->liveTrigger();
  ASSERT_NE(trigger->capture(), nullptr);
  ASSERT_GE(trigger->capture()->captures(), 1u);
  EXPECT_FALSE(trigger->capture()->forced());
  const double t_trig = trigger->capture()->trigger_time();
  EXPECT_TRUE(
      b.status->text().contains(QStringLiteral("triggered at t = %1 s").arg(t_trig, 0, 'f', 4)))
      << b.status->text().toStdString();

  // The plot shows the capture's window, the trigger a quarter of the way in.
  PlotView* live = test::find<PlotView>(w, "plot.live");
  const double t0 = t_trig - kPre * kWindowS, t1 = t_trig + (1.0 - kPre) * kWindowS;
  const auto [shown0, shown1] = live->timeRange();
  EXPECT_NEAR(shown0, t0, 1e-9);
  EXPECT_NEAR(shown1, t1, 1e-9);
  const QCPRange axis = live->axisRect(0)->axis(QCPAxis::atBottom)->range();
  EXPECT_NEAR(axis.lower, t0, 1e-9);
  EXPECT_NEAR(axis.upper, t1, 1e-9);
  EXPECT_DOUBLE_EQ(live->triggerMarkTime(), t_trig);

  // What is drawn there covers the window and crosses the level at t_trig, from below.
  std::vector<double> t, e1;
  live->rawWindow(e1_trace(*live), t0, t1, t, e1);
  ASSERT_GE(t.size(), 3u);
  const double dt = w.model().scenario().sim.output_dt;
  EXPECT_LE(t.front(), t0 + dt);
  EXPECT_GE(t.back(), t1 - dt);
  const auto after = std::lower_bound(t.begin(), t.end(), t_trig);
  ASSERT_NE(after, t.begin());
  ASSERT_NE(after, t.end());
  const std::size_t i = static_cast<std::size_t>(after - t.begin());
  EXPECT_LT(e1[i - 1], level);
  EXPECT_GE(e1[i], level);
  // The level line is in the panel that draws e1.
  const PlotView::TraceRef ref = e1_trace(*live);
  ASSERT_NE(live->triggerLevelLine(ref.panel), nullptr);
  EXPECT_TRUE(live->triggerLevelLine(ref.panel)->visible());
  EXPECT_DOUBLE_EQ(live->triggerLevelLine(ref.panel)->point1->coords().y(), level);

  // Stop: the run rolls in the plot again, the marks gone.
  QTest::mouseClick(
      test::find<QPushButton>(*test::find<PlotTabs>(w)->liveTrigger(), "trigger.stop"),
      Qt::LeftButton);
  EXPECT_NEAR(live->timeRange().first, 0.0, 1e-12);
  EXPECT_GE(live->timeRange().second, kDurationS);
  EXPECT_TRUE(std::isnan(live->triggerMarkTime()));
}

TEST(Trigger, SingleModeStopsAfterOneCaptureAndArmTakesTheNext) {
  MainWindow w;
  set_up(w, QStringLiteral("single"));
  ASSERT_FALSE(HasFailure());
  const Bar b = bar_of(w);
  EXPECT_EQ(b.run->text(), QStringLiteral("Arm"));
  EXPECT_FALSE(b.run->isEnabled());  // armed already
  run_to_end(w);
  const TriggerBar* trigger = test::find<PlotTabs>(w)->liveTrigger();
  ASSERT_EQ(trigger->capture()->captures(), 1u);
  const double first_s = trigger->capture()->trigger_time();
  EXPECT_TRUE(b.run->isEnabled());
  EXPECT_TRUE(b.status->text().startsWith(QStringLiteral("stopped after one capture")))
      << b.status->text().toStdString();

  // A run without Arm is not watched: no capture, the plot rolls.
  PlotView* live = test::find<PlotView>(w, "plot.live");
  run_to_end(w);
  EXPECT_EQ(trigger->capture()->captures(), 0u);
  EXPECT_TRUE(std::isnan(live->triggerMarkTime()));
  EXPECT_NEAR(live->timeRange().first, 0.0, 1e-12);

  // Arm, run: the same crossing captured again, then stopped again.
  QTest::mouseClick(b.run, Qt::LeftButton);
  EXPECT_FALSE(b.run->isEnabled());
  EXPECT_TRUE(b.status->text().startsWith(QStringLiteral("armed")))
      << b.status->text().toStdString();
  run_to_end(w);
  ASSERT_EQ(trigger->capture()->captures(), 1u);
  EXPECT_DOUBLE_EQ(trigger->capture()->trigger_time(), first_s);
  EXPECT_DOUBLE_EQ(live->triggerMarkTime(), first_s);
  EXPECT_TRUE(b.run->isEnabled());
}

// The times `edge` crossings of `level` trigger the engine in normal mode with the window
// kWindowS, pre-trigger kPre: interpolated between two samples, none while a capture fills.
std::vector<double> triggers(const std::vector<double>& t, const std::vector<double>& v,
                             double level, TriggerEdge edge) {
  std::vector<double> out;
  bool filling = false;
  double end_s = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (filling) {
      filling = t[i] < end_s;  // the capture completes at this sample, which is not checked
      continue;
    }
    const bool rising = v[i - 1] < level && v[i] >= level;
    const bool falling = v[i - 1] > level && v[i] <= level;
    const bool hit = edge == TriggerEdge::kRising    ? rising
                     : edge == TriggerEdge::kFalling ? falling
                                                     : rising || falling;
    if (!hit) continue;
    const double f = (level - v[i - 1]) / (v[i] - v[i - 1]);
    out.push_back(t[i - 1] + f * (t[i] - t[i - 1]));
    end_s = out.back() + (1.0 - kPre) * kWindowS;
    filling = t[i] < end_s;
  }
  return out;
}

// The live plot's e1 over the whole run just drawn.
void live_e1(MainWindow& w, double duration_s, std::vector<double>& t, std::vector<double>& e1) {
  PlotView* live = test::find<PlotView>(w, "plot.live");
  live->rawWindow(e1_trace(*live), 0.0, duration_s, t, e1);
}

// A first run of `duration_s` without a trigger; its e1 in t, e1.
void first_run(MainWindow& w, double duration_s, std::vector<double>& t, std::vector<double>& e1) {
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), duration_s));
  run_to_end(w);
  live_e1(w, duration_s, t, e1);
  ASSERT_GE(t.size(), 3u);
}

// The Trigger row set as a user sets it: e1, `edge` through `level`, `mode`, pre-trigger 25 %,
// window kWindowS; then Run (or Arm).
void set_bar(MainWindow& w, const QString& edge, const QString& mode, double level) {
  const Bar b = bar_of(w);
  choose(b.column, QStringLiteral("e1"));
  choose(b.edge, edge);
  choose(b.mode, mode);
  type_into(b.level, QString::number(level, 'g', 17));
  type_into(b.pre, QStringLiteral("25"));
  type_into(b.window, QString::number(kWindowS));
  EXPECT_EQ(b.edge->currentText(), edge);
  EXPECT_EQ(b.mode->currentText(), mode);
  EXPECT_DOUBLE_EQ(b.level->value(), level);
  if (b.run->isEnabled()) QTest::mouseClick(b.run, Qt::LeftButton);
}

// The plot shows the capture of the trigger at t_trig: its window, a quarter of it before.
void expect_shown_at(MainWindow& w, double t_trig) {
  PlotView* live = test::find<PlotView>(w, "plot.live");
  const auto [shown0, shown1] = live->timeRange();
  EXPECT_NEAR(shown0, t_trig - kPre * kWindowS, 1e-9);
  EXPECT_NEAR(shown1, t_trig + (1.0 - kPre) * kWindowS, 1e-9);
  EXPECT_DOUBLE_EQ(live->triggerMarkTime(), t_trig);
}

// Auto mode: a level never crossed still gives a capture each window (the display free-runs,
// marked "forced"); once the level is crossed, the capture shown is the triggered one.
TEST(Trigger, AutoModeFreeRunsUntilTheLevelIsCrossedThenShowsTheTrigger) {
  constexpr double kRunS = 1.0;
  MainWindow w;
  std::vector<double> t, e1;
  ASSERT_NO_FATAL_FAILURE(first_run(w, kRunS, t, e1));
  const double far_above = 1e3 * (1.0 + *std::max_element(e1.begin(), e1.end()) -
                                  *std::min_element(e1.begin(), e1.end()));
  ASSERT_TRUE(triggers(t, e1, far_above, TriggerEdge::kEither).empty());
  set_bar(w, QStringLiteral("rising"), QStringLiteral("auto"), far_above);
  ASSERT_FALSE(HasFailure());
  run_to_end(w);
  const TriggerBar* trigger = test::find<PlotTabs>(w)->liveTrigger();
  ASSERT_NE(trigger->capture(), nullptr);
  // One capture per window of waiting: 5 in 1 s of 0.2 s windows (4 when the sampling rounds
  // the last one past the end); never sooner than a window.
  EXPECT_GE(trigger->capture()->captures(), 4u);
  EXPECT_LE(trigger->capture()->captures(), 5u);
  EXPECT_TRUE(trigger->capture()->forced());
  const double t_forced = trigger->capture()->trigger_time();
  // The display followed the run: the window shown is the last one, ending within a window of
  // the run's end, not the first.
  EXPECT_GE(t_forced + (1.0 - kPre) * kWindowS, kRunS - kWindowS);
  expect_shown_at(w, t_forced);
  EXPECT_TRUE(bar_of(w).status->text().contains(QStringLiteral("(forced)")))
      << bar_of(w).status->text().toStdString();

  // A level first crossed after a window of waiting: free-run once or more, then the trigger,
  // and the run ends before auto would free-run again.
  const double level = [&] {
    double early_max = -INFINITY, later_max = -INFINITY;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] <= kWindowS + 0.02) early_max = std::max(early_max, e1[i]);
      if (t[i] > kWindowS + 0.02 && t[i] <= kRunS - kWindowS) {
        later_max = std::max(later_max, e1[i]);
      }
    }
    return later_max > early_max ? 0.5 * (early_max + later_max) : std::nan("");
  }();
  ASSERT_TRUE(std::isfinite(level)) << "e1 of the default scenario never rises";
  const std::vector<double> hits = triggers(t, e1, level, TriggerEdge::kRising);
  ASSERT_FALSE(hits.empty());
  const double t_hit = hits.front();
  ASSERT_GT(t_hit, kWindowS);
  ASSERT_NO_FATAL_FAILURE(
      test::shorten(w.model(), t_hit + (1.0 - kPre) * kWindowS + 0.5 * kWindowS));
  set_bar(w, QStringLiteral("rising"), QStringLiteral("auto"), level);
  ASSERT_FALSE(HasFailure());
  run_to_end(w);
  ASSERT_NE(trigger->capture(), nullptr);
  EXPECT_GE(trigger->capture()->captures(), 2u);  // free-ran before the crossing
  EXPECT_FALSE(trigger->capture()->forced());
  EXPECT_NEAR(trigger->capture()->trigger_time(), t_hit, 1e-9);
  expect_shown_at(w, trigger->capture()->trigger_time());
  EXPECT_FALSE(bar_of(w).status->text().contains(QStringLiteral("(forced)")))
      << bar_of(w).status->text().toStdString();
}

// Normal mode: every crossing is captured, the second replacing the first; between them the
// display keeps the first (it does not free-run as auto does).
TEST(Trigger, NormalModeCapturesEachCrossingAndWaitsBetweenThem) {
  constexpr double kRunS = 2.0;
  MainWindow w;
  std::vector<double> t, e1;
  ASSERT_NO_FATAL_FAILURE(first_run(w, kRunS, t, e1));
  // A level e1 crosses rising exactly twice (as the engine sees it), the first with its
  // pre-trigger part in the run, more than a window between the first capture and the second
  // crossing, and the second capture complete before the end.
  std::vector<double> sorted = e1;
  std::sort(sorted.begin(), sorted.end());
  double level = std::nan("");
  std::vector<double> hits;
  for (int q = 1; q < 200 && std::isnan(level); ++q) {
    const std::size_t k = sorted.size() * static_cast<std::size_t>(q) / 200;
    const double l = 0.5 * (sorted[k] + sorted[k + 1]);  // between samples, equal to none
    hits = triggers(t, e1, l, TriggerEdge::kRising);
    if (hits.size() == 2 && hits[0] > kPre * kWindowS + 0.01 &&
        hits[1] - (hits[0] + (1.0 - kPre) * kWindowS) > 1.5 * kWindowS &&
        hits[1] + (1.0 - kPre) * kWindowS < kRunS - 0.01) {
      level = l;
    }
  }
  ASSERT_TRUE(std::isfinite(level)) << "no level e1 crosses twice with room";
  const double first_done_s = hits[0] + (1.0 - kPre) * kWindowS;

  // A run that ends more than a window after the first capture, before the second crossing:
  // the first capture is still shown, nothing forced, still armed.
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), first_done_s + 1.25 * kWindowS));
  set_bar(w, QStringLiteral("rising"), QStringLiteral("normal"), level);
  ASSERT_FALSE(HasFailure());
  run_to_end(w);
  const TriggerBar* trigger = test::find<PlotTabs>(w)->liveTrigger();
  ASSERT_NE(trigger->capture(), nullptr);
  EXPECT_EQ(trigger->capture()->captures(), 1u);
  EXPECT_FALSE(trigger->capture()->forced());
  EXPECT_NEAR(trigger->capture()->trigger_time(), hits[0], 1e-9);
  expect_shown_at(w, trigger->capture()->trigger_time());
  EXPECT_TRUE(bar_of(w).status->text().startsWith(QStringLiteral("armed")))
      << bar_of(w).status->text().toStdString();

  // The whole run: both crossings captured, the second shown.
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), kRunS));
  std::vector<double> seen;  // the trigger time of each capture the display was given
  QObject::connect(trigger, &TriggerBar::captured, &w,
                   [&] { seen.push_back(trigger->capture()->trigger_time()); });
  run_to_end(w);
  ASSERT_NE(trigger->capture(), nullptr);
  EXPECT_EQ(trigger->capture()->captures(), 2u);
  EXPECT_FALSE(trigger->capture()->forced());
  EXPECT_NEAR(trigger->capture()->trigger_time(), hits[1], 1e-9);
  expect_shown_at(w, trigger->capture()->trigger_time());
  ASSERT_FALSE(seen.empty());
  EXPECT_NEAR(seen.back(), hits[1], 1e-9);
  for (double s : seen) {
    EXPECT_TRUE(std::abs(s - hits[0]) < 1e-9 || std::abs(s - hits[1]) < 1e-9) << s;
  }
}

// Falling and either edges: a level e1 first crosses going down is captured there by "falling"
// and "either"; "rising" does not trigger at that crossing.
TEST(Trigger, FallingAndEitherEdgesTriggerWhereRisingDoesNot) {
  MainWindow w;
  std::vector<double> t, e1;
  ASSERT_NO_FATAL_FAILURE(first_run(w, kDurationS, t, e1));
  // Halfway between where e1 starts and its lowest before the window's end must fit: e1 starts
  // above the level and crosses it falling first (then rising, if it comes back).
  const double late_end_s = kDurationS - (1.0 - kPre) * kWindowS - 0.01;
  double low = INFINITY;
  for (std::size_t i = 0; i < t.size() && t[i] <= late_end_s; ++i) low = std::min(low, e1[i]);
  ASSERT_LT(low, e1.front()) << "e1 of the default scenario never falls";
  const double level = 0.5 * (e1.front() + low);
  const std::vector<double> falls = triggers(t, e1, level, TriggerEdge::kFalling);
  ASSERT_FALSE(falls.empty());
  const double t_fall = falls.front();
  const std::vector<double> rises = triggers(t, e1, level, TriggerEdge::kRising);
  ASSERT_TRUE(rises.empty() || rises.front() > t_fall);  // e1 is above the level until t_fall

  const TriggerBar* trigger = test::find<PlotTabs>(w)->liveTrigger();
  PlotView* live = test::find<PlotView>(w, "plot.live");
  for (const QString& edge : {QStringLiteral("falling"), QStringLiteral("either")}) {
    SCOPED_TRACE(edge.toStdString());
    set_bar(w, edge, QStringLiteral("single"), level);
    run_to_end(w);
    ASSERT_NE(trigger->capture(), nullptr);
    EXPECT_EQ(trigger->capture()->captures(), 1u);
    if (trigger->capture()->captures() == 0) continue;  // the next edge is checked still
    EXPECT_FALSE(trigger->capture()->forced());
    const double t_trig = trigger->capture()->trigger_time();
    EXPECT_NEAR(t_trig, t_fall, 1e-9);
    expect_shown_at(w, t_trig);
    // What is drawn crosses the level at t_trig, from above.
    std::vector<double> tw, ew;
    live->rawWindow(e1_trace(*live), t_trig - kPre * kWindowS, t_trig + (1.0 - kPre) * kWindowS, tw,
                    ew);
    const auto after = std::lower_bound(tw.begin(), tw.end(), t_trig);
    ASSERT_NE(after, tw.begin());
    ASSERT_NE(after, tw.end());
    const std::size_t i = static_cast<std::size_t>(after - tw.begin());
    EXPECT_GT(ew[i - 1], level);
    EXPECT_LE(ew[i], level);
  }

  // Rising, the same level: not at that crossing (at a later rise, or not at all).
  set_bar(w, QStringLiteral("rising"), QStringLiteral("single"), level);
  ASSERT_FALSE(HasFailure());
  run_to_end(w);
  ASSERT_NE(trigger->capture(), nullptr);
  if (rises.empty()) {
    EXPECT_EQ(trigger->capture()->captures(), 0u);
  }
  if (trigger->capture()->captures() == 0) {
    EXPECT_TRUE(std::isnan(live->triggerMarkTime()));
  } else {
    EXPECT_GT(trigger->capture()->trigger_time(), t_fall + 1e-9);
  }
}

}  // namespace
}  // namespace vsa::widgets
