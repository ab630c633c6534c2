// The control panels on their own: LMI band of X, stiffness preview, units and symbols.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "vsa/core/keys.hpp"
#include "vsa/core/lmi.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/panels/param_slider.hpp"
#include "vsa/widgets/panels/plant_panel.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"
#include "vsa/widgets/panels/sim_panel.hpp"
#include "vsa/widgets/panels/stiffness_panel.hpp"
#include "vsa/widgets/panels/stiffness_table_editor.hpp"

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

// Every key the registry gives a slider range is on a panel, as the slider named by its key.
TEST(KeySlider, EveryKeyWithASliderRangeIsOnAPanel) {
  ControllerPanel controller;
  ReferencePanel reference;
  SimPanel sim;
  StiffnessPanel stiffness;
  for (const ScenarioKey& k : scenario_keys()) {
    if (!k.has_slider()) continue;
    const QString name = QString::fromUtf8(k.path.data(), static_cast<qsizetype>(k.path.size()));
    int found = 0;
    for (QWidget* panel :
         std::initializer_list<QWidget*>{&controller, &reference, &sim, &stiffness}) {
      found += panel->findChildren<KeySlider*>(name).size();
    }
    EXPECT_EQ(found, 1) << k.path;
  }
}

// The slider of controller.kp1 names its key in its tooltip and in the edit, sets that key and
// nothing else, and is disabled while the law does not use it.
TEST(KeySlider, ASliderSetsItsKeyAndSaysWhichKey) {
  ControllerPanel panel;
  panel.setScenario(closed_loop());
  auto* kp1 = panel.findChild<KeySlider*>(QStringLiteral("controller.kp1"));
  ASSERT_NE(kp1, nullptr);
  EXPECT_TRUE(
      kp1->findChildren<QWidget*>().front()->toolTip().contains(QStringLiteral("controller.kp1")));
  QSignalSpy spy(&panel, &ControllerPanel::edited);
  kp1->setSliderPosition(ParamSlider::kSteps / 4);
  ASSERT_EQ(spy.count(), 1);
  const auto edit = spy.takeFirst().at(0).value<ScenarioEdit>();
  EXPECT_TRUE(edit.what.startsWith(QStringLiteral("controller.kp1 = "))) << edit.what.toStdString();
  Scenario s = closed_loop();
  edit.apply(s);
  EXPECT_DOUBLE_EQ(s.controller.kp1, kp1->value());
  s.controller.kp1 = closed_loop().controller.kp1;
  EXPECT_EQ(to_json(s), to_json(closed_loop()));  // nothing else changed
  EXPECT_TRUE(kp1->isEnabled());

  Scenario pd = closed_loop();
  pd.controller.type = ControllerType::kPd;
  panel.setScenario(pd);
  EXPECT_FALSE(kp1->isEnabled());
  EXPECT_TRUE(panel.findChild<KeySlider*>(QStringLiteral("controller.Kp"))->isEnabled());
}

TEST(KeySlider, TheSimulationSlidersRestartTheRun) {
  SimPanel panel;
  panel.setScenario(Scenario{});
  QSignalSpy spy(&panel, &SimPanel::edited);
  panel.findChild<KeySlider*>(QStringLiteral("sim.duration"))->setSliderPosition(10);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_TRUE(spy.takeFirst().at(0).value<ScenarioEdit>().restart);
}

TEST(PlantPanel, ARowSetsItsKeyAndANonNumberBecomesNaN) {
  PlantPanel panel;
  panel.setScenario(Scenario{});
  auto* table = panel.findChild<QTableWidget*>();
  ASSERT_NE(table, nullptr);
  int row = -1;
  for (int i = 0; i < table->rowCount(); ++i) {
    if (table->verticalHeaderItem(i)->text() == QStringLiteral("K_a")) row = i;
  }
  ASSERT_GE(row, 0);
  EXPECT_EQ(table->item(row, 1)->text(), QStringLiteral("N·m/rad"));
  EXPECT_TRUE(table->item(row, 0)->toolTip().contains(QStringLiteral("plant.K_a")));
  QSignalSpy spy(&panel, &PlantPanel::edited);
  table->item(row, 0)->setText(QStringLiteral("20000"));
  ASSERT_EQ(spy.count(), 1);
  ScenarioEdit edit = spy.takeFirst().at(0).value<ScenarioEdit>();
  EXPECT_EQ(edit.what, QStringLiteral("plant.K_a = 20000"));
  Scenario s;
  edit.apply(s);
  EXPECT_EQ(s.plant.K_a, 20000.0);
  table->item(row, 0)->setText(QStringLiteral("twenty"));
  ASSERT_EQ(spy.count(), 1);
  spy.takeFirst().at(0).value<ScenarioEdit>().apply(s);
  EXPECT_TRUE(std::isnan(s.plant.K_a));
}

TEST(StiffnessPanel, AK0EditKeepsTheRestOfTheProfile) {
  StiffnessPanel panel;
  Scenario s;
  s.stiffness = StiffnessProfile::sine(100.0, 50.0, 1.0, 0.3);
  panel.setScenario(s);
  QSignalSpy spy(&panel, &StiffnessPanel::edited);
  panel.K0()->setSliderPosition(ParamSlider::kSteps / 2);
  ASSERT_EQ(spy.count(), 1);
  spy.takeFirst().at(0).value<ScenarioEdit>().apply(s);
  EXPECT_DOUBLE_EQ(s.stiffness.K0(), panel.K0()->value());
  EXPECT_EQ(s.stiffness.mode(), StiffnessMode::kSine);
  EXPECT_EQ(s.stiffness.amplitude(), 50.0);
  EXPECT_EQ(s.stiffness.phase_rad(), 0.3);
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
