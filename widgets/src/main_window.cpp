// MainWindow: construction — plots, docks, actions, menus and remembered settings.
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/lesson.hpp"
#include "vsa/widgets/lessons_panel.hpp"
#include "vsa/widgets/main_window.hpp"
#include "vsa/widgets/metrics_panel.hpp"
#include "vsa/widgets/plant_panel.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/reference_panel.hpp"
#include "vsa/widgets/sim_panel.hpp"
#include "vsa/widgets/stiffness_panel.hpp"
#include "vsa/widgets/table2_view.hpp"

namespace vsa::widgets {

namespace {
constexpr int kMaxRecent = 8;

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

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("VSA Workbench"));
  tabs_ = new QTabWidget(this);
  live_ = new PlotView(tabs_);
  study_view_ = new PlotView(tabs_);
  xy_ = new PlotView(tabs_);
  tabs_->addTab(live_, tr("Live"));
  tabs_->addTab(study_view_, tr("Study (all variants)"));
  tabs_->addTab(xy_, tr("X–Y: torque against deflection"));
  bench_ = new BenchPanel(tabs_);
  tabs_->addTab(bench_, tr("Bench (rig)"));
  setCentralWidget(tabs_);
  xy_->setPanels({PlotSpec{"T_vs against θ", {"T_vs"}, "theta"},
                  PlotSpec{"T_a against θ_pm", {"T_a"}, "theta_pm"}});

  buildDocks();
  buildActions();
  status_time_ = new QLabel(this);
  status_message_ = new QLabel(this);
  status_message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  statusBar()->addWidget(status_message_, 1);
  status_readout_ = new QLabel(this);
  statusBar()->addPermanentWidget(status_readout_);
  statusBar()->addPermanentWidget(status_time_);
  for (PlotView* v : {live_, study_view_}) {
    connect(v, &PlotView::readout, status_readout_, &QLabel::setText);
  }

  connect(&drain_timer_, &QTimer::timeout, this, &MainWindow::drain);
  drain_timer_.start(kDrainIntervalMs);
  connect(&runner_, &StudyRunner::finished, this, &MainWindow::onStudyResults);

  try {
    lessons_->setLessons(load_lessons(resource_dir() / "lessons"));
  } catch (const std::exception& e) {
    showMessage(QString::fromUtf8(e.what()));
  }

  resize(1500, 950);
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  updateRecentMenu();
}

MainWindow::~MainWindow() = default;

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::buildDocks() {
  controller_ = new ControllerPanel;
  plant_ = new PlantPanel;
  stiffness_ = new StiffnessPanel;
  reference_panel_ = new ReferencePanel;
  sim_panel_ = new SimPanel;
  lessons_ = new LessonsPanel;
  metrics_ = new MetricsPanel;
  table2_ = new Table2View;

  auto* controller =
      make_dock(this, tr("Controller"), QStringLiteral("dock.controller"), controller_, true);
  auto* plant = make_dock(this, tr("Plant"), QStringLiteral("dock.plant"), plant_, false);
  auto* stiffness =
      make_dock(this, tr("Stiffness"), QStringLiteral("dock.stiffness"), stiffness_, true);
  auto* reference =
      make_dock(this, tr("Reference"), QStringLiteral("dock.reference"), reference_panel_, true);
  auto* sim =
      make_dock(this, tr("Simulation"), QStringLiteral("dock.simulation"), sim_panel_, true);
  auto* lessons = make_dock(this, tr("Lessons"), QStringLiteral("dock.lessons"), lessons_, false);
  auto* metrics = make_dock(this, tr("Metrics"), QStringLiteral("dock.metrics"), metrics_, false);
  auto* table2 = make_dock(this, tr("Table 2"), QStringLiteral("dock.table2"), table2_, false);
  addDockWidget(Qt::LeftDockWidgetArea, controller);
  addDockWidget(Qt::LeftDockWidgetArea, plant);
  tabifyDockWidget(plant, stiffness);
  tabifyDockWidget(stiffness, reference);
  tabifyDockWidget(reference, sim);
  plant->raise();
  addDockWidget(Qt::RightDockWidgetArea, lessons);
  addDockWidget(Qt::RightDockWidgetArea, metrics);
  tabifyDockWidget(metrics, table2);
  metrics->raise();
  resizeDocks({controller, lessons}, {380, 330}, Qt::Horizontal);

  auto apply = [this](const ScenarioEdit& edit) { applyEdit(edit); };
  connect(controller_, &ControllerPanel::edited, this, apply);
  connect(plant_, &PlantPanel::edited, this, apply);
  connect(stiffness_, &StiffnessPanel::edited, this, apply);
  connect(reference_panel_, &ReferencePanel::edited, this, apply);
  connect(sim_panel_, &SimPanel::edited, this, apply);
  connect(sim_panel_, &SimPanel::speedChanged, this, &MainWindow::setSpeed);
  connect(lessons_, &LessonsPanel::lessonStarted, this, &MainWindow::startLesson);
  connect(table2_, &Table2View::openTable2Requested, this, [this] {
    openStudy(QString::fromStdString(
        (resource_dir() / "studies" / "table2_step_response.json").string()));
  });
}

void MainWindow::buildActions() {
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* open_study = file->addAction(tr("Open &study or scenario…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open study"), QString::fromStdString((resource_dir() / "studies").string()),
        tr("Studies and scenarios (*.json)"));
    if (!path.isEmpty()) openStudy(path);
  });
  open_study->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open s&ession…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                      tr("Sessions (*.vsa.json *.json)"));
    if (!path.isEmpty()) openSession(path);
  });
  recent_menu_ = file->addMenu(tr("&Recent files"));
  file->addSeparator();
  auto* save = file->addAction(tr("&Save session"), this, [this] {
    QString path = session_path_;
    if (path.isEmpty()) {
      path =
          QFileDialog::getSaveFileName(this, tr("Save session"), QStringLiteral("session.vsa.json"),
                                       tr("Sessions (*.vsa.json *.json)"));
    }
    if (!path.isEmpty()) saveSession(path);
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save session &as…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save session"), session_path_,
                                                      tr("Sessions (*.vsa.json *.json)"));
    if (!path.isEmpty()) saveSession(path);
  });
  auto* export_action = file->addAction(tr("&Export plots or data…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export"), QStringLiteral("vsa.png"),
        tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)"));
    if (!path.isEmpty()) exportTo(path);
  });
  export_action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  studies_menu_ = menuBar()->addMenu(tr("S&tudies"));
  connect(studies_menu_, &QMenu::aboutToShow, this, &MainWindow::buildStudiesMenu);
  buildStudiesMenu();

  auto* sim = menuBar()->addMenu(tr("&Run"));
  auto* bar = addToolBar(tr("Run"));
  bar->setObjectName(QStringLiteral("toolbar.run"));
  run_action_ = sim->addAction(tr("Run"), this, &MainWindow::runPause);
  run_action_->setShortcut(Qt::Key_Space);
  run_action_->setToolTip(tr("Run / pause the live simulation (Space)"));
  auto* reset = sim->addAction(tr("Reset"), this, &MainWindow::resetRun);
  reset->setShortcut(Qt::Key_R);
  reset->setToolTip(tr("Back to t = 0 (R)"));
  auto* step = sim->addAction(tr("Step"), this, &MainWindow::singleStep);
  step->setShortcut(Qt::Key_Period);
  step->setToolTip(tr("One output sample (.)"));
  auto* pin = sim->addAction(tr("Pin as reference"), this, &MainWindow::pinReference);
  pin->setShortcut(Qt::Key_P);
  pin->setToolTip(tr("Keep the live run as a dashed reference (P)"));
  auto* autoscale = sim->addAction(tr("Autoscale"), this, [this] {
    for (PlotView* v : {live_, study_view_, xy_}) {
      v->setAutoscale(true);
      v->redraw();
    }
  });
  autoscale->setShortcut(Qt::Key_A);
  for (QAction* a : {run_action_, reset, step, pin, autoscale}) {
    a->setShortcutContext(Qt::WindowShortcut);
    bar->addAction(a);
  }
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Variant: "), bar));
  variant_box_ = new QComboBox(bar);
  variant_box_->setToolTip(tr("The study variant that runs live"));
  variant_box_->setMinimumWidth(160);
  bar->addWidget(variant_box_);
  connect(variant_box_, &QComboBox::activated, this, &MainWindow::selectVariant);

  auto* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
}

void MainWindow::buildStudiesMenu() {
  studies_menu_->clear();
  const QDir dir(QString::fromStdString((resource_dir() / "studies").string()));
  const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    QString label = QFileInfo(f).completeBaseName();
    try {
      const Study s = load_study(path.toStdString());
      if (!s.title.empty())
        label = QStringLiteral("%1 — %2").arg(label, QString::fromStdString(s.title));
    } catch (const std::exception&) {
      label += tr(" (cannot be read)");
    }
    studies_menu_->addAction(label, this, [this, path] { openStudy(path); });
  }
  if (files.isEmpty())
    studies_menu_->addAction(tr("(no studies in %1)").arg(dir.path()))->setEnabled(false);
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recent")).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recent"), recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recent")).toStringList();
  for (const QString& path : recent) {
    recent_menu_->addAction(path, this, [this, path] {
      if (path.endsWith(QStringLiteral(".vsa.json"))) {
        openSession(path);
      } else {
        openStudy(path);
      }
    });
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::showMessage(const QString& message, bool error) {
  last_message_ = message;
  status_message_->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold")
                                       : QString());
  status_message_->setText(message);
  status_message_->setToolTip(message);
  emit messageShown(message);
}

}  // namespace vsa::widgets
