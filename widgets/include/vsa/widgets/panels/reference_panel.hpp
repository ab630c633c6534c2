#pragma once
// Reference panel: the desired load angle θd(t) — none, constant, step or sine — with amplitude,
// offset, frequency and step time.
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

class QComboBox;

namespace vsa::widgets {

class KeySlider;
class ParamSlider;

class ReferencePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ReferencePanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);
  QComboBox* type() const { return type_; }
  ParamSlider* amplitude() const;

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  void updateEnabled();

  QComboBox* type_ = nullptr;
  KeySlider* amplitude_ = nullptr;
  KeySlider* offset_ = nullptr;
  KeySlider* frequency_ = nullptr;
  KeySlider* t0_ = nullptr;
};

}  // namespace vsa::widgets
