#include "vsa/widgets/panels/param_slider.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "vsa/widgets/panels/band_slider.hpp"
#include "vsa/widgets/panels/number_field.hpp"

namespace vsa::widgets {

namespace {

// A label that never shrinks below its text: the row gives way in the slider, not in the symbol
// or the unit (a docked panel at 1024×700 cut "N·m·s/rad" to "N·m·s/").
QLabel* fixed_label(const QString& text, int min_width, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setMinimumWidth(std::max(min_width, label->fontMetrics().horizontalAdvance(text)));
  label->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
  return label;
}

}  // namespace

ParamSlider::ParamSlider(const ParamSpec& spec, QWidget* parent)
    : QWidget(parent),
      spec_(spec),
      slider_(new BandSlider(this)),
      spin_(new NumberField(this)),
      refusal_(new QLabel(this)) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  auto* row = new QHBoxLayout;
  column->addLayout(row);
  auto* symbol = fixed_label(spec.symbol, 44, this);
  row->addWidget(symbol);
  slider_->setRange(0, kSteps);
  slider_->setMinimumWidth(60);
  row->addWidget(slider_, 1);
  spin_->setStepRange(spec.min, spec.max);
  spin_->setMinimumWidth(84);
  row->addWidget(spin_);
  auto* unit = fixed_label(spec.unit, 58, this);
  row->addWidget(unit);
  refusal_->setObjectName(QStringLiteral("refusal"));
  refusal_->setWordWrap(true);
  refusal_->setStyleSheet(QStringLiteral("color: #c0392b;"));
  refusal_->setVisible(false);
  column->addWidget(refusal_);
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
    shown_ = v;
    refusal_->setVisible(false);
    refusal_->clear();
    emit valueChanged(v);
  });
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) { typed(v); });
  connect(spin_, &NumberField::unreadable, this, [this](const QString& text) {
    refuse(tr("%1: “%2” is not a number").arg(spec_.name, text));
  });
}

void ParamSlider::typed(double v) {
  if (v < spec_.min || v > spec_.max) {
    refuse(tr("%1 = %2 %3 refused: the workbench takes %4 … %5 %3")
               .arg(spec_.name, QString::number(v, 'g', 6), spec_.unit,
                    QString::number(spec_.min, 'g', 6), QString::number(spec_.max, 'g', 6)));
    return;
  }
  slider_->blockSignals(true);
  slider_->setValue(toSlider(v));
  slider_->blockSignals(false);
  shown_ = v;
  refusal_->setVisible(false);
  refusal_->clear();
  emit valueChanged(v);
}

void ParamSlider::refuse(const QString& why) {
  {
    const QSignalBlocker block(spin_);
    spin_->setValue(shown_);
  }
  refusal_->setText(why);
  refusal_->setVisible(true);
  emit refused(why);
}

QString ParamSlider::refusal() const {
  return refusal_->text();
}

double ParamSlider::value() const {
  return spin_->value();
}

void ParamSlider::setValue(double v) {
  const QSignalBlocker a(slider_), b(spin_);
  spin_->setValue(v);
  slider_->setValue(toSlider(v));
  shown_ = v;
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

// The value at a slider position, rounded to the spec's decimals (within [min, max]).
double ParamSlider::fromSlider(int pos) const {
  const double f = static_cast<double>(pos) / kSteps;
  const double v = spec_.log ? spec_.min * std::pow(spec_.max / spec_.min, f)
                             : spec_.min + f * (spec_.max - spec_.min);
  const double scale = std::pow(10.0, spec_.decimals);
  return std::clamp(std::round(v * scale) / scale, spec_.min, spec_.max);
}

}  // namespace vsa::widgets
