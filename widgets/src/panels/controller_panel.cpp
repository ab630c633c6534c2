#include "vsa/widgets/panels/controller_panel.hpp"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>
#include <tuple>

#include "vsa/core/lmi.hpp"
#include "vsa/widgets/panels/key_slider.hpp"

namespace vsa::widgets {

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  layout_ = new QVBoxLayout(this);
  type_ = new QComboBox(this);
  // Short names, so that the box fits a docked panel at 1024×700; the details are tooltips.
  for (const auto& [name, what, type] :
       {std::tuple{tr("Open loop"), tr("No controller: T_pm comes from the input signal"),
                   ControllerType::kNone},
        std::tuple{tr("PD"), tr("Proportional-derivative control of the load angle"),
                   ControllerType::kPd},
        std::tuple{tr("SMC (Eq. 24)"), tr("Sliding-mode control without the observer (Eq. 24)"),
                   ControllerType::kSmc},
        std::tuple{tr("DOB-SMC (Eq. 9–29)"),
                   tr("Sliding-mode control with the LMI disturbance observer (Eq. 9–29)"),
                   ControllerType::kDobSmc}}) {
    type_->addItem(name, static_cast<int>(type));
    type_->setItemData(type_->count() - 1, what, Qt::ToolTipRole);
  }
  type_->setToolTip(tr("Control law of the position motor"));
  layout_->addWidget(type_);
  connect(type_, &QComboBox::activated, this, [this] {
    const auto t = static_cast<ControllerType>(type_->currentData().toInt());
    updateEnabled();
    emit edited({tr("controller = %1").arg(type_->currentText()),
                 [t](Scenario& s) { s.controller.type = t; }, false});
  });

  kp1_ = addSlider("controller.kp1");
  kp2_ = addSlider("controller.kp2");
  eta1_ = addSlider("controller.eta1");
  X_ = addSlider("controller.X");
  lmi_ = new QLabel(this);
  lmi_->setWordWrap(true);
  layout_->addWidget(lmi_);
  xi_ = addSlider("controller.xi");
  Omega_ = addSlider("controller.Omega");
  switching_ = new QComboBox(this);
  switching_->addItem(tr("sgn(s1)"), static_cast<int>(SwitchingFunction::kSign));
  switching_->addItem(tr("sat(s1/φ)"), static_cast<int>(SwitchingFunction::kSat));
  switching_->addItem(tr("tanh(s1/φ)"), static_cast<int>(SwitchingFunction::kTanh));
  switching_->setToolTip(
      tr("Switching function of the sliding-mode term; sat and tanh use the "
         "boundary layer φ"));
  layout_->addWidget(switching_);
  connect(switching_, &QComboBox::activated, this, [this] {
    const auto f = static_cast<SwitchingFunction>(switching_->currentData().toInt());
    updateEnabled();
    emit edited({tr("switching = %1").arg(switching_->currentText()),
                 [f](Scenario& s) { s.controller.switching = f; }, false});
  });
  phi_ = addSlider("controller.boundary_layer");
  Kp_ = addSlider("controller.Kp");
  Kd_ = addSlider("controller.Kd");
  addSlider("controller.model_J_ratio");  // a wrong nominal J, for robustness (lesson 7)
  layout_->addStretch(1);
}

ParamSlider* ControllerPanel::kp1() const {
  return kp1_;
}
ParamSlider* ControllerPanel::kp2() const {
  return kp2_;
}
ParamSlider* ControllerPanel::eta1() const {
  return eta1_;
}
ParamSlider* ControllerPanel::X() const {
  return X_;
}

KeySlider* ControllerPanel::addSlider(std::string_view path) {
  auto* slider = new KeySlider(path, this);
  layout_->addWidget(slider);
  sliders_.push_back(slider);
  connect(slider, &KeySlider::edited, this, [this, slider](const ScenarioEdit& edit) {
    if (slider == xi_ || slider == Omega_) updateLmiBand();
    emit edited(edit);
  });
  return slider;
}

void ControllerPanel::setScenario(const Scenario& s) {
  shown_ = s;
  const ControllerGains& g = s.controller;
  type_->setCurrentIndex(type_->findData(static_cast<int>(g.type)));
  switching_->setCurrentIndex(switching_->findData(static_cast<int>(g.switching)));
  for (KeySlider* slider : sliders_) slider->show(s);
  updateLmiBand();
  updateEnabled();
}

void ControllerPanel::updateLmiBand() {
  const LmiRange r = lmi_feasible_range(xi_->value(), Omega_->value());
  if (!r.feasible) {
    X_->setBand(std::nullopt);
    lmi_->setText(tr("<span style='color:#c0392b'>No X satisfies Eq. 18 for ξ = %1, Ω = %2 "
                     "(needs ξ·Ω ≤ 1)</span>")
                      .arg(xi_->value(), 0, 'g', 3)
                      .arg(Omega_->value(), 0, 'g', 3));
    return;
  }
  const double hi = std::min(r.hi, X_->spec().max);
  X_->setBand(std::make_pair(r.lo, hi));
  lmi_->setText(tr("LMI-feasible X (Eq. 18): %1 … %2").arg(r.lo, 0, 'g', 4).arg(r.hi, 0, 'g', 4));
}

// A slider is enabled while the law chosen in the boxes uses its key (the key's in-use rule).
void ControllerPanel::updateEnabled() {
  Scenario chosen = shown_;
  chosen.controller.type = static_cast<ControllerType>(type_->currentData().toInt());
  chosen.controller.switching = static_cast<SwitchingFunction>(switching_->currentData().toInt());
  for (KeySlider* slider : sliders_) slider->setEnabled(slider->key().in_use(chosen));
  const ControllerType t = chosen.controller.type;
  lmi_->setEnabled(t == ControllerType::kDobSmc);
  switching_->setEnabled(t == ControllerType::kSmc || t == ControllerType::kDobSmc);
}

}  // namespace vsa::widgets
