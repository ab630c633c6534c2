// "Record every step" in the Simulation panel: a click sets the output step to the integration
// step through the edit path (the live run and every study variant record each 1 µs step), a
// second click brings the previous output step back; with the adaptive integrator it is off.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDockWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStyle>
#include <QStyleOptionButton>
#include <algorithm>

#include "test_support.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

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

}  // namespace
}  // namespace vsa::widgets
