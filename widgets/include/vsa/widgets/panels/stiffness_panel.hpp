#pragma once
// Stiffness panel: the mode of K (constant / sine in time / the cam mechanism of Eq. 2 / a table),
// sliders for K0, amplitude and frequency, the table's points, and a preview of K(t) or K(θ).
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

class QComboBox;
class QCustomPlot;

namespace vsa::widgets {

class KeySlider;
class ParamSlider;
class StiffnessTableEditor;

class StiffnessPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StiffnessPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);

  QComboBox* mode() const { return mode_; }
  ParamSlider* K0() const;
  ParamSlider* amplitude() const;
  ParamSlider* frequency() const;
  QCustomPlot* preview() const { return preview_; }
  StiffnessTableEditor* tableEditor() const { return table_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  StiffnessMode currentMode() const;
  StiffnessProfile profileFromControls() const;
  void emitProfile(const QString& what);
  void updatePreview();
  void updateEnabled();

  QComboBox* mode_ = nullptr;
  KeySlider* K0_ = nullptr;
  KeySlider* amplitude_ = nullptr;
  KeySlider* frequency_ = nullptr;
  QCustomPlot* preview_ = nullptr;
  StiffnessTableEditor* table_ = nullptr;
  StiffnessTable table_points_;  // the table mode's points, as last accepted by the editor
  StiffnessProfile loaded_ = StiffnessProfile::constant(100.0);  // the profile shown
  double duration_ = 4.0;
};

}  // namespace vsa::widgets
