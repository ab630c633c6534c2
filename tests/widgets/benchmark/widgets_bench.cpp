// Benchmarks of the workbench (issue 4, "Performance"): live redraw of 8 traces × 20 000 points,
// slider to a redrawn whole study in the fast setting, slider to a redrawn Frequency tab, the
// event loop's lateness with the simulation at full speed and with bench mode armed, start-up to
// the first frame.
// Run: QT_QPA_PLATFORM=offscreen build/tests/widgets/vsa_widgets_bench
#include <benchmark/benchmark.h>

#include <qcustomplot.h>
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/panels/sim_panel.hpp"
#include "vsa/widgets/plots/measure_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

// A chattering-like signal: the worst case for the line renderer.
std::vector<Sample> dense_run(int n) {
  std::vector<Sample> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i * 2e-4;
    Sample& x = s[static_cast<std::size_t>(i)];
    x.t = t;
    x.theta = std::sin(6.283 * t);
    x.theta_pm = x.theta + 0.01 * std::sin(1e4 * t);
    x.theta_d = std::sin(6.283 * t - 0.01);
    x.omega = std::cos(6.283 * t);
    x.T_pm = 0.5 * ((i % 2) != 0 ? 1.0 : -1.0) + std::sin(6.283 * t);
    x.T_a = std::sin(6.283 * t);
    x.e1 = 1e-3 * std::sin(50.0 * t);
    x.s1 = (i % 3) - 1.0;
  }
  return s;
}

void BM_LiveRedraw8Traces20000Points(benchmark::State& state) {
  PlotView view;
  view.resize(1100, 800);
  view.show();
  view.setPanels({PlotSpec{"Angles", {"theta", "theta_pm", "theta_d"}, "t"},
                  PlotSpec{"Torques", {"T_pm", "T_a"}, "t"}, PlotSpec{"Velocity", {"omega"}, "t"},
                  PlotSpec{"Errors", {"e1", "s1"}, "t"}});
  view.addSeries(QString(), SeriesRole::kRun);
  view.setSeriesData(0, dense_run(20000));
  view.setTimeRange(0.0, 4.0);
  for (auto _ : state) {
    view.redraw();  // autoscale on: fits the values like the live view does every frame
    view.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LiveRedraw8Traces20000Points)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 16: the same plot with Measure open (cursors A and B, the table, the spectrum of T_pm
// between them), the plot and the spectrum redrawn every frame. Argument 0: only that; 1: a
// cursor dragged a pixel column per frame, so that the 8 traces' statistics and the spectrum are
// measured again every frame too (the worst case). Target: ≥ 60 frames/s.
void BM_RedrawWithCursorsAndSpectrum(benchmark::State& state) {
  PlotView view;
  view.resize(1100, 800);
  view.show();
  view.setPanels({PlotSpec{"Angles", {"theta", "theta_pm", "theta_d"}, "t"},
                  PlotSpec{"Torques", {"T_pm", "T_a"}, "t"}, PlotSpec{"Velocity", {"omega"}, "t"},
                  PlotSpec{"Errors", {"e1", "s1"}, "t"}});
  view.addSeries(QString(), SeriesRole::kRun);
  view.setSeriesData(0, dense_run(20000));
  view.setTimeRange(0.0, 4.0);
  MeasurePanel panel;
  panel.resize(1100, 300);
  panel.show();
  view.setMeasuring(true);  // cursors at 1 s and 3 s: 10 000 samples between them
  panel.setView(&view);
  // The spectrum of T_pm, the first one shown.
  QApplication::processEvents();
  const double pixel_s = 4.0 / view.axisRect(0)->width();
  double step_s = pixel_s;
  const bool drag = state.range(0) == 1;
  for (auto _ : state) {
    if (drag) {
      // Back and forth, so that the window stays the same size on average.
      step_s = -step_s;
      view.setMeasureCursor(1, view.measureCursor(1) + step_s);
      panel.refresh();
    }
    view.redraw();
    view.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
    panel.spectrumPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RedrawWithCursorsAndSpectrum)
    ->ArgName("drag")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SliderToRedrawnStudyFastSetting(benchmark::State& state) {
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  w.model().open_study((resource_dir() / "studies" / "fig2_friction_constant_k.json"));
  w.model().apply_edit(to_model(SimPanel::fastSetting()));
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  spy.wait(30000);
  PlotView* study = w.findChild<PlotView*>(QStringLiteral("plot.study"));
  double K0 = 100.0;
  for (auto _ : state) {
    K0 = K0 == 100.0 ? 90.0 : 100.0;
    const double k = K0;
    spy.clear();
    w.model().apply_edit({"K0", [k](Scenario& s) { s.stiffness = StiffnessProfile::constant(k); }});
    spy.wait(30000);
    study->customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
}
BENCHMARK(BM_SliderToRedrawnStudyFastSetting)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 14: an edit of K (what a slider step sends) to the Frequency tab redrawn — plant Bode,
// the sampled loop's L with its margins and the modes, 1000 points each. Target: < 50 ms.
void BM_SliderToRedrawnFrequencyTab(benchmark::State& state) {
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  w.model().open_default();
  QWidget* tab = w.findChild<QWidget*>(QStringLiteral("frequency.tab"));
  w.tabs()->setCurrentWidget(tab);
  QCustomPlot* plot = w.findChild<QCustomPlot*>(QStringLiteral("frequency.plot"));
  QSignalSpy spy(plot, &QCustomPlot::afterReplot);
  QApplication::processEvents();
  double K0 = 100.0;
  for (auto _ : state) {
    K0 = K0 == 100.0 ? 90.0 : 100.0;
    const double k = K0;
    spy.clear();
    w.model().apply_edit({"K0", [k](Scenario& s) { s.stiffness = StiffnessProfile::constant(k); }});
    while (spy.isEmpty()) spy.wait(30000);
  }
}
BENCHMARK(BM_SliderToRedrawnFrequencyTab)->Unit(benchmark::kMillisecond)->UseRealTime();

double percentile(std::vector<double> v, int p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() * static_cast<std::size_t>(p) / 100];
}

// Runs the event loop while `going` with a 5 ms timer, appending to late_ms how late (ms) each
// tick came: how long the GUI thread was busy elsewhere.
void record_lateness(std::vector<double>& late_ms, const std::function<bool()>& going) {
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0;
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    if (last != 0) late_ms.push_back(1e-6 * static_cast<double>(now - last) - 5.0);
    last = now;
  });
  tick.start(5);
  while (going()) QTest::qWait(20);
  tick.stop();
}

void report_lateness(benchmark::State& state, const std::vector<double>& late_ms) {
  if (late_ms.empty()) return;
  state.counters["p99_late_ms"] = percentile(late_ms, 99);
  state.counters["max_late_ms"] = *std::max_element(late_ms.begin(), late_ms.end());
}

// The live Figure 7 run (10 000 samples/s of chattering traces) at full speed, start to end,
// while a 5 ms timer measures how late the GUI thread serves it. On the development VM the max
// includes vCPU stalls of up to 100 ms that a bare loop sees too (docs/protocol.md, "Bench
// performance"); perf sampling shows the GUI thread's own longest piece of work is a replot.
void BM_EventLoopLatencySimulationAtFullSpeed(benchmark::State& state) {
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  w.model().open_default();
  w.model().set_speed(0.0);
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  spy.wait(30000);  // the study's own background run is over
  std::vector<double> late_ms;
  for (auto _ : state) {
    // Reset and Run as a user presses them: the toolbar shows "Pause" at once (its relayout is
    // part of the press, not of the run being measured).
    w.findChild<QAction*>(QStringLiteral("action.reset"))->trigger();
    w.findChild<QAction*>(QStringLiteral("action.run"))->trigger();
    record_lateness(late_ms, [&] { return w.model().worker().running(); });
  }
  report_lateness(state, late_ms);
}
BENCHMARK(BM_EventLoopLatencySimulationAtFullSpeed)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10);

// Bench mode armed against the virtual rig at 1 kHz with the plots drawing and the log writing,
// while a 5 ms timer measures how late the GUI thread serves it (the loop and the logger run on
// their own threads; a GUI thread that waited on either would show here).
void BM_EventLoopLatencyBenchArmedWithPlotsAndLog(benchmark::State& state) {
  const QTemporaryDir dir;
  BenchPanel panel;
  panel.resize(1400, 900);
  panel.show();
  panel.watchdogPeriods()->setValue(1000);  // a stall of this VM must not end the measurement
  panel.logPath()->setText(dir.filePath(QStringLiteral("bench.csv")));
  panel.logBox()->setChecked(true);
  if (!panel.connectLink()) {
    state.SkipWithError("the virtual rig did not connect");
    return;
  }
  const auto reach = [&](hw::BenchState wanted) {
    QElapsedTimer waited;
    waited.start();
    while (panel.state() != wanted && waited.elapsed() < 10000) QTest::qWait(10);
    return panel.state() == wanted;
  };
  if (!reach(hw::BenchState::kDisarmed) || !panel.arm() || !reach(hw::BenchState::kArmed)) {
    state.SkipWithError("the virtual rig did not arm");
    return;
  }
  std::vector<double> late_ms;
  for (auto _ : state) {
    QElapsedTimer second;
    second.start();
    record_lateness(late_ms, [&] { return second.elapsed() < 1000; });
  }
  if (panel.state() != hw::BenchState::kArmed) state.SkipWithError("disarmed during the run");
  panel.disconnectLink();
  while (panel.disconnecting()) QTest::qWait(10);
  report_lateness(state, late_ms);
}
BENCHMARK(BM_EventLoopLatencyBenchArmedWithPlotsAndLog)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// Issue 13: /proc/self/status's VmHWM or VmRSS in MB (0 when not found).
double status_mb(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0) return std::stod(line.substr(std::strlen(field) + 1)) / 1024.0;
  }
  return 0.0;
}

// Issue 13: the Figure 7 study's first two variants recorded at every step (sim.output_dt =
// sim.dt = 1 µs: 4 M samples each), shown in the Study tab; each iteration redraws it at full
// view (range 0) or zoomed to 1 ms (range 1) as a wheel or the zoom box would, and waits for the
// frame. The counters are the process's resident memory with the study shown.
void BM_EveryStepStudyRedraw(benchmark::State& state) {
  const QTemporaryDir dir;
  std::ifstream in(resource_dir() / "studies" / "fig7_tracking_constant_k.json");
  nlohmann::json study = nlohmann::json::parse(in);
  study["variants"].erase(2);  // two variants
  const std::filesystem::path file = dir.filePath(QStringLiteral("fig7_two.json")).toStdString();
  std::ofstream(file) << study.dump();
  MainWindow w;
  w.resize(1400, 900);
  w.show();
  QSignalSpy spy(&w, &MainWindow::studyResultsChanged);
  w.model().open_study(file);
  spy.wait(60000);
  spy.clear();
  w.model().apply_edit(
      {"record every step", [](Scenario& s) { s.sim.output_dt = s.sim.dt; }, true});
  spy.wait(600000);
  auto* study_view = w.findChild<PlotView*>(QStringLiteral("plot.study"));
  w.tabs()->setCurrentWidget(study_view);
  QApplication::processEvents();
  const bool zoomed = state.range(0) == 1;
  for (auto _ : state) {
    if (zoomed) {
      study_view->zoomTime(2.0, 2.001);
    } else {
      study_view->setAutoscale(true);
    }
    study_view->redraw();
    QApplication::processEvents();
    study_view->customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.counters["VmHWM_MB"] = status_mb("VmHWM:");
  state.counters["VmRSS_MB"] = status_mb("VmRSS:");
}
BENCHMARK(BM_EveryStepStudyRedraw)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StartupToFirstFrame(benchmark::State& state) {
  for (auto _ : state) {
    MainWindow w;
    w.model().open_default();
    w.show();
    w.findChild<PlotView*>(QStringLiteral("plot.live"))
        ->customPlot()
        ->replot(QCustomPlot::rpImmediateRefresh);
    QApplication::processEvents();
  }
}
BENCHMARK(BM_StartupToFirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
}  // namespace vsa::widgets

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
