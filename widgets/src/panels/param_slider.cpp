#include "vsa/widgets/panels/param_slider.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>
#include <cmath>

#include "vsa/widgets/panels/band_slider.hpp"

namespace vsa::widgets {

ParamSlider::ParamSlider(const ParamSpec& spec, QWidget* parent)
    : QWidget(parent), spec_(spec), slider_(new BandSlider(this)), spin_(new QDoubleSpinBox(this)) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  auto* symbol = new QLabel(spec.symbol, this);
  symbol->setMinimumWidth(44);
  row->addWidget(symbol);
  slider_->setRange(0, kSteps);
  slider_->setMinimumWidth(90);
  row->addWidget(slider_, 1);
  spin_->setDecimals(spec.decimals);
  spin_->setRange(spec.min, spec.max);
  spin_->setSingleStep((spec.max - spec.min) / 100.0);
  spin_->setKeyboardTracking(false);
  spin_->setMinimumWidth(84);
  row->addWidget(spin_);
  auto* unit = new QLabel(spec.unit, this);
  unit->setMinimumWidth(58);
  row->addWidget(unit);
  const QString tip =
      QStringLiteral("<b>%1</b> [%2]<br>%3").arg(spec.symbol, spec.unit, spec.tooltip);
  for (QWidget* w : {static_cast<QWidget*>(symbol), static_cast<QWidget*>(slider_),
                     static_cast<QWidget*>(spin_), static_cast<QWidget*>(unit)}) {
    w->setToolTip(tip);
  }

  connect(slider_, &QSlider::valueChanged, this, [this](int pos) {
    const double v = fromSlider(pos);
    spin_->blockSignals(true);
    spin_->setValue(v);
    spin_->blockSignals(false);
    emit valueChanged(spin_->value());
  });
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    slider_->blockSignals(true);
    slider_->setValue(toSlider(v));
    slider_->blockSignals(false);
    emit valueChanged(v);
  });
}

double ParamSlider::value() const {
  return spin_->value();
}

void ParamSlider::setValue(double v) {
  const QSignalBlocker a(slider_), b(spin_);
  spin_->setValue(v);
  slider_->setValue(toSlider(v));
}

void ParamSlider::setSliderPosition(int position) {
  slider_->setValue(position);
}

int ParamSlider::sliderPosition() const {
  return slider_->value();
}

void ParamSlider::setBand(std::optional<std::pair<double, double>> band) {
  band_ = band;
  if (!band) {
    slider_->setBand(std::nullopt);
    slider_->setToolTip(spin_->toolTip());
    return;
  }
  const double lo = static_cast<double>(toSlider(band->first)) / kSteps;
  const double hi = static_cast<double>(toSlider(band->second)) / kSteps;
  slider_->setBand(std::make_pair(lo, hi));
  slider_->setToolTip(spin_->toolTip() + tr("<br>Green band: allowed range %1 … %2")
                                             .arg(band->first, 0, 'g', 4)
                                             .arg(band->second, 0, 'g', 4));
}

std::optional<std::pair<double, double>> ParamSlider::band() const {
  return band_;
}

int ParamSlider::toSlider(double v) const {
  double f = 0.0;
  if (spec_.log) {
    f = std::log(std::max(v, spec_.min) / spec_.min) / std::log(spec_.max / spec_.min);
  } else {
    f = (v - spec_.min) / (spec_.max - spec_.min);
  }
  return static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps));
}

double ParamSlider::fromSlider(int pos) const {
  const double f = static_cast<double>(pos) / kSteps;
  if (spec_.log) return spec_.min * std::pow(spec_.max / spec_.min, f);
  return spec_.min + f * (spec_.max - spec_.min);
}

}  // namespace vsa::widgets
