#pragma once
// The window's docked panels: controller, plant, stiffness, reference and simulation on the left;
// lessons, metrics, Table 2 and the imported logs on the right. Forwards every panel edit to the
// model and shows the scenario the model holds. Keeps the tab titles of the tabbed docks whole, and
// gives the docks their width back when a shrunk window grows again.
#include <QObject>
#include <QString>
#include <functional>
#include <vector>

#include "vsa/widgets/panels/scenario_edit.hpp"
#include "vsa/workbench/run_result.hpp"
#include "vsa/workbench/workbench.hpp"

class QDockWidget;
class QMainWindow;

namespace vsa::widgets {

class ControllerPanel;
class LessonsPanel;
class LogsPanel;
class MetricsPanel;
class PlantPanel;
class ReferencePanel;
class SimPanel;
class StiffnessPanel;
class Table2View;

class WindowDocks : public QObject {
  Q_OBJECT

 public:
  // `may_discard(action)`: whether the user lets the edits and the pin go before a lesson or
  // the Table 2 button opens another study (FileActions::mayDiscard).
  WindowDocks(workbench::Workbench& model, QMainWindow* window,
              std::function<bool(const QString&)> may_discard);
  // The shipped lessons (resources/lessons), or a message why not.
  void loadLessons();

  // A new study: the plant panel's reset restores its values.
  void showStudy();
  // Every panel shows the live scenario (after a load, or after a refused edit).
  void showScenario();
  // After an accepted edit: the plant panel's reset changes its whole table.
  void showEdited();
  void showSpeed();
  void showResults(const std::vector<workbench::RunResult>& runs);
  void showMetrics();
  void showLogs();  // the imported logs, after one was imported, moved or removed
  // The live run finished: its metrics, and a lesson's explanation when a lesson started it.
  void liveFinished();

 signals:
  void message(const QString& text, bool error);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void forward(const ScenarioEdit& edit);
  // The docks tabbed together are never narrower than their whole tab titles.
  void keepTabTitlesWhole(const std::vector<QDockWidget*>& group);
  // Widens the side docks back towards their width at start (never narrows them).
  void growDocksBack(int window_width_px);

  workbench::Workbench& model_;
  QMainWindow* window_;
  QDockWidget* left_ = nullptr;   // the controller dock: the left side's width
  QDockWidget* right_ = nullptr;  // the lessons dock: the right side's width
  std::function<bool(const QString&)> may_discard_;
  ControllerPanel* controller_ = nullptr;
  PlantPanel* plant_ = nullptr;
  StiffnessPanel* stiffness_ = nullptr;
  ReferencePanel* reference_ = nullptr;
  SimPanel* sim_ = nullptr;
  LessonsPanel* lessons_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  Table2View* table2_ = nullptr;
  LogsPanel* logs_ = nullptr;
  bool lesson_pending_ = false;  // reveal the lesson's explanation when its run finishes
};

}  // namespace vsa::widgets
