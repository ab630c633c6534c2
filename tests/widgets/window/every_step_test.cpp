// "Record every step" in the Simulation panel: a click sets the output step to the integration
// step through the edit path (the live run and every study variant record each 1 µs step), a
// second click brings the previous output step back; with the adaptive integrator it is off.
// The live run so recorded goes to the model's TraceStore (past its memory part, into the
// store's file) and the Live tab draws from it: at full view one min and one max per pixel
// column (the plot does not hold the run), zoomed in with the wheel the raw 1 µs samples.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QCheckBox>
#include <QDockWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStyle>
#include <QStyleOptionButton>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

constexpr int kTorques = 2;  // the closed-loop live panels: Angles, Velocity, Torques (T_pm first)

// The Simulation panel's check box, its dock shown and in front (as a user brings it forward).
QCheckBox* every_step_box(MainWindow& w) {
  auto* box = test::find<QCheckBox>(w, "sim.every_step");
  for (QWidget* p = box; p != nullptr; p = p->parentWidget()) {
    if (auto* dock = qobject_cast<QDockWidget*>(p)) {
      dock->show();
      dock->raise();
    }
  }
  QApplication::processEvents();
  return box;
}

// Where a click toggles the check box: its indicator and label (not the rest of its row).
QPoint box_point(const QCheckBox& box) {
  QStyleOptionButton option;
  option.initFrom(&box);
  return box.style()->subElementRect(QStyle::SE_CheckBoxClickRect, &option, &box).center();
}

TEST(RecordEveryStep, AClickRecordsEveryStepOfEveryVariantAndASecondOneUndoesIt) {
  MainWindow w;
  w.model().open_default();
  w.show();
  // Set-up, not the behaviour under test: 20 ms keep each every-step variant at 20 001 samples.
  ASSERT_TRUE(
      test::applied(w.model(), {"duration", [](Scenario& s) { s.sim.duration = 0.02; }, true}));
  const double coarse = w.model().scenario().sim.output_dt;
  ASSERT_GT(coarse, w.model().scenario().sim.dt);
  QCheckBox* box = every_step_box(w);
  ASSERT_NE(box, nullptr);
  ASSERT_TRUE(box->isVisible());
  EXPECT_FALSE(box->isChecked());
  ASSERT_TRUE(box->isEnabled());

  QTest::mouseClick(box, Qt::LeftButton, {}, box_point(*box));
  EXPECT_TRUE(box->isChecked());
  EXPECT_EQ(w.model().scenario().sim.output_dt, w.model().scenario().sim.dt);
  // The re-run of every variant with one sample per step (results of earlier edits may come first).
  const double dt = w.model().scenario().sim.dt;
  const auto every_step = static_cast<std::size_t>(std::lround(0.02 / dt)) + 1;
  EXPECT_TRUE(test::wait_until(
      [&] {
        const auto& runs = w.model().document().results();
        return !runs.empty() && std::all_of(runs.begin(), runs.end(), [&](const auto& r) {
          return r.samples.size() == every_step;
        });
      },
      30000));

  QTest::mouseClick(box, Qt::LeftButton, {}, box_point(*box));
  EXPECT_FALSE(box->isChecked());
  EXPECT_EQ(w.model().scenario().sim.output_dt, coarse);
}

TEST(RecordEveryStep, IsOffWithTheAdaptiveIntegratorAndSaysWhy) {
  MainWindow w;
  w.model().open_default();
  w.show();
  QCheckBox* box = every_step_box(w);
  ASSERT_TRUE(box->isEnabled());
  QPushButton* fast = nullptr;
  for (QPushButton* b : box->parentWidget()->findChildren<QPushButton*>()) {
    if (b->text() == QStringLiteral("Fast setting")) fast = b;
  }
  ASSERT_NE(fast, nullptr);
  QTest::mouseClick(fast, Qt::LeftButton);
  ASSERT_EQ(w.model().scenario().sim.integrator, IntegratorType::kDopri5);
  EXPECT_FALSE(box->isEnabled());
  EXPECT_TRUE(box->toolTip().contains(QStringLiteral("RK4")));
}

// The T_pm graph of the live run as the next frame draws it.
QCPGraph* drawn_torque(PlotView& live) {
  live.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  return static_cast<QCPGraph*>(live.plottable(0, kTorques, 0));
}

TEST(RecordEveryStep, TheLiveRunIsDrawnFromItsStoreAsABandAndZoomedInAsItsRawSamples) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  // 80 ms at every 1 µs step: 80 001 samples, past the 65 536 the live store keeps in memory.
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.08));
  QCheckBox* box = every_step_box(w);
  QTest::mouseClick(box, Qt::LeftButton, {}, box_point(*box));
  ASSERT_TRUE(box->isChecked());
  const auto samples =
      static_cast<std::size_t>(std::lround(0.08 / w.model().scenario().sim.dt)) + 1;
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_TRUE(test::wait_until(
      [&] { return w.model().worker().finished() && w.model().live_samples().size() == samples; },
      60000))
      << w.model().live_samples().size() << " of " << samples;
  const workbench::TraceStore& store = w.model().live_samples();
  EXPECT_TRUE(store.spilled());
  ASSERT_TRUE(store.raw_available()) << store.error();
  const std::vector<Sample> raw = store.read(0, store.size());
  ASSERT_EQ(raw.size(), samples);

  auto* live = test::find<PlotView>(w, "plot.live");
  QCPGraph* torque = drawn_torque(*live);
  const int width_px = live->axisRect(kTorques)->width();
  // Full view: at most a min and a max per pixel column, not 80 001 points.
  EXPECT_GT(torque->dataCount(), width_px / 2);
  EXPECT_LE(torque->dataCount(), 2 * width_px + 2);
  // The run's extremes are drawn (the envelope keeps floats).
  const auto [lo, hi] =
      std::minmax_element(raw.begin(), raw.end(), [](auto& a, auto& b) { return a.T_pm < b.T_pm; });
  double drawn_lo = torque->data()->constBegin()->value, drawn_hi = drawn_lo;
  for (auto it = torque->data()->constBegin(); it != torque->data()->constEnd(); ++it) {
    drawn_lo = std::min(drawn_lo, it->value);
    drawn_hi = std::max(drawn_hi, it->value);
  }
  EXPECT_EQ(drawn_lo, static_cast<double>(static_cast<float>(lo->T_pm)));
  EXPECT_EQ(drawn_hi, static_cast<double>(static_cast<float>(hi->T_pm)));

  // The wheel over the torque panel, until the view spans about a millisecond.
  QWidget* canvas = live->customPlot();
  const QPointF centre = QRectF(live->axisRect(kTorques)->rect()).center();
  QCPAxis* time = live->axisRect(kTorques)->axis(QCPAxis::atBottom);
  for (int turns = 0; time->range().size() > 1.5e-3 && turns < 100; ++turns) {
    QWheelEvent wheel(centre, canvas->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    QApplication::processEvents();
  }
  ASSERT_LE(time->range().size(), 1.5e-3);
  torque = drawn_torque(*live);
  const QCPRange range = time->range();
  // Every sample in view and one beyond each edge, exactly as recorded.
  const std::size_t first = store.lower_bound(range.lower) - 1;
  const std::size_t last = store.lower_bound(range.upper) + 1;
  ASSERT_EQ(torque->dataCount(), static_cast<int>(last - first));
  std::size_t i = first;
  for (auto it = torque->data()->constBegin(); it != torque->data()->constEnd(); ++it, ++i) {
    ASSERT_EQ(it->key, raw[i].t) << "point " << i - first;
    ASSERT_EQ(it->value, raw[i].T_pm) << "point " << i - first;
  }
}

}  // namespace
}  // namespace vsa::widgets
