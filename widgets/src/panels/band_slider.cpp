#include "vsa/widgets/panels/band_slider.hpp"

#include <QPainter>
#include <QStyleOptionSlider>

namespace vsa::widgets {

void BandSlider::paintEvent(QPaintEvent* event) {
  if (band_) {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    const QRect groove =
        style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
    const int x0 = groove.left() + static_cast<int>(band_->first * groove.width());
    const int x1 = groove.left() + static_cast<int>(band_->second * groove.width());
    QPainter p(this);
    p.fillRect(QRect(x0, groove.top(), std::max(1, x1 - x0), groove.height()).adjusted(0, -3, 0, 3),
               QColor(60, 180, 75, 110));
  }
  QSlider::paintEvent(event);
}

}  // namespace vsa::widgets
