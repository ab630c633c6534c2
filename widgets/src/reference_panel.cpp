#include "vsa/widgets/reference_panel.hpp"

#include <QComboBox>
#include <QVBoxLayout>

#include "vsa/widgets/param_slider.hpp"

namespace vsa::widgets {

ReferencePanel::ReferencePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  type_ = new QComboBox(this);
  type_->addItem(tr("None"), static_cast<int>(Reference::Type::kNone));
  type_->addItem(tr("Constant"), static_cast<int>(Reference::Type::kConstant));
  type_->addItem(tr("Step at t0"), static_cast<int>(Reference::Type::kStep));
  type_->addItem(tr("Sine (paper: 11π/90·sin(2πt − π/2) + 11π/90)"),
                 static_cast<int>(Reference::Type::kSine));
  type_->setToolTip(tr("Desired load angle θd(t) (Section 4)"));
  layout->addWidget(type_);
  connect(type_, &QComboBox::activated, this, [this] {
    const auto t = static_cast<Reference::Type>(type_->currentData().toInt());
    updateEnabled();
    emit edited({tr("reference: %1").arg(type_->currentText()),
                 [t](Scenario& s) { s.reference.type = t; }, false});
  });

  struct Field {
    ParamSlider** slider;
    ParamSpec spec;
    void (*set)(Reference&, double);
  };
  const Field fields[] = {
      {&amplitude_,
       {QStringLiteral("A_d"), QStringLiteral("rad"), tr("Amplitude of θd (step size for a step)"),
        -1.5, 1.5, false, 4},
       [](Reference& r, double v) { r.amplitude = v; }},
      {&offset_,
       {QStringLiteral("θd0"), QStringLiteral("rad"), tr("Offset of θd (initial value of a step)"),
        -1.5, 1.5, false, 4},
       [](Reference& r, double v) { r.offset = v; }},
      {&frequency_,
       {QStringLiteral("f_d"), QStringLiteral("Hz"), tr("Frequency of the sine reference"), 0.01,
        20.0, true, 3},
       [](Reference& r, double v) { r.frequency_hz = v; }},
      {&t0_,
       {QStringLiteral("t0"), QStringLiteral("s"), tr("Time of the step"), 0.0, 10.0, false, 3},
       [](Reference& r, double v) { r.t0 = v; }},
  };
  for (const Field& f : fields) {
    *f.slider = new ParamSlider(f.spec, this);
    layout->addWidget(*f.slider);
    connect(*f.slider, &ParamSlider::valueChanged, this,
            [this, set = f.set, symbol = f.spec.symbol](double v) {
              emit edited({QStringLiteral("%1 = %2").arg(symbol).arg(v, 0, 'g', 4),
                           [set, v](Scenario& s) { set(s.reference, v); }, false});
            });
  }
  layout->addStretch(1);
}

void ReferencePanel::setScenario(const Scenario& s) {
  type_->setCurrentIndex(type_->findData(static_cast<int>(s.reference.type)));
  amplitude_->setValue(s.reference.amplitude);
  offset_->setValue(s.reference.offset);
  frequency_->setValue(s.reference.frequency_hz);
  t0_->setValue(s.reference.t0);
  updateEnabled();
}

void ReferencePanel::updateEnabled() {
  const auto t = static_cast<Reference::Type>(type_->currentData().toInt());
  amplitude_->setEnabled(t == Reference::Type::kStep || t == Reference::Type::kSine);
  offset_->setEnabled(t != Reference::Type::kNone);
  frequency_->setEnabled(t == Reference::Type::kSine);
  t0_->setEnabled(t == Reference::Type::kStep);
}

}  // namespace vsa::widgets
