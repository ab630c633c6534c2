#pragma once
// The workbench window: live plots of the running simulation, the study overlay with the ghost of
// the previous result, docked control panels, lessons and metrics; menus for studies, sessions
// and export.
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <optional>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/scenario_edit.hpp"
#include "vsa/widgets/session.hpp"
#include "vsa/widgets/sim_worker.hpp"
#include "vsa/widgets/study_runner.hpp"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QTabWidget;

namespace vsa::widgets {

class BenchPanel;
class ControllerPanel;
class LessonsPanel;
class MetricsPanel;
class Table2View;
class PlantPanel;
class PlotView;
class ReferencePanel;
class SimPanel;
class StiffnessPanel;
struct Lesson;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  static constexpr int kDrainIntervalMs = 15;  // ≈ 60 redraws per second when drawing is cheap
  ~MainWindow() override;

  // The Figure 7 study, or the default closed-loop scenario when the file is missing.
  void openDefault();
  // A study or plain scenario file. False (with a message, nothing changed) when it can't be read.
  bool openStudy(const QString& path);
  bool openSession(const QString& path);
  bool saveSession(const QString& path);
  // .png/.svg/.pdf: the plots of the shown plot tab; .csv: its data (zoomed range).
  bool exportTo(const QString& path);

  void runPause();
  void resetRun();
  void singleStep();
  void pinReference();
  void setSpeed(double realtime_factor);
  void selectVariant(int index);
  // Applies a panel edit to the live run and every study variant; false (with a message) if
  // invalid.
  bool applyEdit(const ScenarioEdit& edit);

  // State, for the tests and the status bar.
  const Scenario& scenario() const { return scenario_; }
  const Study& study() const { return study_; }
  const QString& studyPath() const { return study_path_; }
  const std::vector<Sample>& liveSamples() const { return live_samples_; }
  const std::vector<RunResult>& studyResults() const { return results_; }
  const std::vector<RunResult>& ghostResults() const { return ghost_; }
  bool hasReference() const { return reference_.has_value(); }
  const QString& lastMessage() const { return last_message_; }
  bool running() const { return worker_.running(); }
  SimWorker& worker() { return worker_; }
  PlotView* livePlot() const { return live_; }
  PlotView* studyPlot() const { return study_view_; }
  BenchPanel* benchPanel() const { return bench_; }
  QTabWidget* tabs() const { return tabs_; }
  ControllerPanel* controllerPanel() const { return controller_; }
  PlantPanel* plantPanel() const { return plant_; }
  StiffnessPanel* stiffnessPanel() const { return stiffness_; }
  SimPanel* simPanel() const { return sim_panel_; }
  LessonsPanel* lessonsPanel() const { return lessons_; }
  MetricsPanel* metricsPanel() const { return metrics_; }
  Table2View* table2View() const { return table2_; }
  QMenu* studiesMenu() const { return studies_menu_; }
  QLabel* readoutLabel() const { return status_readout_; }
  QAction* runAction() const { return run_action_; }
  QMenu* recentMenu() const { return recent_menu_; }
  // Redraws of the live plots since the start and the wall time they took, for the benchmarks.
  long long framesDrawn() const { return frames_; }

 signals:
  void studyResultsChanged();
  void messageShown(const QString& message);

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  void buildDocks();
  void buildActions();
  void buildStudiesMenu();
  void updateRecentMenu();
  void rememberRecent(const QString& path);
  void showMessage(const QString& message, bool error = true);

  void loadStudy(Study study, const QString& path, int variant);
  void loadLive(const Scenario& s);
  void restartLive();
  void drain();
  void rerunStudy();
  void onStudyResults(const std::vector<RunResult>& results);
  void syncPanels();
  void updateRunState();
  void updateMetrics();
  void startLesson(const Lesson& lesson);
  Session currentSession() const;

  SimWorker worker_;
  StudyRunner runner_;
  Study study_;
  QString study_path_;
  int variant_ = 0;
  Scenario scenario_;
  std::vector<Sample> live_samples_;
  std::vector<RunResult> results_, ghost_;
  std::optional<RunResult> reference_;
  QString session_path_;
  QString last_message_;
  long long frames_ = 0;
  bool lesson_pending_ = false;
  bool was_finished_ = false;

  QTimer drain_timer_;
  QTabWidget* tabs_ = nullptr;
  PlotView* live_ = nullptr;
  PlotView* xy_ = nullptr;
  PlotView* study_view_ = nullptr;
  BenchPanel* bench_ = nullptr;  // bench mode against the rig or the virtual rig (hardware/)
  ControllerPanel* controller_ = nullptr;
  PlantPanel* plant_ = nullptr;
  StiffnessPanel* stiffness_ = nullptr;
  ReferencePanel* reference_panel_ = nullptr;
  SimPanel* sim_panel_ = nullptr;
  LessonsPanel* lessons_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  Table2View* table2_ = nullptr;
  QComboBox* variant_box_ = nullptr;
  QLabel* status_time_ = nullptr;
  QLabel* status_message_ = nullptr;
  QLabel* status_readout_ = nullptr;
  QAction* run_action_ = nullptr;
  QMenu* studies_menu_ = nullptr;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace vsa::widgets
