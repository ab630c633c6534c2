// The workbench window driven like a user: live tuning, invalid input, divergence, studies.
#include <gtest/gtest.h>

#include <QAction>
#include <QElapsedTimer>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <cmath>
#include <iostream>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/main_window.hpp"
#include "vsa/widgets/param_slider.hpp"
#include "vsa/widgets/plant_panel.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/stiffness_panel.hpp"
#include "vsa/widgets/table2_view.hpp"

namespace vsa::widgets {
namespace {

// Shortens the live run and every study variant through the same path a panel uses.
void shorten(MainWindow& w, double duration) {
  ASSERT_TRUE(w.applyEdit(
      {QStringLiteral("duration"), [duration](Scenario& s) { s.sim.duration = duration; }, true}));
}

bool results_done(const MainWindow& w, double duration) {
  const auto& r = w.studyResults();
  if (r.size() != w.study().variants.size()) return false;
  for (const RunResult& x : r) {
    if (!x.error.isEmpty() || x.samples.empty() || std::abs(x.samples.back().t - duration) > 1e-9) {
      return false;
    }
  }
  return true;
}

TEST(MainWindow, StartsOnTheFigure7StudyOrTheClosedLoopDefault) {
  MainWindow w;
  w.openDefault();
  ASSERT_FALSE(w.study().variants.empty());
  EXPECT_TRUE(w.scenario().closed_loop());
  EXPECT_GT(w.livePlot()->panelCount(), 3u);
  if (std::filesystem::exists(resource_dir() / "studies" / "fig7_tracking_constant_k.json")) {
    EXPECT_TRUE(w.studyPath().endsWith(QStringLiteral("fig7_tracking_constant_k.json")));
  }
  EXPECT_FALSE(w.running());  // loaded and ready, not started
}

TEST(MainWindow, HasTheBenchModeTabDisconnectedAtStart) {
  MainWindow w;
  w.openDefault();
  ASSERT_NE(w.benchPanel(), nullptr);
  EXPECT_EQ(w.tabs()->indexOf(w.benchPanel()), 3);
  EXPECT_FALSE(w.benchPanel()->connected());  // nothing opens a port until Connect
}

TEST(MainWindow, StiffnessSliderReachesTheRunningSimulation) {
  MainWindow w;
  w.openDefault();
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.liveSamples().size() > 20; }));
  ParamSlider* k0 = w.stiffnessPanel()->K0();
  const double before = w.liveSamples().back().K;
  k0->setSliderPosition(k0->sliderPosition() / 2);
  const double wanted = k0->value();
  ASSERT_NE(wanted, before);
  EXPECT_EQ(w.scenario().stiffness.K0(), wanted);
  ASSERT_TRUE(test::wait_until([&] { return std::abs(w.liveSamples().back().K - wanted) < 1e-9; }));
  // The same run continued (no restart): time went on from where it was.
  EXPECT_EQ(w.liveSamples().front().t, 0.0);
  EXPECT_EQ(w.liveSamples().front().K, before);
  EXPECT_TRUE(w.running());
}

TEST(MainWindow, GainSliderChangesTheLiveScenarioAndEveryVariant) {
  MainWindow w;
  w.openDefault();
  ParamSlider* eta = w.controllerPanel()->eta1();
  eta->setSliderPosition(ParamSlider::kSteps / 4);
  EXPECT_EQ(w.scenario().controller.eta1, eta->value());
  for (const Variant& v : w.study().variants) EXPECT_EQ(v.scenario.controller.eta1, eta->value());
}

TEST(MainWindow, InfeasibleObserverGainShowsAMessageAndKeepsTheGuiResponsive) {
  MainWindow w;
  w.openDefault();
  const double X = w.scenario().controller.X;
  ParamSlider* slider = w.controllerPanel()->X();
  ASSERT_TRUE(slider->band().has_value());
  slider->setSliderPosition(ParamSlider::kSteps);  // X = 100, far above the LMI range
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("X"))) << w.lastMessage().toStdString();
  EXPECT_EQ(w.scenario().controller.X, X);
  // The event loop keeps running: the panel shows the value in effect again, timers fire.
  ASSERT_TRUE(test::wait_until([&] { return slider->value() == X; }, 1000));
  const long long frames = w.framesDrawn();
  w.runPause();
  EXPECT_TRUE(test::wait_until([&] { return w.framesDrawn() > frames + 3; }));
}

TEST(MainWindow, TextInThePlantTableShowsAMessage) {
  MainWindow w;
  w.openDefault();
  const double J = w.scenario().plant.J;
  w.plantPanel()->table()->item(0, 0)->setText(QStringLiteral("heavy"));
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("plant.J"))) << w.lastMessage().toStdString();
  EXPECT_EQ(w.scenario().plant.J, J);
}

TEST(MainWindow, PlantResetRestoresTheValuesOfTheOpenStudy) {
  MainWindow w;
  w.openDefault();
  const double J = w.scenario().plant.J;  // Figure 7 sets its own load inertia
  w.plantPanel()->table()->item(0, 0)->setText(QStringLiteral("0.05"));
  ASSERT_EQ(w.scenario().plant.J, 0.05);
  ASSERT_TRUE(
      w.applyEdit({QStringLiteral("friction"), [](Scenario& s) { s.friction.enabled = false; }}));
  QTest::mouseClick(w.plantPanel()->resetButton(), Qt::LeftButton);
  EXPECT_EQ(w.scenario().plant.J, J);
  EXPECT_FALSE(w.scenario().friction.enabled);  // reset restores values, not the on/off choice
  EXPECT_EQ(w.plantPanel()->table()->item(0, 0)->text().toDouble(), J);
}

TEST(MainWindow, DivergenceShowsAMessageAndStopsTheRun) {
  MainWindow w;
  w.openDefault();
  // h = 1 ms is far too coarse for the stiff transmission (K_a/J_pm): the run diverges at once.
  ASSERT_TRUE(w.applyEdit({QStringLiteral("h"),
                           [](Scenario& s) {
                             s.sim.dt = 1e-3;
                             s.sim.output_dt = 1e-3;
                           },
                           true}));
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] {
    return w.lastMessage().contains(QStringLiteral("diverged"));
  })) << w.lastMessage().toStdString();
  EXPECT_TRUE(test::wait_until([&] { return !w.running(); }));
  const long long frames = w.framesDrawn();
  w.resetRun();
  EXPECT_TRUE(w.liveSamples().empty());
  EXPECT_GE(w.framesDrawn(), frames);
}

TEST(MainWindow, EveryShippedStudyOpensAndRuns) {
  const auto dir = resource_dir() / "studies";
  int opened = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    MainWindow w;
    ASSERT_TRUE(w.openStudy(QString::fromStdString(entry.path().string())))
        << w.lastMessage().toStdString();
    shorten(w, 0.02);
    w.setSpeed(0.0);
    w.runPause();
    EXPECT_TRUE(test::wait_until([&] { return w.worker().finished(); }, 10000));
    EXPECT_TRUE(test::wait_until([&] { return results_done(w, 0.02); }, 20000));
    // The worker may finish before the plots' drain timer has taken the last samples.
    EXPECT_TRUE(test::wait_until(
        [&] {
          return !w.liveSamples().empty() && std::abs(w.liveSamples().back().t - 0.02) < 1e-9;
        },
        10000))
        << (w.liveSamples().empty() ? -1.0 : w.liveSamples().back().t);
    EXPECT_GT(w.studyPlot()->seriesCount(), 0);
    ++opened;
  }
  EXPECT_GE(opened, 4);
}

TEST(MainWindow, StudiesMenuOpensEachStudyInOneClick) {
  MainWindow w;
  w.openDefault();
  const auto actions = w.studiesMenu()->actions();
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(resource_dir() / "studies")) {
    count += e.path().extension() == ".json" ? 1 : 0;
  }
  ASSERT_EQ(actions.size(), count);
  for (QAction* a : actions) {
    if (!a->text().startsWith(QStringLiteral("fig2"))) continue;
    a->trigger();
    EXPECT_TRUE(w.studyPath().endsWith(QStringLiteral("fig2_friction_constant_k.json")));
    EXPECT_EQ(w.study().variants.size(), 2u);
  }
}

TEST(MainWindow, ParameterChangeReRunsTheStudyAndKeepsTheGhost) {
  MainWindow w;
  ASSERT_TRUE(w.openStudy(QString::fromStdString(
      (resource_dir() / "studies" / "fig2_friction_constant_k.json").string())));
  shorten(w, 0.02);
  ASSERT_TRUE(test::wait_until([&] { return results_done(w, 0.02); }, 20000));
  const double theta_before = w.studyResults().front().samples.back().theta;
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  w.stiffnessPanel()->K0()->setValue(30.0);
  ASSERT_TRUE(w.applyEdit(
      {QStringLiteral("K0"), [](Scenario& s) { s.stiffness = StiffnessProfile::constant(30.0); }}));
  ASSERT_TRUE(spy.wait(10000));
  ASSERT_EQ(w.ghostResults().size(), 2u);
  EXPECT_EQ(w.ghostResults().front().samples.back().theta, theta_before);
  EXPECT_NE(w.studyResults().front().samples.back().theta, theta_before);
  EXPECT_EQ(w.studyResults().front().samples.back().K, 30.0);
}

// Reads a cell of the Table 2 view (rows: t_r, e_ss, σ, each paper then model; one column per
// condition).
double table2_cell(const MainWindow& w, int row, int column) {
  bool ok = false;
  const double v = w.table2View()->table()->item(row, column)->text().toDouble(&ok);
  return ok ? v : std::nan("");
}

TEST(MainWindow, Table2ViewMeasuresTheTable2StudyBesideThePaper) {
  MainWindow w;
  w.openDefault();  // Figure 7: not the Table 2 study
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  ASSERT_TRUE(spy.wait(30000));
  EXPECT_FALSE(w.table2View()->measured());
  EXPECT_TRUE(w.table2View()->table()->item(1, 0)->text().isEmpty());
  EXPECT_EQ(w.table2View()->table()->item(0, 0)->text(), QStringLiteral("4.15"));  // the paper

  auto* open = w.table2View()->findChild<QPushButton*>();
  ASSERT_NE(open, nullptr);
  open->click();  // opens the Table 2 study, which runs
  EXPECT_EQ(w.study().name, kTable2StudyName);
  ASSERT_TRUE(test::wait_until([&] { return w.table2View()->measured(); }, 30000));
  for (int c = 0; c < 4; ++c) {
    // As docs/model.md §7 reports: the 0.2 rad step settles in ≈ 3 ms, well inside 1 %.
    EXPECT_GT(table2_cell(w, 1, c), 1.0) << "condition " << c;
    EXPECT_LT(table2_cell(w, 1, c), 10.0) << "condition " << c;
    EXPECT_LT(std::abs(table2_cell(w, 3, c)), 1.0) << "condition " << c;
    EXPECT_LT(table2_cell(w, 5, c), 1.6) << "condition " << c;
  }
  // Another study empties the model's columns again.
  w.openDefault();
  ASSERT_TRUE(test::wait_until([&] { return !w.table2View()->measured(); }, 30000));
}

TEST(MainWindow, EventLoopStaysResponsiveWithTheSimulationAtFullSpeed) {
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  w.openDefault();  // Figure 7: 10 000 samples/s of dense, chattering traces
  w.setSpeed(0.0);
  w.runPause();
  QTest::qWait(200);  // past the first layout and paint of the window
  const qint64 worst = test::worst_event_loop_gap_ms(1500, 10);
  EXPECT_GT(w.liveSamples().size(), 1000u);
  EXPECT_GT(w.framesDrawn(), 5);
  // Issue 4 asks for < 50 ms: measured by BM_EventLoopLatencySimulationAtFullSpeed. The bound
  // here only catches a GUI thread that waits for the simulation, robustly on a loaded machine.
  EXPECT_LT(worst, 1000) << "worst event-loop gap " << worst << " ms";
  std::cout << "worst event-loop gap " << worst << " ms, " << w.framesDrawn() << " frames, "
            << w.liveSamples().size() << " samples in 1.5 s\n";
}

TEST(MainWindow, RunActionSaysPauseResumeAndRunAgainWhenFinished) {
  MainWindow w;
  w.openDefault();
  shorten(w, 0.02);
  EXPECT_EQ(w.runAction()->text(), QStringLiteral("Run"));
  w.setSpeed(0.01);
  w.runPause();
  EXPECT_EQ(w.runAction()->text(), QStringLiteral("Pause"));
  ASSERT_TRUE(test::wait_until([&] { return w.liveSamples().size() > 2; }));
  w.runPause();
  EXPECT_EQ(w.runAction()->text(), QStringLiteral("Resume"));
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.worker().finished(); }));
  EXPECT_TRUE(test::wait_until([&] { return w.runAction()->text() == QStringLiteral("Run"); }));
  w.setSpeed(0.01);  // slow enough that the new run is still going when checked
  w.runPause();      // a finished run starts again from t = 0
  EXPECT_TRUE(w.running());
  EXPECT_LE(w.liveSamples().size(), 1u);
}

TEST(MainWindow, PinnedRunStaysAsReferenceAcrossAReset) {
  MainWindow w;
  w.openDefault();
  shorten(w, 0.01);
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.worker().finished() && !w.liveSamples().empty(); }));
  test::wait_until([&] { return w.liveSamples().back().t >= 0.01 - 1e-12; });
  w.pinReference();
  EXPECT_TRUE(w.hasReference());
  w.resetRun();
  EXPECT_EQ(w.livePlot()->seriesCount(), 2);  // the live run and the reference
  EXPECT_GT(w.livePlot()->pointCount(1, 0, 0), 5);
}

}  // namespace
}  // namespace vsa::widgets
