// The workbench window driven like a user: live tuning, invalid input, divergence, studies.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QAction>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolBar>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/param_slider.hpp"
#include "vsa/widgets/panels/plant_panel.hpp"
#include "vsa/widgets/panels/stiffness_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/table2_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

bool results_done(const MainWindow& w, double duration) {
  const auto& r = w.model().document().results();
  if (r.size() != w.model().document().study().variants.size()) return false;
  for (const workbench::RunResult& x : r) {
    if (!x.error.empty() || x.samples.empty() || std::abs(x.samples.back().t - duration) > 1e-9) {
      return false;
    }
  }
  return true;
}

TEST(MainWindow, StartsOnTheFigure7StudyOrTheClosedLoopDefault) {
  MainWindow w;
  w.model().open_default();
  ASSERT_FALSE(w.model().document().study().variants.empty());
  EXPECT_TRUE(w.model().scenario().closed_loop());
  EXPECT_GT(test::find<PlotView>(w, "plot.live")->panelCount(), 3u);
  if (std::filesystem::exists(resource_dir() / "studies" / "fig7_tracking_constant_k.json")) {
    EXPECT_TRUE(w.model().document().path().ends_with("fig7_tracking_constant_k.json"));
  }
  EXPECT_FALSE(w.model().worker().running());  // loaded and ready, not started
}

TEST(MainWindow, HasTheBenchModeTabDisconnectedAtStart) {
  MainWindow w;
  w.model().open_default();
  auto* bench = test::find<BenchPanel>(w);
  ASSERT_NE(bench, nullptr);
  EXPECT_EQ(test::find<QTabWidget>(w, "tabs.plots")->indexOf(bench), 3);
  EXPECT_FALSE(bench->connected());  // nothing opens a port until Connect
}

TEST(MainWindow, StiffnessSliderReachesTheRunningSimulation) {
  MainWindow w;
  w.model().open_default();
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().live_samples().size() > 20; }));
  ParamSlider* k0 = test::find<StiffnessPanel>(w)->K0();
  const double before = w.model().live_samples().back().K;
  k0->setSliderPosition(k0->sliderPosition() / 2);
  const double wanted = k0->value();
  ASSERT_NE(wanted, before);
  EXPECT_EQ(w.model().scenario().stiffness.K0(), wanted);
  ASSERT_TRUE(test::wait_until(
      [&] { return std::abs(w.model().live_samples().back().K - wanted) < 1e-9; }));
  // The same run continued (no restart): time went on from where it was.
  EXPECT_EQ(w.model().live_samples().front().t, 0.0);
  EXPECT_EQ(w.model().live_samples().front().K, before);
  EXPECT_TRUE(w.model().worker().running());
}

TEST(MainWindow, GainSliderChangesTheLiveScenarioAndEveryVariant) {
  MainWindow w;
  w.model().open_default();
  ParamSlider* eta = test::find<ControllerPanel>(w)->eta1();
  eta->setSliderPosition(ParamSlider::kSteps / 4);
  EXPECT_EQ(w.model().scenario().controller.eta1, eta->value());
  for (const Variant& v : w.model().document().study().variants)
    EXPECT_EQ(v.scenario.controller.eta1, eta->value());
}

TEST(MainWindow, InfeasibleObserverGainShowsAMessageAndKeepsTheGuiResponsive) {
  MainWindow w;
  w.model().open_default();
  const double X = w.model().scenario().controller.X;
  ParamSlider* slider = test::find<ControllerPanel>(w)->X();
  ASSERT_TRUE(slider->band().has_value());
  slider->setSliderPosition(ParamSlider::kSteps);  // X = 100, far above the LMI range
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("X"))) << test::status(w);
  EXPECT_EQ(w.model().scenario().controller.X, X);
  // The event loop keeps running: the panel shows the value in effect again, timers fire.
  ASSERT_TRUE(test::wait_until([&] { return slider->value() == X; }, 1000));
  const long long frames = test::find<PlotTabs>(w)->framesDrawn();
  test::trigger(w, "action.run");
  EXPECT_TRUE(
      test::wait_until([&] { return test::find<PlotTabs>(w)->framesDrawn() > frames + 3; }));
}

TEST(MainWindow, TextInThePlantTableShowsAMessage) {
  MainWindow w;
  w.model().open_default();
  const double J = w.model().scenario().plant.J;
  test::find<PlantPanel>(w)->table()->item(0, 0)->setText(QStringLiteral("heavy"));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("plant.J"))) << test::status(w);
  EXPECT_EQ(w.model().scenario().plant.J, J);
}

TEST(MainWindow, PlantResetRestoresTheValuesOfTheOpenStudy) {
  MainWindow w;
  w.model().open_default();
  const double J = w.model().scenario().plant.J;  // Figure 7 sets its own load inertia
  test::find<PlantPanel>(w)->table()->item(0, 0)->setText(QStringLiteral("0.05"));
  ASSERT_EQ(w.model().scenario().plant.J, 0.05);
  ASSERT_TRUE(
      test::applied(w.model(), {"friction", [](Scenario& s) { s.friction.enabled = false; }}));
  QTest::mouseClick(test::find<PlantPanel>(w)->resetButton(), Qt::LeftButton);
  EXPECT_EQ(w.model().scenario().plant.J, J);
  EXPECT_FALSE(
      w.model().scenario().friction.enabled);  // reset restores values, not the on/off choice
  EXPECT_EQ(test::find<PlantPanel>(w)->table()->item(0, 0)->text().toDouble(), J);
}

TEST(MainWindow, DivergenceShowsAMessageAndStopsTheRun) {
  MainWindow w;
  w.show();  // a hidden plot draws nothing (it draws the run once it is shown)
  w.model().open_default();
  // h = 1 ms is far too coarse for the stiff transmission (K_a/J_pm): the run diverges at once.
  ASSERT_TRUE(test::applied(w.model(), {"h",
                                        [](Scenario& s) {
                                          s.sim.dt = 1e-3;
                                          s.sim.output_dt = 1e-3;
                                        },
                                        true}));
  w.model().set_speed(0.0);
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] {
    return test::status_message(w).contains(QStringLiteral("diverged"));
  })) << test::status(w);
  EXPECT_TRUE(test::wait_until([&] { return !w.model().worker().running(); }));
  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_TRUE(test::wait_until([&] { return live->pointCount(0, 0, 0) > 0; }));  // drawn so far
  w.model().reset();
  EXPECT_TRUE(w.model().live_samples().empty());
  EXPECT_EQ(live->pointCount(0, 0, 0), 0);  // and the reset cleared it
}

TEST(MainWindow, EveryShippedStudyOpensAndRuns) {
  const auto dir = resource_dir() / "studies";
  int opened = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    MainWindow w;
    ASSERT_TRUE(w.model().open_study(entry.path())) << test::status(w);
    test::shorten(w.model(), 0.02);
    test::trigger(w, "action.run");
    EXPECT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 10000));
    EXPECT_TRUE(test::wait_until([&] { return results_done(w, 0.02); }, 20000));
    // The worker may finish before the plots' drain timer has taken the last samples.
    EXPECT_TRUE(test::wait_until(
        [&] {
          return !w.model().live_samples().empty() &&
                 std::abs(w.model().live_samples().back().t - 0.02) < 1e-9;
        },
        10000))
        << (w.model().live_samples().empty() ? -1.0 : w.model().live_samples().back().t);
    EXPECT_GT(test::find<PlotView>(w, "plot.study")->seriesCount(), 0);
    ++opened;
  }
  EXPECT_GE(opened, 4);
}

TEST(MainWindow, StudiesMenuOpensEachStudyInOneClick) {
  MainWindow w;
  w.model().open_default();
  const auto actions = test::find<QMenu>(w, "menu.studies")->actions();
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(resource_dir() / "studies")) {
    count += e.path().extension() == ".json" ? 1 : 0;
  }
  ASSERT_EQ(actions.size(), count);
  for (QAction* a : actions) {
    if (!a->text().startsWith(QStringLiteral("fig2"))) continue;
    a->trigger();
    EXPECT_TRUE(w.model().document().path().ends_with("fig2_friction_constant_k.json"));
    EXPECT_EQ(w.model().document().study().variants.size(), 2u);
  }
}

TEST(MainWindow, ParameterChangeReRunsTheStudyAndKeepsTheGhost) {
  MainWindow w;
  ASSERT_TRUE(w.model().open_study((resource_dir() / "studies" / "fig2_friction_constant_k.json")));
  test::shorten(w.model(), 0.02, test::LiveSpeed::kKept);
  ASSERT_TRUE(test::wait_until([&] { return results_done(w, 0.02); }, 20000));
  const double theta_before = w.model().document().results().front().samples.back().theta;
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  test::find<StiffnessPanel>(w)->K0()->setValue(30.0);
  ASSERT_TRUE(test::applied(
      w.model(), {"K0", [](Scenario& s) { s.stiffness = StiffnessProfile::constant(30.0); }}));
  ASSERT_TRUE(spy.wait(10000));
  ASSERT_EQ(w.model().document().ghost().size(), 2u);
  EXPECT_EQ(w.model().document().ghost().front().samples.back().theta, theta_before);
  EXPECT_NE(w.model().document().results().front().samples.back().theta, theta_before);
  EXPECT_EQ(w.model().document().results().front().samples.back().K, 30.0);
}

// Reads a cell of the Table 2 view (rows: t_r, e_ss, σ, each paper then model; one column per
// condition).
double table2_cell(const MainWindow& w, int row, int column) {
  bool ok = false;
  const double v = test::find<Table2View>(w)->table()->item(row, column)->text().toDouble(&ok);
  return ok ? v : std::nan("");
}

TEST(MainWindow, Table2ViewMeasuresTheTable2StudyBesideThePaper) {
  MainWindow w;
  w.model().open_default();  // Figure 7: not the Table 2 study
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  ASSERT_TRUE(spy.wait(30000));
  EXPECT_FALSE(test::find<Table2View>(w)->measured());
  EXPECT_TRUE(test::find<Table2View>(w)->table()->item(1, 0)->text().isEmpty());
  EXPECT_EQ(test::find<Table2View>(w)->table()->item(0, 0)->text(),
            QStringLiteral("4.15"));  // the paper

  auto* open = test::find<Table2View>(w)->findChild<QPushButton*>();
  ASSERT_NE(open, nullptr);
  open->click();  // opens the Table 2 study, which runs
  EXPECT_EQ(w.model().document().study().name, kTable2StudyName);
  ASSERT_TRUE(test::wait_until([&] { return test::find<Table2View>(w)->measured(); }, 30000));
  // Measured 2026-12-16: t_r 3.15 ms in all four conditions; e_ss 5.3e-5, 1.2e-3, 5.2e-5,
  // 1.2e-3; σ 6.5e-5, 0, 6.9e-5, 0. The bounds are about 3× of that (a regression, not only a
  // divergence, fails). The paper's claim holds as a statement: the model settles faster and
  // closer than its Table 2 (docs/model.md §7 reports the disagreement in its numbers).
  const double e_ss_bound[] = {1.6e-4, 3.6e-3, 1.6e-4, 3.6e-3};
  for (int c = 0; c < 4; ++c) {
    EXPECT_GT(table2_cell(w, 1, c), 1.05) << "condition " << c;
    EXPECT_LT(table2_cell(w, 1, c), 9.5) << "condition " << c;
    EXPECT_LT(std::abs(table2_cell(w, 3, c)), e_ss_bound[c]) << "condition " << c;
    EXPECT_LT(table2_cell(w, 5, c), 2e-4) << "condition " << c;
    EXPECT_LT(table2_cell(w, 1, c), table2_cell(w, 0, c)) << "condition " << c;
    EXPECT_LT(std::abs(table2_cell(w, 3, c)), table2_cell(w, 2, c)) << "condition " << c;
    EXPECT_LT(table2_cell(w, 5, c), table2_cell(w, 4, c)) << "condition " << c;
  }
  // Another study empties the model's columns again.
  w.model().open_default();
  ASSERT_TRUE(test::wait_until([&] { return !test::find<Table2View>(w)->measured(); }, 30000));
}

// At full speed the live plot keeps drawing the run as it streams: frames go on being drawn and
// each holds the samples drained so far. How late the GUI thread serves its events meanwhile is
// a benchmark (BM_EventLoopLatencySimulationAtFullSpeed, issue 4's < 50 ms), not a test.
TEST(MainWindow, AtFullSpeedTheLivePlotKeepsDrawingTheRun) {
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  w.model().open_default();  // Figure 7: 10 000 samples/s of dense, chattering traces
  w.model().set_speed(0.0);
  test::trigger(w, "action.run");
  auto* tabs = test::find<PlotTabs>(w);
  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_TRUE(test::wait_until([&] { return tabs->framesDrawn() > 0; }));
  const long long frames = tabs->framesDrawn();
  ASSERT_TRUE(test::wait_until([&] { return tabs->framesDrawn() >= frames + 5; }, 20000));
  EXPECT_TRUE(w.model().worker().running() || w.model().worker().finished());
  // The next frame holds the run drained so far: it reaches the newest sample (within a pixel
  // column) and the extremes of θ are drawn. Up to 4 samples a pixel column the plot draws the
  // store's raw samples, beyond that each column's min and max from its envelope, which keeps
  // floats (a loaded machine has drained fewer samples by now: the repeat of 2026-12-25 saw both).
  live->customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  const workbench::TraceStore& run = w.model().live_samples();
  ASSERT_GT(run.size(), 100u);
  const auto* theta = static_cast<const QCPGraph*>(live->plottable(0, 0, 0));
  ASSERT_GT(theta->dataCount(), 0);
  const QCPRange shown = live->axisRect(0)->axis(QCPAxis::atBottom)->range();
  const double column_s = shown.size() / live->axisRect(0)->width();
  EXPECT_NEAR((theta->data()->constEnd() - 1)->key, run.back().t, column_s);
  const std::vector<Sample> raw = run.read(0, run.size());
  double lo = raw.front().theta, hi = lo, drawn_lo = theta->data()->constBegin()->value,
         drawn_hi = drawn_lo;
  for (const Sample& x : raw) {
    lo = std::min(lo, x.theta);
    hi = std::max(hi, x.theta);
  }
  for (auto it = theta->data()->constBegin(); it != theta->data()->constEnd(); ++it) {
    drawn_lo = std::min(drawn_lo, it->value);
    drawn_hi = std::max(drawn_hi, it->value);
  }
  const bool raw_drawn = theta->dataCount() == static_cast<int>(run.size());
  EXPECT_EQ(drawn_lo, raw_drawn ? lo : static_cast<double>(static_cast<float>(lo))) << raw_drawn;
  EXPECT_EQ(drawn_hi, raw_drawn ? hi : static_cast<double>(static_cast<float>(hi))) << raw_drawn;
}

TEST(MainWindow, RunActionSaysPauseResumeAndRunAgainWhenFinished) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  test::shorten(w.model(), 0.02, test::LiveSpeed::kKept);
  EXPECT_EQ(test::find<QAction>(w, "action.run")->text(), QStringLiteral("Run"));
  // Whatever the Run button says, no button of the toolbar moves (nor does it).
  auto* bar = test::find<QToolBar>(w, "toolbar.run");
  std::vector<QWidget*> buttons;
  for (const char* name : {"action.run", "action.reset", "action.step", "action.pin"})
    buttons.push_back(bar->widgetForAction(test::find<QAction>(w, name)));
  std::vector<QRect> places;
  for (QWidget* b : buttons) places.push_back(b->geometry());
  const auto expect_in_place = [&](const char* when) {
    QCoreApplication::processEvents();  // the relayout a new text asks for
    for (std::size_t i = 0; i < buttons.size(); ++i)
      EXPECT_EQ(buttons[i]->geometry(), places[i]) << when << ": " << i;
  };
  w.model().set_speed(0.01);
  test::trigger(w, "action.run");
  EXPECT_EQ(test::find<QAction>(w, "action.run")->text(), QStringLiteral("Pause"));
  expect_in_place("Pause");
  ASSERT_TRUE(test::wait_until([&] { return w.model().live_samples().size() > 2; }));
  test::trigger(w, "action.run");
  EXPECT_EQ(test::find<QAction>(w, "action.run")->text(), QStringLiteral("Resume"));
  expect_in_place("Resume");
  w.model().set_speed(0.0);
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }));
  EXPECT_TRUE(test::wait_until(
      [&] { return test::find<QAction>(w, "action.run")->text() == QStringLiteral("Run"); }));
  expect_in_place("Run");
  w.model().set_speed(0.01);       // slow enough that the new run is still going when checked
  test::trigger(w, "action.run");  // a finished run starts again from t = 0
  EXPECT_TRUE(w.model().worker().running());
  EXPECT_LE(w.model().live_samples().size(), 1u);
}

TEST(MainWindow, PinnedRunStaysAsReferenceAcrossAReset) {
  MainWindow w;
  w.model().open_default();
  test::shorten(w.model(), 0.01);
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until(
      [&] { return w.model().worker().finished() && !w.model().live_samples().empty(); }));
  test::wait_until([&] { return w.model().live_samples().back().t >= 0.01 - 1e-12; });
  w.model().pin_reference();
  EXPECT_TRUE(w.model().document().reference().has_value());
  w.model().reset();
  EXPECT_EQ(test::find<PlotView>(w, "plot.live")->seriesCount(),
            2);  // the live run and the reference
  EXPECT_GT(test::find<PlotView>(w, "plot.live")->pointCount(1, 0, 0), 5);
}

}  // namespace
}  // namespace vsa::widgets
