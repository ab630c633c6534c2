#pragma once
// The workbench window: a view of the workbench model (vsa/workbench/workbench.hpp). It composes
// the plot tabs, the run controls, the docked panels, the file menus and the status line, tells
// each of them what the model changed, and forwards what the user does to the model.
#include <QMainWindow>

#include "vsa/workbench/workbench.hpp"

class QDockWidget;
class QTabWidget;

namespace vsa::widgets {

class BenchPanel;
class FileActions;
class MeasurePanel;
class PlotTabs;
class RunControls;
class SignalList;
class StatusLine;
class WindowDocks;

class MainWindow : public QMainWindow, private workbench::WorkbenchObserver {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  workbench::Workbench& model() { return model_; }
  const workbench::Workbench& model() const { return model_; }
  QTabWidget* tabs() const;
  BenchPanel* benchPanel() const;

  // The start-up files (vsa-workbench --session / --study; empty = not given): the session, else
  // the study, else the default study. A file that cannot be opened leaves its error in red in
  // the status bar and the default study opens, fully built; false then.
  bool openAtStart(const QString& study, const QString& session);

 signals:
  // The study's new results are drawn (the Study tab, metrics and Table 2).
  void studyResultsChanged();

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  void study_loaded() override;
  void scenario_loaded() override;
  void scenario_edited() override;
  void live_restarted(bool layout_changed) override;
  void live_finished() override;
  void results_changed() override;
  void reference_pinned() override;
  void logs_changed() override;
  void layout_changed(workbench::PlotArea area) override;
  void speed_changed() override;
  void session_opened() override;
  void file_used(const std::string& path) override;
  void message(const std::string& text, bool error) override;
  void addMeasure();
  void measureShownTab();
  void addSignals();
  void showSignalTarget();  // the shown tab's plot is where the signal list's menu puts signals

  workbench::Workbench model_;  // first: the parts below use it
  PlotTabs* tabs_ = nullptr;
  RunControls* run_ = nullptr;
  WindowDocks* docks_ = nullptr;
  FileActions* files_ = nullptr;
  StatusLine* status_ = nullptr;
  MeasurePanel* measure_ = nullptr;  // the Measure dock: cursors, statistics, spectrum
  QDockWidget* measure_dock_ = nullptr;
  SignalList* signals_ = nullptr;  // the Signals dock: every column, dragged into the plots
};

}  // namespace vsa::widgets
