#pragma once
// Controller panel: law (none / PD / SMC / DOB-SMC), k_p1, k_p2, η1, the observer X with the
// LMI-feasible range of Eq. 18 for the current ξ and Ω drawn on its slider, ξ, Ω, switching
// function and boundary layer, and the PD gains.
#include <QWidget>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

class QComboBox;
class QLabel;
class QVBoxLayout;

namespace vsa::widgets {

class KeySlider;
class ParamSlider;

class ControllerPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ControllerPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);

  ParamSlider* kp1() const;
  ParamSlider* kp2() const;
  ParamSlider* eta1() const;
  ParamSlider* X() const;
  QComboBox* type() const { return type_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  void updateLmiBand();
  void updateEnabled();
  KeySlider* addSlider(std::string_view path);

  QComboBox* type_ = nullptr;
  QComboBox* switching_ = nullptr;
  KeySlider* kp1_ = nullptr;
  KeySlider* kp2_ = nullptr;
  KeySlider* eta1_ = nullptr;
  KeySlider* X_ = nullptr;
  KeySlider* xi_ = nullptr;
  KeySlider* Omega_ = nullptr;
  KeySlider* phi_ = nullptr;
  KeySlider* Kp_ = nullptr;
  KeySlider* Kd_ = nullptr;
  QLabel* lmi_ = nullptr;
  QVBoxLayout* layout_ = nullptr;
  std::vector<KeySlider*> sliders_;  // every gain, for showing and enabling them alike
  Scenario shown_;                   // the scenario last shown, for the sliders' in-use rules
};

}  // namespace vsa::widgets
