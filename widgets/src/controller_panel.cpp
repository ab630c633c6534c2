#include "vsa/widgets/controller_panel.hpp"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>

#include "vsa/core/lmi.hpp"
#include "vsa/widgets/param_slider.hpp"

namespace vsa::widgets {

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  layout_ = new QVBoxLayout(this);
  type_ = new QComboBox(this);
  type_->addItem(tr("Open loop (T_pm from the input signal)"),
                 static_cast<int>(ControllerType::kNone));
  type_->addItem(tr("PD"), static_cast<int>(ControllerType::kPd));
  type_->addItem(tr("SMC (Eq. 24, no observer)"), static_cast<int>(ControllerType::kSmc));
  type_->addItem(tr("DOB-SMC (observer-based, Eq. 9–29)"),
                 static_cast<int>(ControllerType::kDobSmc));
  type_->setToolTip(tr("Control law of the position motor"));
  layout_->addWidget(type_);
  connect(type_, &QComboBox::activated, this, [this] {
    const auto t = static_cast<ControllerType>(type_->currentData().toInt());
    updateEnabled();
    emit edited({tr("controller = %1").arg(type_->currentText()),
                 [t](Scenario& s) { s.controller.type = t; }, false});
  });

  kp1_ =
      addSlider({QStringLiteral("k_p1"), QStringLiteral("1/s"),
                 tr("Slope of the sliding surface s1 = ė1 + k_p1·e1 (Eq. 21)"), 1.0, 1e4, true, 1},
                [](ControllerGains& g, double v) { g.kp1 = v; });
  kp2_ =
      addSlider({QStringLiteral("k_p2"), QStringLiteral("N·m·s/rad"),
                 tr("Reaching gain on s1 in the desired torque T_a* (Eq. 24)"), 0.1, 1e3, true, 2},
                [](ControllerGains& g, double v) { g.kp2 = v; });
  eta1_ =
      addSlider({QStringLiteral("η1"), QStringLiteral("N·m"),
                 tr("Switching gain η1·sgn(s1) (Eq. 24): larger is more robust, more chattering"),
                 1e-3, 10.0, true, 4},
                [](ControllerGains& g, double v) { g.eta1 = v; });
  X_ = addSlider({QStringLiteral("X"), QString(),
                  tr("Observer gain X of the disturbance observer (Eq. 10, 11); must satisfy the "
                     "LMI of Eq. 18 for ξ and Ω"),
                  0.01, 100.0, true, 3},
                 [](ControllerGains& g, double v) { g.X = v; });
  lmi_ = new QLabel(this);
  lmi_->setWordWrap(true);
  layout_->addWidget(lmi_);
  xi_ = addSlider({QStringLiteral("ξ"), QStringLiteral("kg·m²/s"), tr("Bound ξ ≥ ‖J̇‖ in Eq. 18"),
                   1e-3, 10.0, true, 4},
                  [](ControllerGains& g, double v) { g.xi = v; });
  Omega_ = addSlider({QStringLiteral("Ω"), QString(), tr("Ω of the LMI X + Xᵀ − XᵀJ̇X ≥ Ω (Eq. 18)"),
                      1e-3, 10.0, true, 4},
                     [](ControllerGains& g, double v) { g.Omega = v; });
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
  phi_ = addSlider({QStringLiteral("φ"), QStringLiteral("rad/s"),
                    tr("Boundary layer of sat(s1/φ) or tanh(s1/φ)"), 1e-4, 10.0, true, 4},
                   [](ControllerGains& g, double v) { g.boundary_layer = v; });
  Kp_ = addSlider({QStringLiteral("K_p"), QStringLiteral("N·m/rad"), tr("PD proportional gain"),
                   1.0, 1e4, true, 1},
                  [](ControllerGains& g, double v) { g.Kp = v; });
  Kd_ = addSlider({QStringLiteral("K_d"), QStringLiteral("N·m·s/rad"), tr("PD derivative gain"),
                   0.01, 100.0, true, 3},
                  [](ControllerGains& g, double v) { g.Kd = v; });
  layout_->addStretch(1);
}

ParamSlider* ControllerPanel::addSlider(const ParamSpec& spec,
                                        void (*set)(ControllerGains&, double)) {
  auto* slider = new ParamSlider(spec, this);
  layout_->addWidget(slider);
  connect(slider, &ParamSlider::valueChanged, this, [this, set, symbol = spec.symbol](double v) {
    if (slider_is_lmi(symbol)) updateLmiBand();
    emit edited({QStringLiteral("%1 = %2").arg(symbol).arg(v, 0, 'g', 5),
                 [set, v](Scenario& s) { set(s.controller, v); }, false});
  });
  return slider;
}

bool ControllerPanel::slider_is_lmi(const QString& symbol) {
  return symbol == QStringLiteral("ξ") || symbol == QStringLiteral("Ω");
}

void ControllerPanel::setScenario(const Scenario& s) {
  const ControllerGains& g = s.controller;
  type_->setCurrentIndex(type_->findData(static_cast<int>(g.type)));
  switching_->setCurrentIndex(switching_->findData(static_cast<int>(g.switching)));
  kp1_->setValue(g.kp1);
  kp2_->setValue(g.kp2);
  eta1_->setValue(g.eta1);
  X_->setValue(g.X);
  xi_->setValue(g.xi);
  Omega_->setValue(g.Omega);
  phi_->setValue(g.boundary_layer);
  Kp_->setValue(g.Kp);
  Kd_->setValue(g.Kd);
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

void ControllerPanel::updateEnabled() {
  const auto t = static_cast<ControllerType>(type_->currentData().toInt());
  const bool smc = t == ControllerType::kSmc || t == ControllerType::kDobSmc;
  const bool dob = t == ControllerType::kDobSmc;
  const bool layer =
      static_cast<SwitchingFunction>(switching_->currentData().toInt()) != SwitchingFunction::kSign;
  for (ParamSlider* p : {kp1_, kp2_, eta1_}) p->setEnabled(smc);
  for (ParamSlider* p : {X_, xi_, Omega_}) p->setEnabled(dob);
  lmi_->setEnabled(dob);
  switching_->setEnabled(smc);
  phi_->setEnabled(smc && layer);
  Kp_->setEnabled(t == ControllerType::kPd);
  Kd_->setEnabled(t == ControllerType::kPd);
}

}  // namespace vsa::widgets
