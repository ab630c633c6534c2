// PlotView's autoscale: the value axis fits the data in view, appended in batches as the live run
// streams it, and only the points in view once the user zooms in.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {
namespace {

std::vector<Sample> ramp(double t0, double t1, int n, double slope) {
  std::vector<Sample> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Sample& x = s[static_cast<std::size_t>(i)];
    x.t = t0 + (t1 - t0) * i / (n - 1);
    x.theta = slope * x.t;
  }
  return s;
}

QCPRange value_axis(const PlotView& view) {
  return view.customPlot()->axisRect(0)->axis(QCPAxis::atLeft)->range();
}

// The fitted axis holds [lo, hi] with at most 10 % of their span around it.
void expect_fits(const QCPRange& axis, double lo, double hi) {
  const double pad = 0.1 * (hi - lo);
  EXPECT_LE(axis.lower, lo);
  EXPECT_GE(axis.lower, lo - pad);
  EXPECT_GE(axis.upper, hi);
  EXPECT_LE(axis.upper, hi + pad);
}

class PlotViewAutoscale : public ::testing::Test {
 protected:
  void SetUp() override {
    view_.show();  // a hidden view defers its redraw until shown
    view_.setPanels({PlotSpec{"Angles", {"theta"}, "t"}});
    series_ = view_.addSeries(QString(), SeriesRole::kRun);
  }
  PlotView view_;
  int series_ = 0;
};

TEST_F(PlotViewAutoscale, FitsEveryBatchAppendedAsTheRunStreams) {
  view_.appendSeriesData(series_, ramp(0.0, 1.0, 101, 2.0));  // θ from 0 to 2
  view_.setTimeRange(0.0, 1.0);
  view_.redraw();  // autoscale fits the value axis
  expect_fits(value_axis(view_), 0.0, 2.0);
  view_.appendSeriesData(series_, ramp(1.01, 2.0, 100, -3.0));  // down to −6
  view_.setTimeRange(0.0, 2.0);
  view_.redraw();
  expect_fits(value_axis(view_), -6.0, 2.0);
}

TEST_F(PlotViewAutoscale, ZoomedInItFitsOnlyThePointsInView) {
  view_.setSeriesData(series_, ramp(0.0, 4.0, 401, 1.0));  // θ = t
  view_.setTimeRange(1.0, 2.0);
  view_.redraw();
  expect_fits(value_axis(view_), 1.0, 2.0);
}

TEST_F(PlotViewAutoscale, NewDataReplacesTheOldBoundsAndNaNIsSkipped) {
  view_.setSeriesData(series_, ramp(0.0, 1.0, 11, 100.0));
  std::vector<Sample> small = ramp(0.0, 1.0, 11, 1.0);
  small[5].theta = std::numeric_limits<double>::quiet_NaN();
  view_.setSeriesData(series_, small);
  view_.setTimeRange(0.0, 1.0);
  view_.redraw();
  expect_fits(value_axis(view_), 0.0, 1.0);
}

// Where a trace's points live: moves when its storage is reallocated (and copied).
const void* storage(const QCPAbstractPlottable* p) {
  if (const auto* graph = qobject_cast<const QCPGraph*>(p)) return &*graph->data()->constBegin();
  return &*qobject_cast<const QCPCurve*>(p)->data()->constBegin();
}

// The live run streams into traces reserved for its whole length at restart: no batch may
// reallocate them, or every trace copies its points at the same drain and the GUI thread blocks
// (15–25 ms late in a Figure 7 run before the first batch kept the reserve).
TEST(PlotViewStorage, AReservedTraceTakesTheWholeRunWithoutMovingItsPoints) {
  PlotView view;
  view.show();
  view.setPanels({PlotSpec{"Angles", {"theta"}, "t"}, PlotSpec{"X-Y", {"theta"}, "omega"}});
  const int series = view.addSeries(QString(), SeriesRole::kRun);
  constexpr int kBatches = 50, kBatch = 400;
  view.reserveSeries(series, kBatches * kBatch);
  ASSERT_EQ(view.customPlot()->plottableCount(), 2);
  std::vector<const void*> first;
  for (int b = 0; b < kBatches; ++b) {
    view.appendSeriesData(series, ramp(b, b + 0.999, kBatch, 1.0));
    for (int i = 0; i < 2; ++i) {
      const QCPAbstractPlottable* p = view.customPlot()->plottable(i);
      if (b == 0) {
        first.push_back(storage(p));
      } else {
        ASSERT_EQ(storage(p), first[static_cast<std::size_t>(i)])
            << "trace " << i << ", batch " << b;
      }
    }
  }
  const auto* graph = qobject_cast<const QCPGraph*>(view.customPlot()->plottable(0));
  ASSERT_EQ(graph->data()->size(), kBatches * kBatch);
  EXPECT_EQ(graph->data()->constBegin()->key, 0.0);
  EXPECT_DOUBLE_EQ((graph->data()->constEnd() - 1)->key, kBatches - 1 + 0.999);
  const auto* curve = qobject_cast<const QCPCurve*>(view.customPlot()->plottable(1));
  ASSERT_EQ(curve->data()->size(), kBatches * kBatch);
  EXPECT_EQ((curve->data()->constEnd() - 1)->t, kBatches * kBatch - 1);  // in order, none lost
}

// A panel drawn against a column (an X–Y panel of the free layout) over a store that grows, as the
// live run's does: the curve takes the samples as they come, every n-th once it is long, and
// never holds more than 2 × kCurvePoints points.
TEST(PlotViewStorage, AnXyPanelOfAGrowingStoreFillsAsItGrowsAndStaysBounded) {
  PlotView view;
  view.setPanels({PlotSpec{"Phase", {"omega"}, "theta"}});
  workbench::TraceStore store;
  const int series = view.addSeries(QString(), SeriesRole::kRun);
  view.setSeriesData(series, store);
  auto* curve = static_cast<QCPCurve*>(view.plottable(series, 0, 0));
  const std::size_t total = 5 * PlotView::kCurvePoints + 123;
  std::vector<Sample> all(total);
  for (std::size_t i = 0; i < total; ++i) {
    all[i].t = 1e-4 * static_cast<double>(i);
    all[i].theta = static_cast<double>(i);  // x is the sample's index
    all[i].omega = std::sin(1e-3 * static_cast<double>(i));
  }
  for (std::size_t at = 0; at < total; at += 997) {  // drains of 997 samples
    const std::span<const Sample> batch(all.data() + at, std::min<std::size_t>(997, total - at));
    store.append(batch);
    view.storeGrew(series, batch);
    ASSERT_LE(curve->dataCount(), 2 * PlotView::kCurvePoints);
  }
  // Every n-th sample from the first, n a power of two: here 4 (110 123 samples, ≤ 40 000 points).
  ASSERT_GE(curve->dataCount(), PlotView::kCurvePoints);
  const double step = curve->data()->at(1)->key;
  EXPECT_EQ(step, 4.0);
  int k = 0;
  for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it, ++k) {
    ASSERT_EQ(it->key, step * k) << "point " << k;
    ASSERT_EQ(it->value, all[static_cast<std::size_t>(step) * static_cast<std::size_t>(k)].omega);
  }
  EXPECT_EQ(static_cast<std::size_t>(k), (total + 3) / 4);
}

}  // namespace
}  // namespace vsa::widgets
