#include "vsa/widgets/panels/reference_panel.hpp"

#include <QComboBox>
#include <QVBoxLayout>
#include <utility>

#include "vsa/widgets/panels/key_slider.hpp"

namespace vsa::widgets {

ReferencePanel::ReferencePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  type_ = new QComboBox(this);
  type_->addItem(tr("None"), static_cast<int>(Reference::Type::kNone));
  type_->addItem(tr("Constant"), static_cast<int>(Reference::Type::kConstant));
  type_->addItem(tr("Step at t0"), static_cast<int>(Reference::Type::kStep));
  type_->addItem(tr("Sine"), static_cast<int>(Reference::Type::kSine));
  type_->setItemData(type_->count() - 1,
                     tr("A_d·sin(2π·f_d·t + φ_d) + θd0; the paper's is "
                        "11π/90·sin(2πt − π/2) + 11π/90"),
                     Qt::ToolTipRole);
  type_->setToolTip(tr("Desired load angle θd(t) (Section 4)"));
  layout->addWidget(type_);
  connect(type_, &QComboBox::activated, this, [this] {
    const auto t = static_cast<Reference::Type>(type_->currentData().toInt());
    updateEnabled();
    emit edited({tr("reference: %1").arg(type_->currentText()),
                 [t](Scenario& s) { s.reference.type = t; }, false});
  });

  for (auto [slider, path] : {std::pair{&amplitude_, "reference.amplitude"},
                              {&offset_, "reference.offset"},
                              {&frequency_, "reference.frequency_hz"},
                              {&t0_, "reference.t0"}}) {
    *slider = new KeySlider(path, this);
    layout->addWidget(*slider);
    connect(*slider, &KeySlider::edited, this, &ReferencePanel::edited);
  }
  layout->addStretch(1);
}

ParamSlider* ReferencePanel::amplitude() const {
  return amplitude_;
}

void ReferencePanel::setScenario(const Scenario& s) {
  type_->setCurrentIndex(type_->findData(static_cast<int>(s.reference.type)));
  for (KeySlider* slider : {amplitude_, offset_, frequency_, t0_}) {
    slider->setValue(slider->key().get(s));
  }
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
