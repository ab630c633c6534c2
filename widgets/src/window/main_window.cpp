#include "vsa/widgets/window/main_window.hpp"

#include <QCloseEvent>
#include <QDockWidget>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <algorithm>

#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/identify/identify_menu.hpp"
#include "vsa/widgets/plots/measure_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/signal_list.hpp"
#include "vsa/widgets/window/file_actions.hpp"
#include "vsa/widgets/window/help_menu.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"
#include "vsa/widgets/window/run_controls.hpp"
#include "vsa/widgets/window/status_line.hpp"
#include "vsa/widgets/window/window_docks.hpp"

namespace vsa::widgets {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), model_(this, [this](std::function<void()> f) {
        // From a study thread: run it on the GUI thread (dropped if the window is gone).
        QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection);
      }) {
  setWindowTitle(tr("VSA Workbench"));
  tabs_ = new PlotTabs(model_, this);
  setCentralWidget(tabs_);
  files_ = new FileActions(model_, *tabs_, this);
  run_ = new RunControls(model_, this);
  docks_ = new WindowDocks(model_, this,
                           [this](const QString& action) { return files_->mayDiscard(action); });
  status_ = new StatusLine(statusBar());
  addMeasure();
  addSignals();
  auto* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
  addIdentifyMenu(this, model_, [this](const std::vector<FittedValue>& values) {
    tabs_->bench()->setFittedModel(values);  // the bench replay's overlay with the fitted model
  });
  addHelpMenu(this);

  connect(run_, &RunControls::autoscaleRequested, tabs_, &PlotTabs::autoscale);
  connect(run_, &RunControls::runCommanded, status_, &StatusLine::clearError);
  connect(tabs_, &PlotTabs::drained, run_, &RunControls::showRunState);
  connect(tabs_, &PlotTabs::readout, status_, &StatusLine::showReadout);
  connect(tabs_, &PlotTabs::timeShown, status_, &StatusLine::showTime);
  connect(tabs_, &PlotTabs::message, status_, &StatusLine::showMessage);
  connect(docks_, &WindowDocks::message, status_, &StatusLine::showMessage);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int tab) {
    model_.set_tab(tab);
    status_->clearReadout();  // it read another tab's plot
    measureShownTab();
    showSignalTarget();
  });
  docks_->loadLessons();

  // 1500×950, or the screen's free area when it is smaller (a window larger than its screen
  // hides its right side and its status bar).
  resize(QSize(1500, 950).boundedTo(screen()->availableGeometry().size()));
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

MainWindow::~MainWindow() {
  // The widgets outlive the model (they are deleted after the members): from here on, nothing
  // they emit while they go (a field losing focus, the tabs emptying) may reach it.
  for (QObject* child : findChildren<QObject*>()) child->blockSignals(true);
}

QTabWidget* MainWindow::tabs() const {
  return tabs_;
}

BenchPanel* MainWindow::benchPanel() const {
  return tabs_->bench();
}

bool MainWindow::openAtStart(const QString& study, const QString& session) {
  bool opened = true;
  if (!session.isEmpty()) {
    opened = model_.open_session(session.toStdString());
  } else if (!study.isEmpty()) {
    opened = model_.open_study(study.toStdString());
  } else {
    model_.open_default();
  }
  if (opened) return true;
  // The failed open changed nothing, and nothing was shown yet: the default study is opened so
  // that every panel, the variant box and the plots are built; its "Opened" message would hide
  // why the file given was not opened, so the error comes back after it.
  const QString error = status_->message();
  model_.open_default();
  status_->showMessage(tr("%1 — opened the default study instead").arg(error), true);
  return false;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->mayDiscard(tr("Closing the workbench"))) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::study_loaded() {
  const Study& study = model_.document().study();
  files_->documentLoaded();
  status_->clearReadout();
  run_->showVariants();
  docks_->showStudy();
  tabs_->showStudy();
  showSignalTarget();
  setWindowTitle(tr("VSA Workbench — %1")
                     .arg(QString::fromStdString(study.title.empty() ? study.name : study.title)));
}

void MainWindow::scenario_loaded() {
  run_->showSelectedVariant();
  docks_->showScenario();
  tabs_->scenarioChanged();
}

void MainWindow::scenario_edited() {
  docks_->showEdited();
  run_->showRunState();
  tabs_->scenarioChanged();
}

void MainWindow::live_restarted(bool layout_changed) {
  tabs_->restartLive(layout_changed);
  status_->restartLive(model_.scenario().sim.output_dt);
  run_->showOutputStep(model_.scenario().sim.output_dt);
  run_->showRunState();
  showSignalTarget();  // open ↔ closed loop has other default live panels
}

void MainWindow::live_finished() {
  docks_->liveFinished();
}

void MainWindow::results_changed() {
  const std::vector<workbench::RunResult>& runs = model_.document().results();
  tabs_->showResults(runs);
  status_->clearReadout();  // it read the previous results
  docks_->showResults(runs);
  measure_->refresh();  // the study's runs between the cursors are new
  emit studyResultsChanged();
}

void MainWindow::reference_pinned() {
  tabs_->showReference();
  signals_->setSources(model_.document().reference().has_value(), model_.logs());
  measure_->scheduleRefresh();  // a row for the reference's traces
}

void MainWindow::logs_changed() {
  tabs_->logsChanged();  // the logs are drawn beside the runs, on the Live and Study plots
  tabs_->showStudyTab();
  docks_->showLogs();
  signals_->setSources(model_.document().reference().has_value(), model_.logs());
  measure_->scheduleRefresh();  // a row for each log's traces
}

void MainWindow::layout_changed(workbench::PlotArea area) {
  tabs_->layoutChanged(area);
  showSignalTarget();
  measure_->scheduleRefresh();  // the traces between the cursors are the new panels'
}

void MainWindow::addSignals() {
  // Tabbed behind the lessons on the right: the docks keep their sizes and places.
  signals_ = new SignalList(this);
  auto* dock = new QDockWidget(tr("Signals"), this);
  dock->setObjectName(QStringLiteral("dock.signals"));
  dock->setWidget(signals_);
  auto* lessons = findChild<QDockWidget*>(QStringLiteral("dock.lessons"));
  addDockWidget(Qt::RightDockWidgetArea, dock);
  if (lessons != nullptr) {
    tabifyDockWidget(lessons, dock);
    lessons->raise();
  }
  connect(signals_, &SignalList::editRequested, this, [this](const workbench::LayoutEdit& e) {
    if (const auto area = tabs_->shownArea()) model_.edit_layout(*area, e);
  });
  showSignalTarget();
}

void MainWindow::showSignalTarget() {
  const auto area = tabs_->shownArea();
  if (!area) {
    signals_->setTarget(QString(), {});
    return;
  }
  signals_->setTarget(*area == workbench::PlotArea::kLive ? tr("Live") : tr("Study"),
                      model_.layout(*area));
}

void MainWindow::addMeasure() {
  // Below the plots, hidden until asked for: the table and the spectrum do not cover the data,
  // and the toolbars and docks beside the plots keep their places.
  measure_ = new MeasurePanel(this);
  measure_dock_ = new QDockWidget(tr("Measure"), this);
  measure_dock_->setObjectName(QStringLiteral("dock.measure"));
  measure_dock_->setWidget(measure_);
  // Under the plots only: the side docks keep their height (their buttons stay where they are).
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  addDockWidget(Qt::BottomDockWidgetArea, measure_dock_);
  measure_dock_->hide();
  QAction* toggle = measure_dock_->toggleViewAction();
  toggle->setObjectName(QStringLiteral("action.measure"));
  toggle->setText(tr("Measure"));
  toggle->setShortcut(Qt::Key_M);
  toggle->setShortcutContext(Qt::WindowShortcut);
  toggle->setToolTip(
      tr("Two cursors on the Live or Study plot, the statistics between them and a spectrum (M)"));
  auto* bar = addToolBar(tr("Measure"));
  bar->setObjectName(QStringLiteral("toolbar.measure"));
  bar->addAction(toggle);
  connect(measure_dock_, &QDockWidget::visibilityChanged, this, [this] { measureShownTab(); });
  // A live run's new samples between the cursors: measured again, at most once per event pass.
  connect(tabs_, &PlotTabs::drained, this, [this] {
    if (measure_->view() == tabs_->live() && model_.run_state() == workbench::RunState::kRunning) {
      measure_->scheduleRefresh(MeasurePanel::kLiveRefreshMs);
    }
  });
}

void MainWindow::measureShownTab() {
  PlotView* shown = measure_dock_->isVisible() ? tabs_->measurableView() : nullptr;
  for (PlotView* v : {tabs_->live(), tabs_->study()}) {
    if (v->measuring() != (v == shown)) v->setMeasuring(v == shown);
  }
  measure_->setView(shown);
}

void MainWindow::speed_changed() {
  docks_->showSpeed();
}

void MainWindow::session_opened() {
  files_->documentLoaded();  // the session's own edits are saved in it
  tabs_->setCurrentIndex(std::clamp(model_.tab(), 0, tabs_->count() - 1));
}

void MainWindow::file_used(const std::string& path) {
  files_->remember(QString::fromStdString(path));
}

void MainWindow::message(const std::string& text, bool error) {
  status_->showMessage(QString::fromStdString(text), error);
}

}  // namespace vsa::widgets
