#pragma once
// Simulation panel: integrator, step, output spacing, duration (these restart the run) and the
// speed of the live run, from slow motion to as fast as possible (this does not).
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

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

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);
  void speedChanged(double realtime_factor);

 private:
  QComboBox* integrator_ = nullptr;
  QComboBox* speed_ = nullptr;
  KeySlider* dt_ = nullptr;
  KeySlider* output_dt_ = nullptr;
  KeySlider* duration_ = nullptr;
};

}  // namespace vsa::widgets
