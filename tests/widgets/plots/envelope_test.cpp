// A run recorded at every step, drawn from its TraceStore: a torque switching every 1 µs sample
// (4 M samples, as the Figure 7 study's SMC torque recorded at every step) is drawn at full view
// as a band, min −1 and max +1 in every pixel column, from at most two points per column; zoomed
// in with the mouse wheel to about a millisecond the plot holds the raw samples themselves.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QApplication>
#include <QWheelEvent>
#include <map>
#include <vector>

#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {
namespace {

constexpr std::size_t kSamples = 4'000'000;
constexpr double kStep_s = 1e-6;

double torque(std::size_t i) {
  return (i % 2) != 0 ? 1.0 : -1.0;
}

// Built once for the suite: 576 MB of samples, spilled to the store's temporary file.
const workbench::TraceStore& chattering() {
  static const workbench::TraceStore store = [] {
    workbench::TraceStore s;
    Sample x;
    for (std::size_t i = 0; i < kSamples; ++i) {
      x.t = static_cast<double>(i) * kStep_s;
      x.T_pm = torque(i);
      s.append(x);
    }
    return s;
  }();
  return store;
}

class Envelope : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(chattering().spilled());
    view_.resize(1000, 400);
    view_.setPanels({PlotSpec{"Torque", {"T_pm"}, "t"}});
    view_.addSeries(QString(), SeriesRole::kRun);
    view_.setSeriesData(0, chattering());
    view_.setTimeRange(0.0, chattering().back().t);
    view_.show();
    frame();
  }
  void frame() {
    view_.redraw();
    view_.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  QCPGraph* graph() const { return static_cast<QCPGraph*>(view_.plottable(0, 0, 0)); }
  QCPAxis* time_axis() const { return view_.axisRect(0)->axis(QCPAxis::atBottom); }

  PlotView view_;
};

TEST_F(Envelope, AChatteringTorqueAtFullViewIsABandInEveryPixelColumn) {
  const QRect area = view_.axisRect(0)->rect();
  // At most two points (min, max) per column: 4 M samples are not copied into the plot.
  EXPECT_LE(graph()->dataCount(), 2 * area.width() + 2);
  std::map<int, std::pair<double, double>> columns;  // pixel → drawn min, max
  for (auto it = graph()->data()->constBegin(); it != graph()->data()->constEnd(); ++it) {
    const int px = static_cast<int>(std::floor(time_axis()->coordToPixel(it->key)));
    auto [c, fresh] = columns.try_emplace(px, it->value, it->value);
    c->second.first = std::min(c->second.first, it->value);
    c->second.second = std::max(c->second.second, it->value);
  }
  int band = 0;
  for (int px = area.left(); px < area.right(); ++px) {
    const auto c = columns.find(px);
    if (c != columns.end() && c->second.first == -1.0 && c->second.second == 1.0) ++band;
  }
  EXPECT_GE(band, area.width() - 2) << "of " << area.width() << " columns";
  // Autoscale holds the band.
  const QCPRange values = view_.axisRect(0)->axis(QCPAxis::atLeft)->range();
  EXPECT_LT(values.lower, -1.0);
  EXPECT_GT(values.upper, 1.0);
}

TEST_F(Envelope, ZoomedWithTheWheelToAMillisecondThePlotHoldsTheRawSamples) {
  QWidget* canvas = view_.customPlot();
  const QPointF centre = QRectF(view_.axisRect(0)->rect()).center();
  while (time_axis()->range().size() > 1.5e-3) {
    QWheelEvent wheel(centre, canvas->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    QApplication::processEvents();
  }
  frame();
  const QCPRange range = time_axis()->range();
  ASSERT_FALSE(view_.autoscale());  // the user's zoom
  // Every sample in view, one beyond each edge, exactly as recorded.
  const std::size_t first = chattering().lower_bound(range.lower) - 1;
  const std::size_t last = chattering().lower_bound(range.upper) + 1;
  ASSERT_EQ(graph()->dataCount(), static_cast<int>(last - first));
  std::size_t i = first;
  for (auto it = graph()->data()->constBegin(); it != graph()->data()->constEnd(); ++it, ++i) {
    ASSERT_EQ(it->key, static_cast<double>(i) * kStep_s) << "point " << i - first;
    ASSERT_EQ(it->value, torque(i)) << "point " << i - first;
  }
  // The read-out reads what is drawn.
  EXPECT_TRUE(view_.readoutAt(0, range.center()).contains(QStringLiteral("T_pm = ")));
}

}  // namespace
}  // namespace vsa::widgets
