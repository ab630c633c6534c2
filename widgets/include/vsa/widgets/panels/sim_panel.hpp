#pragma once
// Simulation panel: integrator, step, output spacing, duration (these restart the run) and the
// speed of the live run, from slow motion to as fast as possible (this does not), and "record
// every step" (the output step set to the integration step, for the SMC torque's chattering).
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

class QCheckBox;
class QComboBox;

namespace vsa::widgets {

class KeySlider;
class ParamSlider;

class SimPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SimPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);
  void setSpeed(double realtime_factor);
  double speed() const;
  // DOPRI5 with the tolerances of docs/model.md's fast setting.
  static ScenarioEdit fastSetting();
  QComboBox* speedBox() const { return speed_; }
  ParamSlider* duration() const;
  QCheckBox* everyStep() const { return every_step_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);
  void speedChanged(double realtime_factor);

 private:
  void showIntegrator(IntegratorType integrator);

  QComboBox* integrator_ = nullptr;
  QComboBox* speed_ = nullptr;
  KeySlider* dt_ = nullptr;
  KeySlider* output_dt_ = nullptr;
  KeySlider* duration_ = nullptr;
  QCheckBox* every_step_ = nullptr;
  double coarse_output_dt_s_ = 1e-4;  // the output step to go back to when unchecked
};

}  // namespace vsa::widgets
