#include "vsa/widgets/window/window_docks.hpp"

#include <QDockWidget>
#include <QMainWindow>
#include <QResizeEvent>
#include <QScrollArea>
#include <QTabBar>
#include <QTimer>
#include <algorithm>
#include <exception>
#include <utility>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/lessons_panel.hpp"
#include "vsa/widgets/panels/logs_panel.hpp"
#include "vsa/widgets/panels/metrics_panel.hpp"
#include "vsa/widgets/panels/plant_panel.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"
#include "vsa/widgets/panels/sim_panel.hpp"
#include "vsa/widgets/panels/stiffness_panel.hpp"
#include "vsa/widgets/plots/table2_view.hpp"

namespace vsa::widgets {

namespace {
constexpr int kLeftWidthPx = 380;     // controller, plant, …: a slider row with its spin box
constexpr int kRightWidthPx = 330;    // lessons, metrics, Table 2
constexpr int kMinPlotWidthPx = 400;  // what the plots keep when the docks grow back

QDockWidget* make_dock(QMainWindow* window, const QString& title, const QString& name,
                       QWidget* content, bool scroll) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);
  if (scroll) {
    auto* area = new QScrollArea(dock);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(content);
    dock->setWidget(area);
  } else {
    dock->setWidget(content);
  }
  return dock;
}
}  // namespace

WindowDocks::WindowDocks(workbench::Workbench& model, QMainWindow* window,
                         std::function<bool(const QString&)> may_discard)
    : QObject(window), model_(model), window_(window), may_discard_(std::move(may_discard)) {
  controller_ = new ControllerPanel;
  plant_ = new PlantPanel;
  stiffness_ = new StiffnessPanel;
  reference_ = new ReferencePanel;
  sim_ = new SimPanel;
  lessons_ = new LessonsPanel;
  metrics_ = new MetricsPanel;
  table2_ = new Table2View;
  logs_ = new LogsPanel;

  auto* controller =
      make_dock(window, tr("Controller"), QStringLiteral("dock.controller"), controller_, true);
  auto* plant = make_dock(window, tr("Plant"), QStringLiteral("dock.plant"), plant_, false);
  auto* stiffness =
      make_dock(window, tr("Stiffness"), QStringLiteral("dock.stiffness"), stiffness_, true);
  auto* reference =
      make_dock(window, tr("Reference"), QStringLiteral("dock.reference"), reference_, true);
  auto* sim = make_dock(window, tr("Simulation"), QStringLiteral("dock.simulation"), sim_, true);
  auto* lessons = make_dock(window, tr("Lessons"), QStringLiteral("dock.lessons"), lessons_, false);
  auto* metrics = make_dock(window, tr("Metrics"), QStringLiteral("dock.metrics"), metrics_, false);
  auto* table2 = make_dock(window, tr("Table 2"), QStringLiteral("dock.table2"), table2_, false);
  auto* logs = make_dock(window, tr("Logs"), QStringLiteral("dock.logs"), logs_, true);
  window->addDockWidget(Qt::LeftDockWidgetArea, controller);
  window->addDockWidget(Qt::LeftDockWidgetArea, plant);
  window->tabifyDockWidget(plant, stiffness);
  window->tabifyDockWidget(stiffness, reference);
  window->tabifyDockWidget(reference, sim);
  plant->raise();
  window->addDockWidget(Qt::RightDockWidgetArea, lessons);
  window->addDockWidget(Qt::RightDockWidgetArea, metrics);
  window->tabifyDockWidget(metrics, table2);
  window->tabifyDockWidget(table2, logs);
  metrics->raise();
  window->resizeDocks({controller, lessons}, {kLeftWidthPx, kRightWidthPx}, Qt::Horizontal);
  left_ = controller;
  right_ = lessons;
  keepTabTitlesWhole({plant, stiffness, reference, sim});
  keepTabTitlesWhole({metrics, table2, logs});
  window->installEventFilter(this);

  connect(controller_, &ControllerPanel::edited, this, &WindowDocks::forward);
  connect(plant_, &PlantPanel::edited, this, &WindowDocks::forward);
  connect(stiffness_, &StiffnessPanel::edited, this, &WindowDocks::forward);
  connect(reference_, &ReferencePanel::edited, this, &WindowDocks::forward);
  connect(sim_, &SimPanel::edited, this, &WindowDocks::forward);
  connect(sim_, &SimPanel::speedChanged, this, [this](double f) { model_.set_speed(f); });
  connect(lessons_, &LessonsPanel::lessonStarted, this, [this](const workbench::Lesson& l) {
    if (may_discard_(tr("Starting the lesson"))) lesson_pending_ = model_.start_lesson(l);
  });
  connect(logs_, &LogsPanel::importRequested, this,
          [this](const QString& path) { model_.import_log(path.toStdString()); });
  connect(logs_, &LogsPanel::offsetChanged, this, [this](int i, double s) {
    if (!model_.set_log_offset(static_cast<std::size_t>(i), s)) showLogs();  // refused: undo
  });
  connect(logs_, &LogsPanel::alignRequested, this,
          [this](int i) { model_.align_log(static_cast<std::size_t>(i)); });
  connect(logs_, &LogsPanel::removeRequested, this,
          [this](int i) { model_.remove_log(static_cast<std::size_t>(i)); });
  connect(table2_, &Table2View::openTable2Requested, this, [this] {
    if (may_discard_(tr("Opening the Table 2 study")))
      model_.open_study(resource_dir() / "studies" / "table2_step_response.json");
  });
}

void WindowDocks::keepTabTitlesWhole(const std::vector<QDockWidget*>& group) {
  // QMainWindow elides the titles of a dock area's tab bar ("Pl…", "Stiffn…") once the area is
  // narrower than its tabs. A tab bar with the same titles says how wide that is.
  QTabBar probe;
  probe.setFont(window_->font());
  for (QDockWidget* dock : group) probe.addTab(dock->windowTitle());
  const int width_px = probe.sizeHint().width();
  for (QDockWidget* dock : group) dock->setMinimumWidth(std::max(dock->minimumWidth(), width_px));
}

bool WindowDocks::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Resize && window_->isVisible()) {
    const auto* resize = static_cast<QResizeEvent*>(event);
    // Before the window's own layout gives the new width out (else all of it to the plots).
    if (resize->oldSize().isValid() && resize->size().width() > resize->oldSize().width())
      growDocksBack(resize->size().width());
  }
  return QObject::eventFilter(watched, event);
}

void WindowDocks::growDocksBack(int window_width_px) {
  // A grown window gives all its new width to the central plots, so docks squeezed by a small
  // window stayed squeezed. They get their start width back, in proportion when the window is
  // too small for both and the plots' share.
  const double scale = std::clamp(
      static_cast<double>(window_width_px - kMinPlotWidthPx) / (kLeftWidthPx + kRightWidthPx), 0.0,
      1.0);
  QList<QDockWidget*> docks;
  QList<int> widths;
  const std::pair<QDockWidget*, int> sides[] = {{left_, kLeftWidthPx}, {right_, kRightWidthPx}};
  for (const auto& [dock, width_px] : sides) {
    const int want = static_cast<int>(scale * width_px);
    if (dock->isVisible() && !dock->isFloating() && dock->width() < want) {
      docks << dock;
      widths << want;
    }
  }
  if (!docks.isEmpty()) window_->resizeDocks(docks, widths, Qt::Horizontal);
}

void WindowDocks::loadLessons() {
  try {
    lessons_->setLessons(workbench::load_lessons(resource_dir() / "lessons"));
  } catch (const std::exception& e) {
    emit message(QString::fromUtf8(e.what()), true);
  }
}

void WindowDocks::forward(const ScenarioEdit& edit) {
  if (model_.apply_edit(to_model(edit)).applied) return;
  // Show the values in effect again, after the control's own signal has returned.
  QTimer::singleShot(0, this, [this] { showScenario(); });
}

void WindowDocks::showStudy() {
  const Study& study = model_.document().study();
  plant_->setPaperValues(model_.scenario(),
                         study.name.empty() || study.name == "default"
                             ? tr("the paper's values")
                             : tr("%1's values").arg(QString::fromStdString(study.name)));
  lessons_->studyLoaded(QString::fromStdString(model_.document().path()));
}

void WindowDocks::showScenario() {
  const Scenario& s = model_.scenario();
  controller_->setScenario(s);
  plant_->setScenario(s);
  stiffness_->setScenario(s);
  reference_->setScenario(s);
  sim_->setScenario(s);
  showSpeed();
}

void WindowDocks::showEdited() {
  plant_->setScenario(model_.scenario());
}

void WindowDocks::showSpeed() {
  sim_->setSpeed(model_.worker().speed());
}

void WindowDocks::showResults(const std::vector<workbench::RunResult>& runs) {
  showMetrics();
  table2_->setResults(model_.document().study(), runs);
}

void WindowDocks::showMetrics() {
  const std::vector<workbench::MetricsColumn> columns = model_.metrics();
  metrics_->setColumns(columns);
  lessons_->showMetrics(columns);  // a shown explanation quotes the run's numbers
}

void WindowDocks::showLogs() {
  logs_->setLogs(model_.logs());
}

void WindowDocks::liveFinished() {
  showMetrics();
  if (lesson_pending_) {
    lesson_pending_ = false;
    lessons_->reveal();
  }
}

}  // namespace vsa::widgets
