// Triggered capture on the Live tab (issue 16, item 1) as a user meets it: the Trigger row above
// the plot set with clicks and keys, a run, and the plot showing the capture's window with the
// trigger instant and the level marked; single mode stops after one capture until Arm.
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

}  // namespace
}  // namespace vsa::widgets
