// The control panels on their own: LMI band of X, stiffness preview, units and symbols.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>

#include "vsa/core/lmi.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/param_slider.hpp"
#include "vsa/widgets/stiffness_panel.hpp"
#include "vsa/widgets/stiffness_table_editor.hpp"

namespace vsa::widgets {
namespace {

Scenario closed_loop() {
  Scenario s;
  s.controller.type = ControllerType::kDobSmc;
  return s;
}

TEST(ControllerPanel, DrawsTheLmiFeasibleRangeOfXForXiAndOmega) {
  ControllerPanel panel;
  panel.setScenario(closed_loop());
  const LmiRange r = lmi_feasible_range(0.5, 0.1);
  ASSERT_TRUE(panel.X()->band().has_value());
  EXPECT_DOUBLE_EQ(panel.X()->band()->first, r.lo);
  EXPECT_DOUBLE_EQ(panel.X()->band()->second, r.hi);

  Scenario s = closed_loop();
  s.controller.xi = 0.2;
  panel.setScenario(s);
  EXPECT_DOUBLE_EQ(panel.X()->band()->second, std::min(lmi_feasible_range(0.2, 0.1).hi, 100.0));
}

TEST(ControllerPanel, SlidersCarryUnitsAndThePaperSymbolInTheirTooltips) {
  ControllerPanel panel;
  EXPECT_EQ(panel.kp2()->spec().unit, QStringLiteral("N·m·s/rad"));
  const QList<QWidget*> children = panel.kp2()->findChildren<QWidget*>();
  ASSERT_FALSE(children.isEmpty());
  EXPECT_TRUE(children.front()->toolTip().contains(QStringLiteral("k_p2")));
  EXPECT_TRUE(children.front()->toolTip().contains(QStringLiteral("Eq. 24")));
}

TEST(ControllerPanel, ASliderMoveEmitsAnEditOfThatGainOnly) {
  ControllerPanel panel;
  panel.setScenario(closed_loop());
  QSignalSpy spy(&panel, &ControllerPanel::edited);
  panel.kp2()->setSliderPosition(ParamSlider::kSteps / 2);
  ASSERT_EQ(spy.count(), 1);
  const auto edit = spy.takeFirst().at(0).value<ScenarioEdit>();
  Scenario s = closed_loop();
  edit.apply(s);
  EXPECT_DOUBLE_EQ(s.controller.kp2, panel.kp2()->value());
  EXPECT_EQ(s.controller.kp1, closed_loop().controller.kp1);
  EXPECT_FALSE(edit.restart);
}

TEST(StiffnessPanel, SineModePreviewsK0PlusMinusTheAmplitude) {
  StiffnessPanel panel;
  Scenario s;
  s.stiffness = StiffnessProfile::sine(100.0, 50.0, 1.0, 0.0);
  panel.setScenario(s);
  QCPGraph* g = panel.preview()->graph(0);
  ASSERT_GT(g->dataCount(), 100);
  bool found = false;
  const QCPRange r = g->getValueRange(found);
  ASSERT_TRUE(found);
  EXPECT_NEAR(r.lower, 50.0, 0.5);
  EXPECT_NEAR(r.upper, 150.0, 0.5);
  EXPECT_TRUE(panel.amplitude()->isEnabled());

  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  panel.mode()->setCurrentIndex(panel.mode()->findData(static_cast<int>(StiffnessMode::kConstant)));
  emit panel.mode()->activated(panel.mode()->currentIndex());
  ASSERT_EQ(spy.count(), 1);
  Scenario t;
  spy.takeFirst().at(0).value<ScenarioEdit>().apply(t);
  EXPECT_EQ(t.stiffness.mode(), StiffnessMode::kConstant);
  EXPECT_EQ(t.stiffness.K0(), 100.0);
  EXPECT_FALSE(panel.amplitude()->isEnabled());
}

// The stiffness a received edit gives a default scenario.
StiffnessProfile applied(QSignalSpy& spy) {
  Scenario t;
  spy.takeLast().at(0).value<ScenarioEdit>().apply(t);
  return t.stiffness;
}

void choose_table(StiffnessPanel& panel) {
  panel.mode()->setCurrentIndex(panel.mode()->findData(static_cast<int>(StiffnessMode::kTable)));
  emit panel.mode()->activated(panel.mode()->currentIndex());
}

TEST(StiffnessPanel, TableModeWithoutATableStartsFromTheProfileInUse) {
  StiffnessPanel panel;
  Scenario s;
  s.sim.duration = 2.0;
  s.stiffness = StiffnessProfile::sine(100.0, 50.0, 0.5, 0.0);
  panel.setScenario(s);
  EXPECT_TRUE(panel.tableEditor()->isHidden());
  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  choose_table(panel);
  ASSERT_EQ(spy.count(), 1);
  const StiffnessProfile k = applied(spy);
  ASSERT_EQ(k.mode(), StiffnessMode::kTable);
  EXPECT_TRUE(k.table_data().over_time);
  EXPECT_EQ(k.table_data().x.front(), 0.0);
  EXPECT_EQ(k.table_data().x.back(), 2.0);
  for (std::size_t i = 0; i < k.table_data().x.size(); ++i) {
    const double t = k.table_data().x[i];
    EXPECT_NEAR(k.table_data().K[i], s.stiffness.stiffness(t, 0.0, 0.0), 1e-9) << "t = " << t;
  }
  EXPECT_FALSE(panel.tableEditor()->isHidden());
  EXPECT_EQ(panel.tableEditor()->grid()->rowCount(), 9);
}

TEST(StiffnessPanel, AnEditedPointReachesTheScenarioAndTheAngleChoiceToo) {
  StiffnessPanel panel;
  panel.setScenario(Scenario{});  // constant K = 100
  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  choose_table(panel);
  QTableWidget* grid = panel.tableEditor()->grid();
  grid->item(4, 1)->setText(QStringLiteral("250"));
  const StiffnessProfile k = applied(spy);
  EXPECT_EQ(k.table_data().K[4], 250.0);
  EXPECT_EQ(k.table_data().K[3], 100.0);
  EXPECT_GT(k.stiffness(k.table_data().x[4], 0.0, 0.0), 249.0);

  QComboBox* over = panel.tableEditor()->over();
  over->setCurrentIndex(over->findData(false));
  emit over->activated(over->currentIndex());
  const StiffnessProfile by_angle = applied(spy);
  EXPECT_FALSE(by_angle.table_data().over_time);
  EXPECT_TRUE(by_angle.angle_dependent());
}

TEST(StiffnessPanel, PointsAreAddedAfterTheLastAndRemoved) {
  StiffnessPanel panel;
  panel.setScenario(Scenario{});  // 4 s: points every 0.5 s
  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  choose_table(panel);
  auto* add = panel.tableEditor()->findChild<QPushButton*>(QStringLiteral("add_point"));
  auto* remove = panel.tableEditor()->findChild<QPushButton*>(QStringLiteral("remove_point"));
  ASSERT_NE(add, nullptr);
  ASSERT_NE(remove, nullptr);
  add->click();
  StiffnessProfile k = applied(spy);
  ASSERT_EQ(k.table_data().x.size(), 10u);
  EXPECT_DOUBLE_EQ(k.table_data().x.back(), 4.5);
  EXPECT_EQ(k.table_data().K.back(), 100.0);
  panel.tableEditor()->grid()->setCurrentCell(0, 0);
  remove->click();
  k = applied(spy);
  ASSERT_EQ(k.table_data().x.size(), 9u);
  EXPECT_DOUBLE_EQ(k.table_data().x.front(), 0.5);
}

TEST(StiffnessPanel, AnInvalidTableIsNamedAndNotApplied) {
  StiffnessPanel panel;
  panel.setScenario(Scenario{});
  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  choose_table(panel);
  const int before = spy.count();
  QTableWidget* grid = panel.tableEditor()->grid();
  grid->item(2, 0)->setText(QStringLiteral("0"));  // x no longer increasing
  EXPECT_EQ(spy.count(), before);
  EXPECT_TRUE(panel.tableEditor()->problem().contains(QStringLiteral("increasing")));
  grid->item(2, 0)->setText(QStringLiteral("1.0"));
  ASSERT_EQ(spy.count(), before + 1);  // fixed: applied again
  EXPECT_TRUE(panel.tableEditor()->problem().isEmpty());
  grid->item(3, 1)->setText(QStringLiteral("-5"));
  EXPECT_EQ(spy.count(), before + 1);
  EXPECT_TRUE(panel.tableEditor()->problem().contains(QStringLiteral("negative")));
  grid->item(3, 1)->setText(QStringLiteral("abc"));
  EXPECT_EQ(spy.count(), before + 1);
  EXPECT_TRUE(panel.tableEditor()->problem().contains(QStringLiteral("Row 4")));
}

TEST(StiffnessPanel, AScenarioTableIsShownForEditing) {
  StiffnessPanel panel;
  Scenario s;
  StiffnessTable t;
  t.over_time = false;
  t.x = {-0.5, 0.0, 0.5};
  t.K = {20.0, 80.0, 20.0};
  s.stiffness = StiffnessProfile::table(t, StiffnessDrive::kLoadAngle);
  panel.setScenario(s);
  EXPECT_FALSE(panel.tableEditor()->isHidden());
  QTableWidget* grid = panel.tableEditor()->grid();
  ASSERT_EQ(grid->rowCount(), 3);
  EXPECT_EQ(grid->item(1, 1)->text(), QStringLiteral("80"));
  EXPECT_EQ(panel.tableEditor()->over()->currentData().toBool(), false);
}

}  // namespace
}  // namespace vsa::widgets
