#include "vsa/widgets/sweep/sample_scatter.hpp"

#include <cmath>

namespace vsa::widgets {

namespace {

const QColor kInk(60, 60, 60);  // the discs' outline, as the refused and diverged marks

// The range of one coordinate of the samples.
template <typename Get>
QCPRange span(const std::vector<SampleScatter::Sample>& samples, bool& found, Get get) {
  found = !samples.empty();
  if (!found) return {};
  QCPRange r(get(samples.front()), get(samples.front()));
  for (const SampleScatter::Sample& s : samples) r.expand(get(s));
  return r;
}

}  // namespace

SampleScatter::SampleScatter(QCPAxis* key, QCPAxis* value, QCPColorScale* scale)
    : QCPAbstractPlottable(key, value), scale_(scale) {}

const SampleScatter::Sample* SampleScatter::sampleAt(const QPointF& pixel) const {
  const Sample* nearest = nullptr;
  double best = kDiameterPx;
  for (const Sample& s : samples_) {
    const QPointF d = coordsToPixels(s.x, s.y) - pixel;
    const double distance = std::hypot(d.x(), d.y());
    if (distance < best) best = distance, nearest = &s;
  }
  return nearest;
}

double SampleScatter::selectTest(const QPointF& pos, bool onlySelectable, QVariant*) const {
  if (onlySelectable && !selectable()) return -1;
  const Sample* s = sampleAt(pos);
  if (s == nullptr) return -1;
  const QPointF d = coordsToPixels(s->x, s->y) - pos;
  return std::hypot(d.x(), d.y());
}

QCPRange SampleScatter::getKeyRange(bool& foundRange, QCP::SignDomain) const {
  return span(samples_, foundRange, [](const Sample& s) { return s.x; });
}

QCPRange SampleScatter::getValueRange(bool& foundRange, QCP::SignDomain, const QCPRange&) const {
  return span(samples_, foundRange, [](const Sample& s) { return s.y; });
}

QColor SampleScatter::colour(double metric) const {
  QCPColorGradient g = scale_->gradient();  // color() is not const: it caches its table
  if (!std::isfinite(metric)) return g.nanColor();
  return g.color(metric, scale_->dataRange(), scale_->dataScaleType() == QCPAxis::stLogarithmic);
}

void SampleScatter::draw(QCPPainter* painter) {
  applyDefaultAntialiasingHint(painter);
  painter->setPen(QPen(kInk, 1.0));
  const double r = kDiameterPx / 2;
  for (const Sample& s : samples_) {
    painter->setBrush(colour(s.metric));
    painter->drawEllipse(coordsToPixels(s.x, s.y), r, r);
  }
}

void SampleScatter::drawLegendIcon(QCPPainter* painter, const QRectF& rect) const {
  painter->setPen(QPen(kInk, 1.0));
  painter->setBrush(colour(scale_->dataRange().center()));
  painter->drawEllipse(rect.center(), kDiameterPx / 2, kDiameterPx / 2);
}

}  // namespace vsa::widgets
