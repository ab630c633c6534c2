// MainWindow: behaviour — studies, the live run, edits from the panels, sessions and export.
#include <qcustomplot.h>
#include <QAction>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QTabWidget>
#include <algorithm>
#include <exception>

#include "vsa/core/controller.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/csv_export.hpp"
#include "vsa/widgets/lesson.hpp"
#include "vsa/widgets/lessons_panel.hpp"
#include "vsa/widgets/main_window.hpp"
#include "vsa/widgets/metrics_panel.hpp"
#include "vsa/widgets/plant_panel.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/reference_panel.hpp"
#include "vsa/widgets/sim_panel.hpp"
#include "vsa/widgets/stiffness_panel.hpp"
#include "vsa/widgets/study_figure.hpp"
#include "vsa/widgets/table2_view.hpp"

namespace vsa::widgets {

namespace {

constexpr const char* kDefaultStudy = "fig7_tracking_constant_k.json";

Study default_study() {
  Study st;
  st.name = "default";
  st.title = "Observer-based sliding-mode tracking (built-in default)";
  Scenario s;
  s.name = "default";
  s.controller.type = ControllerType::kDobSmc;
  st.variants.push_back({"DOB-SMC", s});
  return st;
}

}  // namespace

void MainWindow::openDefault() {
  const auto path = resource_dir() / "studies" / kDefaultStudy;
  if (std::filesystem::exists(path) && openStudy(QString::fromStdString(path.string()))) return;
  loadStudy(default_study(), QString(), 0);
}

bool MainWindow::openStudy(const QString& path) {
  Study st;
  try {
    st = load_study(path.toStdString());
    if (st.variants.empty())
      throw ScenarioError(path.toStdString() + ": the study has no variants");
  } catch (const std::exception& e) {
    showMessage(QString::fromUtf8(e.what()));
    return false;
  }
  loadStudy(std::move(st), path, 0);
  rememberRecent(path);
  return true;
}

void MainWindow::loadStudy(Study st, const QString& path, int variant) {
  study_ = std::move(st);
  study_path_ = path;
  variant_ = std::clamp(variant, 0, static_cast<int>(study_.variants.size()) - 1);
  reference_.reset();
  results_.clear();
  ghost_.clear();
  {
    const QSignalBlocker block(variant_box_);
    variant_box_->clear();
    for (const Variant& v : study_.variants) variant_box_->addItem(QString::fromStdString(v.label));
    variant_box_->setCurrentIndex(variant_);
  }
  const Scenario& live = study_.variants[static_cast<std::size_t>(variant_)].scenario;
  plant_->setPaperValues(live, study_.name.empty() || study_.name == "default"
                                   ? tr("the paper's values")
                                   : tr("%1's values").arg(QString::fromStdString(study_.name)));
  show_study(*study_view_, study_, {});
  study_view_->setTimeRange(0.0, live.sim.duration);
  study_view_->redraw();
  setWindowTitle(
      tr("VSA Workbench — %1")
          .arg(QString::fromStdString(study_.title.empty() ? study_.name : study_.title)));
  loadLive(live);
  rerunStudy();
  showMessage(tr("Opened %1 (%2 variants)")
                  .arg(path.isEmpty() ? tr("the built-in default") : QFileInfo(path).fileName())
                  .arg(study_.variants.size()),
              false);
}

void MainWindow::loadLive(const Scenario& s) {
  const bool panels_change = !live_->panelCount() || s.closed_loop() != scenario_.closed_loop();
  scenario_ = s;
  if (panels_change) live_->setPanels(live_panels(scenario_));
  syncPanels();
  restartLive();
}

void MainWindow::restartLive() {
  live_samples_.clear();
  was_finished_ = false;
  live_->clearSeries();
  live_->addSeries(QString(), SeriesRole::kRun);
  if (reference_) {
    const int ref = live_->addSeries(tr("ref"), SeriesRole::kReference);
    live_->setSeriesData(ref, reference_->samples);
  }
  xy_->clearSeries();
  xy_->addSeries(QString(), SeriesRole::kRun);
  live_->setTimeRange(0.0, scenario_.sim.duration);
  live_->setAutoscale(true);
  xy_->setAutoscale(true);
  worker_.load(scenario_);
  live_->redraw();
  xy_->redraw();
  updateRunState();
}

void MainWindow::syncPanels() {
  controller_->setScenario(scenario_);
  plant_->setScenario(scenario_);
  stiffness_->setScenario(scenario_);
  reference_panel_->setScenario(scenario_);
  sim_panel_->setScenario(scenario_);
  sim_panel_->setSpeed(worker_.speed());
}

void MainWindow::selectVariant(int index) {
  if (index < 0 || index >= static_cast<int>(study_.variants.size())) return;
  variant_ = index;
  if (variant_box_->currentIndex() != index) variant_box_->setCurrentIndex(index);
  loadLive(study_.variants[static_cast<std::size_t>(index)].scenario);
}

bool MainWindow::applyEdit(const ScenarioEdit& edit) {
  Scenario next = scenario_;
  edit.apply(next);
  try {
    validate(next, "GUI");
    if (next.closed_loop()) validate_gains(next.controller);
  } catch (const std::exception& e) {
    showMessage(tr("Not applied (%1): %2").arg(edit.what, QString::fromUtf8(e.what())));
    // Show the values that are in effect again, after the control's own signal has returned.
    QTimer::singleShot(0, this, [this] { syncPanels(); });
    return false;
  }
  const bool panels_change = next.closed_loop() != scenario_.closed_loop();
  scenario_ = next;
  for (Variant& v : study_.variants) edit.apply(v.scenario);
  if (panels_change) live_->setPanels(live_panels(scenario_));
  if (edit.restart || panels_change) {
    const bool was_running = worker_.running();
    restartLive();
    if (was_running) worker_.run();
  } else {
    worker_.tune(scenario_);
  }
  plant_->setScenario(scenario_);  // the reset button changes the whole table
  showMessage(edit.what, false);
  rerunStudy();  // the runner cancels a run in flight, so a drag costs at most one stale run
  updateRunState();
  return true;
}

void MainWindow::runPause() {
  if (worker_.running()) {
    worker_.pause();
  } else {
    if (worker_.finished()) restartLive();
    worker_.run();
  }
  updateRunState();
}

void MainWindow::resetRun() {
  restartLive();
}

void MainWindow::singleStep() {
  if (worker_.finished()) restartLive();
  worker_.step();
  updateRunState();
}

void MainWindow::setSpeed(double realtime_factor) {
  worker_.set_speed(realtime_factor);
  sim_panel_->setSpeed(realtime_factor);
}

void MainWindow::pinReference() {
  if (live_samples_.empty()) {
    showMessage(tr("Nothing to pin yet: run the simulation first"));
    return;
  }
  reference_ = RunResult{tr("reference"), live_samples_, QString()};
  live_->removeSeries(SeriesRole::kReference);
  const int ref = live_->addSeries(tr("ref"), SeriesRole::kReference);
  live_->setSeriesData(ref, reference_->samples);
  live_->redraw();
  showMessage(tr("Pinned the run up to t = %1 s as the reference").arg(live_samples_.back().t),
              false);
}

void MainWindow::drain() {
  const std::size_t before = live_samples_.size();
  worker_.drain([this](const Sample& s) { live_samples_.push_back(s); });
  if (live_samples_.size() > before) {
    const std::span<const Sample> batch(live_samples_.data() + before,
                                        live_samples_.size() - before);
    live_->appendSeriesData(0, batch);
    xy_->appendSeriesData(0, batch);
    const double t = live_samples_.back().t;
    if (t > live_->timeRange().second && live_->autoscale()) live_->setTimeRange(0.0, t);
    live_->redraw();
    xy_->redraw();
    ++frames_;
    // Back off when a redraw is expensive, so drawing never takes more than about half of the
    // GUI thread (the event loop stays responsive and the simulation keeps its core).
    const double cost_ms = live_->customPlot()->replotTime(false);
    drain_timer_.setInterval(std::clamp(static_cast<int>(2.0 * cost_ms), kDrainIntervalMs, 100));
    status_time_->setText(tr("t = %1 s").arg(t, 0, 'f', 3));
  }
  if (auto error = worker_.take_error())
    showMessage(tr("Simulation stopped: %1").arg(QString::fromStdString(*error)));
  if (worker_.finished() && !was_finished_) {
    was_finished_ = true;
    updateMetrics();
    if (lesson_pending_) {
      lesson_pending_ = false;
      lessons_->reveal();
    }
  }
  updateRunState();
}

void MainWindow::updateRunState() {
  const bool running = worker_.running();
  const bool resumable = live_samples_.size() > 1 && !worker_.finished();
  run_action_->setText(running ? tr("Pause") : (resumable ? tr("Resume") : tr("Run")));
}

void MainWindow::rerunStudy() {
  runner_.start(study_.variants);
}

void MainWindow::onStudyResults(const std::vector<RunResult>& results) {
  if (!results_.empty()) ghost_ = results_;
  results_ = results;
  const auto range = study_view_->timeRange();
  const bool zoomed = !study_view_->autoscale();
  show_study(*study_view_, study_, results_);
  for (const RunResult& g : ghost_) {  // the previous result, faint, under the new one
    const int i = study_view_->addSeries(g.label, SeriesRole::kGhost);
    study_view_->setSeriesData(i, g.samples);
  }
  if (zoomed) {  // keep the user's zoom across re-runs
    study_view_->setAutoscale(false);
    study_view_->setTimeRange(range.first, range.second);
  }
  QStringList errors;
  for (const RunResult& r : results_) {
    if (!r.error.isEmpty()) errors << QStringLiteral("%1: %2").arg(r.label, r.error);
  }
  study_view_->redraw();
  if (!errors.isEmpty()) showMessage(errors.join(QStringLiteral("; ")));
  updateMetrics();
  table2_->setResults(study_, results_);
  emit studyResultsChanged();
}

void MainWindow::updateMetrics() {
  // The study's columns were summarised on the pool threads; only the live run is scanned here.
  std::vector<MetricsPanel::Column> columns;
  for (const RunResult& r : results_) columns.push_back({r.label, r.summary});
  if (live_samples_.size() > 1)
    columns.push_back({tr("live"), summarize(scenario_, live_samples_)});
  metrics_->setColumns(columns);
}

void MainWindow::startLesson(const Lesson& lesson) {
  const QString path = QString::fromStdString((resource_dir() / "studies" / lesson.study).string());
  if (!openStudy(path)) return;
  selectVariant(lesson.variant);
  lesson_pending_ = true;
  worker_.run();
  updateRunState();
}

Session MainWindow::currentSession() const {
  Session s;
  s.study = study_path_.toStdString();
  s.variant = variant_;
  s.scenario = scenario_;
  s.speed = worker_.speed();
  s.tab = tabs_->currentIndex();
  return s;
}

bool MainWindow::saveSession(const QString& path) {
  try {
    save_session(path.toStdString(), currentSession());
  } catch (const std::exception& e) {
    showMessage(QString::fromUtf8(e.what()));
    return false;
  }
  session_path_ = path;
  rememberRecent(path);
  showMessage(tr("Saved the session to %1").arg(path), false);
  return true;
}

bool MainWindow::openSession(const QString& path) {
  // Everything is read and checked before anything changes: a bad file leaves the session intact.
  Session s;
  Study st;
  try {
    s = load_session(path.toStdString());
    if (!s.study.empty()) {
      st = load_study(s.study);
      if (s.variant >= static_cast<int>(st.variants.size())) {
        throw ScenarioError(path.toStdString() + ": \"variant\" " + std::to_string(s.variant) +
                            " does not exist in " + s.study);
      }
    } else {
      st.name = s.scenario.name;
      st.variants.push_back({s.scenario.name.empty() ? "session" : s.scenario.name, s.scenario});
    }
  } catch (const std::exception& e) {
    showMessage(tr("Session not opened: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  worker_.set_speed(s.speed);
  loadStudy(std::move(st), QString::fromStdString(s.study), s.variant);
  study_.variants[static_cast<std::size_t>(variant_)].scenario = s.scenario;
  loadLive(s.scenario);
  rerunStudy();
  tabs_->setCurrentIndex(std::clamp(s.tab, 0, tabs_->count() - 1));
  session_path_ = path;
  rememberRecent(path);
  showMessage(tr("Opened the session %1").arg(path), false);
  return true;
}

bool MainWindow::exportTo(const QString& path) {
  auto* view = qobject_cast<PlotView*>(tabs_->currentWidget());
  if (view == nullptr) {
    showMessage(tr("Export works on the Live, Study and X–Y tabs (the bench panel logs to CSV)"));
    return false;
  }
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QStringLiteral("csv")) {
    try {
      const auto [t0, t1] = view->timeRange();
      if (view == study_view_) {
        write_csv(path.toStdString(), results_, scenario_.closed_loop(), t0, t1);
      } else {
        write_csv(path.toStdString(), {RunResult{tr("live"), live_samples_, QString()}},
                  scenario_.closed_loop(), t0, t1);
      }
    } catch (const std::exception& e) {
      showMessage(QString::fromUtf8(e.what()));
      return false;
    }
    showMessage(tr("Exported the data to %1").arg(path), false);
    return true;
  }
  QString error;
  if (!view->exportImage(path, &error)) {
    showMessage(error);
    return false;
  }
  showMessage(tr("Exported the plots to %1").arg(path), false);
  return true;
}

}  // namespace vsa::widgets
