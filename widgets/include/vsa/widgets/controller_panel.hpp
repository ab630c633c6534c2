#pragma once
// Controller panel: law (none / PD / SMC / DOB-SMC), k_p1, k_p2, η1, the observer X with the
// LMI-feasible range of Eq. 18 for the current ξ and Ω drawn on its slider, ξ, Ω, switching
// function and boundary layer, and the PD gains.
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/scenario_edit.hpp"

class QComboBox;
class QLabel;
class QVBoxLayout;

namespace vsa::widgets {

class ParamSlider;
struct ParamSpec;

class ControllerPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ControllerPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);

  ParamSlider* kp1() const { return kp1_; }
  ParamSlider* kp2() const { return kp2_; }
  ParamSlider* eta1() const { return eta1_; }
  ParamSlider* X() const { return X_; }
  QComboBox* type() const { return type_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  void updateLmiBand();
  void updateEnabled();
  static bool slider_is_lmi(const QString& symbol);
  ParamSlider* addSlider(const ParamSpec& spec, void (*set)(ControllerGains&, double));

  QComboBox* type_ = nullptr;
  QComboBox* switching_ = nullptr;
  ParamSlider* kp1_ = nullptr;
  ParamSlider* kp2_ = nullptr;
  ParamSlider* eta1_ = nullptr;
  ParamSlider* X_ = nullptr;
  ParamSlider* xi_ = nullptr;
  ParamSlider* Omega_ = nullptr;
  ParamSlider* phi_ = nullptr;
  ParamSlider* Kp_ = nullptr;
  ParamSlider* Kd_ = nullptr;
  QLabel* lmi_ = nullptr;
  QVBoxLayout* layout_ = nullptr;
};

}  // namespace vsa::widgets
