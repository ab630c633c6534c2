#pragma once
// The Monte Carlo samples of the Sweep tab: one disc per sampled point at its key values, filled
// with the colour scale's colour of its metric (the gradient's NaN colour without one). A colour
// map would smear scattered points onto cells they do not fill, and a QCPGraph has one brush for
// all of its points.
#include <qcustomplot.h>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace vsa::widgets {

class SampleScatter : public QCPAbstractPlottable {
 public:
  static constexpr double kDiameterPx = 9.0;

  struct Sample {
    std::size_t point = 0;  // the sweep's point index
    double x = 0.0;
    double y = 0.0;
    double metric = std::numeric_limits<double>::quiet_NaN();  // NaN: refused, diverged or absent
  };

  SampleScatter(QCPAxis* key, QCPAxis* value, QCPColorScale* scale);

  void setSamples(std::vector<Sample> samples) { samples_ = std::move(samples); }
  const std::vector<Sample>& samples() const { return samples_; }
  // The sample drawn under the pixel (the nearest within a disc's diameter), if any.
  const Sample* sampleAt(const QPointF& pixel) const;

  double selectTest(const QPointF& pos, bool onlySelectable,
                    QVariant* details = nullptr) const override;
  QCPRange getKeyRange(bool& foundRange, QCP::SignDomain inSignDomain = QCP::sdBoth) const override;
  QCPRange getValueRange(bool& foundRange, QCP::SignDomain inSignDomain = QCP::sdBoth,
                         const QCPRange& inKeyRange = QCPRange()) const override;

 protected:
  void draw(QCPPainter* painter) override;
  void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override;

 private:
  QColor colour(double metric) const;

  QCPColorScale* scale_;
  std::vector<Sample> samples_;
};

}  // namespace vsa::widgets
