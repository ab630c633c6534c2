#pragma once
// The window's docked panels: controller, plant, stiffness, reference and simulation on the left;
// lessons, metrics and Table 2 on the right. Forwards every panel edit to the model and shows the
// scenario the model holds.
#include <QObject>
#include <vector>

#include "vsa/widgets/panels/scenario_edit.hpp"
#include "vsa/workbench/run_result.hpp"
#include "vsa/workbench/workbench.hpp"

class QMainWindow;

namespace vsa::widgets {

class ControllerPanel;
class LessonsPanel;
class MetricsPanel;
class PlantPanel;
class ReferencePanel;
class SimPanel;
class StiffnessPanel;
class Table2View;

class WindowDocks : public QObject {
  Q_OBJECT

 public:
  WindowDocks(workbench::Workbench& model, QMainWindow* window);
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
  // The live run finished: its metrics, and a lesson's explanation when a lesson started it.
  void liveFinished();

 signals:
  void message(const QString& text, bool error);

 private:
  void forward(const ScenarioEdit& edit);

  workbench::Workbench& model_;
  ControllerPanel* controller_ = nullptr;
  PlantPanel* plant_ = nullptr;
  StiffnessPanel* stiffness_ = nullptr;
  ReferencePanel* reference_ = nullptr;
  SimPanel* sim_ = nullptr;
  LessonsPanel* lessons_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  Table2View* table2_ = nullptr;
  bool lesson_pending_ = false;  // reveal the lesson's explanation when its run finishes
};

}  // namespace vsa::widgets
