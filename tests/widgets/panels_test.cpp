// The control panels on their own: LMI band of X, stiffness preview, units and symbols.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QSignalSpy>

#include "vsa/core/lmi.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/param_slider.hpp"
#include "vsa/widgets/stiffness_panel.hpp"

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

}  // namespace
}  // namespace vsa::widgets
