#pragma once
// The Run menu and toolbar: run / pause, reset, step, pin as reference, autoscale, and the study
// variant that runs live. Forwards to the model; shows its run state.
#include <QObject>

#include "vsa/workbench/workbench.hpp"

class QAction;
class QComboBox;
class QMainWindow;

namespace vsa::widgets {

class RunControls : public QObject {
  Q_OBJECT

 public:
  RunControls(workbench::Workbench& model, QMainWindow* window);

  // The open study's variants, the live one selected.
  void showVariants();
  // The live variant selected (another variant was loaded).
  void showSelectedVariant();
  // Run, Pause or Resume on the run action.
  void showRunState();
  // Step advances one output sample: its tooltip says how long that is.
  void showOutputStep(double output_dt_s);

 signals:
  void autoscaleRequested();
  // Run / pause, Reset or Step was pressed (an error about the previous run is answered).
  void runCommanded();

 private:
  workbench::Workbench& model_;
  QAction* run_ = nullptr;
  QAction* step_ = nullptr;
  QComboBox* variants_ = nullptr;
};

}  // namespace vsa::widgets
