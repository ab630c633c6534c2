#include "vsa/widgets/window/window_docks.hpp"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QTimer>
#include <exception>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/lessons_panel.hpp"
#include "vsa/widgets/panels/metrics_panel.hpp"
#include "vsa/widgets/panels/plant_panel.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"
#include "vsa/widgets/panels/sim_panel.hpp"
#include "vsa/widgets/panels/stiffness_panel.hpp"
#include "vsa/widgets/plots/table2_view.hpp"

namespace vsa::widgets {

namespace {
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

WindowDocks::WindowDocks(workbench::Workbench& model, QMainWindow* window)
    : QObject(window), model_(model) {
  controller_ = new ControllerPanel;
  plant_ = new PlantPanel;
  stiffness_ = new StiffnessPanel;
  reference_ = new ReferencePanel;
  sim_ = new SimPanel;
  lessons_ = new LessonsPanel;
  metrics_ = new MetricsPanel;
  table2_ = new Table2View;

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
  window->addDockWidget(Qt::LeftDockWidgetArea, controller);
  window->addDockWidget(Qt::LeftDockWidgetArea, plant);
  window->tabifyDockWidget(plant, stiffness);
  window->tabifyDockWidget(stiffness, reference);
  window->tabifyDockWidget(reference, sim);
  plant->raise();
  window->addDockWidget(Qt::RightDockWidgetArea, lessons);
  window->addDockWidget(Qt::RightDockWidgetArea, metrics);
  window->tabifyDockWidget(metrics, table2);
  metrics->raise();
  window->resizeDocks({controller, lessons}, {380, 330}, Qt::Horizontal);

  connect(controller_, &ControllerPanel::edited, this, &WindowDocks::forward);
  connect(plant_, &PlantPanel::edited, this, &WindowDocks::forward);
  connect(stiffness_, &StiffnessPanel::edited, this, &WindowDocks::forward);
  connect(reference_, &ReferencePanel::edited, this, &WindowDocks::forward);
  connect(sim_, &SimPanel::edited, this, &WindowDocks::forward);
  connect(sim_, &SimPanel::speedChanged, this, [this](double f) { model_.set_speed(f); });
  connect(lessons_, &LessonsPanel::lessonStarted, this,
          [this](const workbench::Lesson& l) { lesson_pending_ = model_.start_lesson(l); });
  connect(table2_, &Table2View::openTable2Requested, this,
          [this] { model_.open_study(resource_dir() / "studies" / "table2_step_response.json"); });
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
  metrics_->setColumns(model_.metrics());
}

void WindowDocks::liveFinished() {
  showMetrics();
  if (lesson_pending_) {
    lesson_pending_ = false;
    lessons_->reveal();
  }
}

}  // namespace vsa::widgets
