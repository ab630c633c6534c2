// The bench tab's trigger on an event (issue 16, item 1): with the source "e-stop", pressing
// E-STOP while armed captures the window around it, so the moments before the stop are kept and
// shown, the rig's torque still applied in them. With the source "arm", the window around the
// arm (disarmed, then driven); with "fault/disarm", the moments before a disarm.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "bench_wait.hpp"
#include "test_support.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/trigger_bar.hpp"

namespace vsa::widgets {
namespace {

using hw::BenchState;

using test::kTimeoutMs;
constexpr double kWindowS = 0.4;

bool wait_state(BenchPanel& p, BenchState wanted) {
  return test::wait_until([&] { return p.state() == wanted; }, kTimeoutMs);
}

void type_into(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

// Connects the virtual rig and sets the Trigger row as a user does: source `source_name`,
// normal mode, half the window before the trigger, Run.
void connect_and_trigger_on(BenchPanel& p, const QString& source_name) {
  p.resize(1400, 800);
  p.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&p));
  p.watchdogPeriods()->setValue(1000);  // this loaded VM stalls for 200 ms and more
  ASSERT_TRUE(p.connectLink()) << p.bannerText().toStdString();
  ASSERT_TRUE(wait_state(p, BenchState::kDisarmed)) << p.lastStatus().message;
  auto* source = p.findChild<QComboBox*>(QStringLiteral("trigger.source"));
  ASSERT_NE(source, nullptr);
  source->setFocus();
  const int wanted = source->findText(source_name);
  ASSERT_GE(wanted, 0);
  while (source->currentIndex() < wanted) QTest::keyClick(source, Qt::Key_Down);
  ASSERT_EQ(source->currentText(), source_name);
  type_into(p.findChild<QSpinBox*>(QStringLiteral("trigger.pre")), QStringLiteral("50"));
  type_into(p.findChild<QDoubleSpinBox*>(QStringLiteral("trigger.window")),
            QString::number(kWindowS));
  QTest::mouseClick(p.findChild<QPushButton*>(QStringLiteral("trigger.run")), Qt::LeftButton);
  const TriggerBar* trigger = p.findChild<TriggerBar*>();
  ASSERT_NE(trigger->capture(), nullptr);
  EXPECT_EQ(trigger->capture()->state(), TriggeredCapture::State::kArmed);
}

// The capture spans its window around t_trig, half of it before (to a sample of the virtual
// rig's 1 kHz telemetry), and the plot shows it: its window, its samples, the trigger marked.
void expect_window_shown(BenchPanel& p, const TriggeredCapture& c) {
  const double t_trig = c.trigger_time();
  const std::vector<Sample>& got = c.capture();
  ASSERT_FALSE(got.empty());
  const double rig_dt = 1e-3;  // s
  EXPECT_LE(got.front().t, t_trig - 0.5 * kWindowS + 2 * rig_dt);
  EXPECT_GE(got.back().t, t_trig + 0.5 * kWindowS - rig_dt);
  PlotView* view = p.plot();
  const auto [t0, t1] = view->timeRange();
  EXPECT_NEAR(t0, t_trig - 0.5 * kWindowS, 1e-9);
  EXPECT_NEAR(t1, t_trig + 0.5 * kWindowS, 1e-9);
  EXPECT_EQ(view->pointCount(0, 0, 0), static_cast<int>(got.size()));
  EXPECT_DOUBLE_EQ(view->triggerMarkTime(), t_trig);
}

TEST(TriggerBench, AnEStopWithTheEStopSourceCapturesTheArmedWindowBeforeIt) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_and_trigger_on(p, QStringLiteral("e-stop")));
  const TriggerBar* trigger = p.findChild<TriggerBar*>();

  ASSERT_TRUE(p.arm()) << p.bannerText().toStdString();
  ASSERT_TRUE(wait_state(p, BenchState::kArmed));
  // Armed for longer than the window's part before the trigger; arming did not trigger.
  ASSERT_TRUE(
      test::wait_until([&] { return p.lastSample().armed && p.lastSample().t > 1.0; }, kTimeoutMs));
  EXPECT_EQ(trigger->capture()->captures(), 0u);
  const double armed_until_s = p.plotted().back().t;
  QTest::mouseClick(p.estopButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_state(p, BenchState::kEStopped));
  ASSERT_TRUE(test::wait_until([&] { return trigger->capture()->captures() == 1; }, kTimeoutMs));

  const TriggeredCapture& c = *trigger->capture();
  EXPECT_TRUE(c.forced());
  const double t_trig = c.trigger_time();
  EXPECT_GE(t_trig, armed_until_s);  // at the e-stop, not before the click
  ASSERT_NO_FATAL_FAILURE(expect_window_shown(p, c));
  const std::vector<Sample>& got = c.capture();
  // Before the stop the controller drove the rig; after it, zero torque.
  const auto mid = std::lower_bound(got.begin(), got.end(), t_trig,
                                    [](const Sample& s, double t) { return s.t < t; });
  const auto driven =
      std::count_if(got.begin(), mid, [](const Sample& s) { return s.T_pm != 0.0; });
  EXPECT_GT(driven, (mid - got.begin()) / 2);
  EXPECT_EQ(got.back().T_pm, 0.0);
  const QString status = p.findChild<QLabel*>(QStringLiteral("trigger.status"))->text();
  EXPECT_TRUE(status.contains(QStringLiteral("(forced)"))) << status.toStdString();

  p.disconnectLink();
  ASSERT_TRUE(test::wait_until([&] { return !p.disconnecting(); }, kTimeoutMs));
}

// The capture around an event at t_trig, half the window before it: torque commanded (the rig
// armed) or not, as `driven_before` says, from its start to the switch, the other way from the
// switch to its end; its window and the plot as expect_window_shown. The panel sees a new state at
// its poll, after that poll's samples: the trigger is at the newest of them, at or after the
// switch, and the switch at most a sample after it (the state changed after the poll's last
// sample).
void expect_capture_switching(BenchPanel& p, bool driven_before) {
  const TriggerBar* trigger = p.findChild<TriggerBar*>();
  const TriggeredCapture& c = *trigger->capture();
  EXPECT_TRUE(c.forced());
  const double t_trig = c.trigger_time();
  ASSERT_NO_FATAL_FAILURE(expect_window_shown(p, c));
  const std::vector<Sample>& got = c.capture();
  const double rig_dt = 1e-3;  // s, the virtual rig's 1 kHz telemetry
  const auto driven = [](const Sample& s) { return s.T_pm != 0.0; };
  const auto first_switched = std::find_if(
      got.begin(), got.end(), [&](const Sample& s) { return driven(s) != driven_before; });
  ASSERT_NE(first_switched, got.end()) << "no switch in the capture";
  ASSERT_NE(first_switched, got.begin()) << "the capture starts after the switch";
  EXPECT_LE(first_switched->t, t_trig + 2 * rig_dt);
  // After the switch: zero torque throughout once disarmed; commanded in most samples once armed
  // (a controller's output may pass through zero).
  const auto switched = std::count_if(first_switched, got.end(),
                                      [&](const Sample& s) { return driven(s) != driven_before; });
  if (driven_before) {
    EXPECT_EQ(switched, got.end() - first_switched);
  } else {
    EXPECT_GT(switched, (got.end() - first_switched) / 2);
  }
  EXPECT_NE(driven(got.back()), driven_before);
}

TEST(TriggerBench, TheArmSourceCapturesTheWindowAroundTheArm) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_and_trigger_on(p, QStringLiteral("arm")));
  const TriggerBar* trigger = p.findChild<TriggerBar*>();
  // Disarmed for longer than the window's part before the trigger: no trigger yet.
  ASSERT_TRUE(test::wait_until([&] { return !p.plotted().empty() && p.plotted().back().t > 1.0; },
                               kTimeoutMs));
  EXPECT_EQ(trigger->capture()->captures(), 0u);
  const double disarmed_until_s = p.plotted().back().t;
  QTest::mouseClick(p.armButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_state(p, BenchState::kArmed)) << p.bannerText().toStdString();
  ASSERT_TRUE(test::wait_until([&] { return trigger->capture()->captures() == 1; }, kTimeoutMs));
  EXPECT_GE(trigger->capture()->trigger_time(), disarmed_until_s);  // at the arm, not before
  expect_capture_switching(p, false);

  p.disconnectLink();
  ASSERT_TRUE(test::wait_until([&] { return !p.disconnecting(); }, kTimeoutMs));
}

TEST(TriggerBench, TheDisarmSourceCapturesTheMomentsBeforeADisarm) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_and_trigger_on(p, QStringLiteral("fault/disarm")));
  const TriggerBar* trigger = p.findChild<TriggerBar*>();
  ASSERT_TRUE(p.arm()) << p.bannerText().toStdString();
  ASSERT_TRUE(wait_state(p, BenchState::kArmed));
  ASSERT_TRUE(
      test::wait_until([&] { return p.lastSample().armed && p.lastSample().t > 1.0; }, kTimeoutMs));
  EXPECT_EQ(trigger->capture()->captures(), 0u);  // arming did not trigger
  const double armed_until_s = p.plotted().back().t;
  QTest::mouseClick(test::find<QPushButton>(p, "bench.disarm"), Qt::LeftButton);
  ASSERT_TRUE(wait_state(p, BenchState::kDisarmed));
  ASSERT_TRUE(test::wait_until([&] { return trigger->capture()->captures() == 1; }, kTimeoutMs));
  EXPECT_GE(trigger->capture()->trigger_time(), armed_until_s);  // at the disarm, not before
  expect_capture_switching(p, true);
  const QString status = p.findChild<QLabel*>(QStringLiteral("trigger.status"))->text();
  EXPECT_TRUE(status.contains(QStringLiteral("(forced)"))) << status.toStdString();

  p.disconnectLink();
  ASSERT_TRUE(test::wait_until([&] { return !p.disconnecting(); }, kTimeoutMs));
}

}  // namespace
}  // namespace vsa::widgets
