#include "vsa/widgets/bench/bench_plot.hpp"

#include <qcustomplot.h>

#include <algorithm>

#include "vsa/widgets/bench/bench_replay.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {

namespace {
constexpr int kMaxSamplesPerDrain = 50000;  // bounds the work of one timer tick

Sample plot_sample(const hw::BenchSample& b, double t0) {
  Sample s;
  s.t = b.rig_time - t0;
  s.theta = b.theta;
  s.omega = b.omega;
  s.theta_pm = b.theta_pm;
  s.omega_pm = b.omega_pm;
  s.K = b.K;
  s.theta_d = b.theta_d;
  s.e1 = b.e1;
  s.s1 = b.s1;
  s.T_pm = b.T_cmd;
  s.T_a = b.T_meas;  // plotted as T_meas
  s.T_d_hat = b.T_d_hat;
  return s;
}
}  // namespace

BenchPlot::BenchPlot() : view_(new PlotView) {
  // T_meas rides in Sample::T_a (the plot column is renamed below): what the rig reports applying.
  view_->setPanels({{"Load angle", {"theta", "theta_d"}},
                    {"Tracking error", {"e1"}},
                    {"Torque", {"T_pm", "T_a", "T_d_hat"}}});
  series_ = view_->addSeries(QString(), SeriesRole::kRun);
  QCustomPlot* cp = view_->customPlot();
  for (int i = 0; i < cp->plottableCount(); ++i) {
    QCPAbstractPlottable* p = cp->plottable(i);
    if (p->name() == QStringLiteral("T_pm")) p->setName(QStringLiteral("T_cmd"));
    if (p->name() == QStringLiteral("T_a")) p->setName(QStringLiteral("T_meas"));
  }
  view_->setTimeRange(0.0, kWindowS);
}

void BenchPlot::clear() {
  view_->removeSeries(SeriesRole::kReference);  // a replayed log's simulation
  window_.clear();
  view_->setSeriesData(series_, std::span<const Sample>());
  view_->setTimeRange(0.0, kWindowS);
  rig_t0_ = 0.0;
  samples_received_ = 0;
  last_sample_ = {};
}

void BenchPlot::drain(hw::BenchLoop& loop) {
  drainFrom(loop);
}

void BenchPlot::drain(hw::OnRigSession& session) {
  drainFrom(session);
}

template <class Source>
void BenchPlot::drainFrom(Source& source) {
  std::vector<Sample> fresh;
  hw::BenchSample b;
  while (static_cast<int>(fresh.size()) < kMaxSamplesPerDrain && source.pop_sample(b)) {
    if (samples_received_ == 0 && fresh.empty()) rig_t0_ = b.rig_time;
    fresh.push_back(plot_sample(b, rig_t0_));
    last_sample_ = b;
  }
  if (fresh.empty()) return;
  samples_received_ += fresh.size();
  window_.insert(window_.end(), fresh.begin(), fresh.end());
  const double now = window_.back().t;
  if (window_.front().t < now - 2.0 * kWindowS) {
    // Keep the last window: one rebuild every kWindowS seconds, appends in between.
    const auto first = std::lower_bound(window_.begin(), window_.end(), now - kWindowS,
                                        [](const Sample& s, double t) { return s.t < t; });
    window_.erase(window_.begin(), first);
    view_->setSeriesData(series_, window_);
  } else {
    view_->appendSeriesData(series_, fresh);
  }
  if (view_->autoscale())
    view_->setTimeRange(std::max(0.0, now - kWindowS), std::max(now, kWindowS));
  view_->redraw();
}

void BenchPlot::showReplay(const BenchReplay& replay) {
  window_ = replay.rig;
  view_->removeSeries(SeriesRole::kReference);
  view_->setSeriesData(series_, replay.rig);
  const int sim_series = view_->addSeries(tr("simulation"), SeriesRole::kReference);
  view_->setSeriesData(sim_series, replay.sim);
  hideEmptySimTraces();
  view_->setAutoscale(true);
  if (!replay.rig.empty()) view_->setTimeRange(replay.rig.front().t, replay.rig.back().t);
  view_->redraw();
}

void BenchPlot::hideEmptySimTraces() {
  // The simulation series has only θ and e1: its other traces (all NaN) leave the legends.
  QCustomPlot* cp = view_->customPlot();
  for (int i = 0; i < cp->plottableCount(); ++i) {
    QCPAbstractPlottable* p = cp->plottable(i);
    const QString name = p->name();
    if (!name.endsWith(tr(" (ref)"))) continue;
    if (name.startsWith(QStringLiteral("θ ")) || name.startsWith(QStringLiteral("e1 "))) continue;
    if (auto* legend =
            qobject_cast<QCPLegend*>(p->keyAxis()->axisRect()->insetLayout()->elementAt(0))) {
      p->removeFromLegend(legend);
    }
  }
}

}  // namespace vsa::widgets
