#include "vsa/widgets/bench/bench_plot.hpp"

#include <qcustomplot.h>
#include <QHBoxLayout>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "vsa/widgets/bench/bench_replay.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/trigger_bar.hpp"

namespace vsa::widgets {

namespace {
constexpr int kBandAlpha = 150;  // of 255: the envelope is drawn fainter than the raw traces

// T_meas rides in Sample::T_a (the plot column is renamed below): what the rig reports applying.
const std::vector<PlotSpec>& bench_panels() {
  static const std::vector<PlotSpec> panels = {{"Load angle", {"theta", "theta_d"}},
                                               {"Tracking error", {"e1"}},
                                               {"Torque", {"T_pm", "T_a", "T_d_hat"}}};
  return panels;
}

std::vector<double Sample::*> plotted_columns() {
  std::vector<double Sample::*> columns;
  for (const PlotSpec& p : bench_panels()) {
    for (const std::string& y : p.y) columns.push_back(find_sample_column(y)->member);
  }
  return columns;
}
}  // namespace

BenchPlot::BenchPlot()
    : widget_(new QWidget),
      view_(new PlotView),
      whole_session_(new QToolButton),
      trigger_(new TriggerBar(true)),
      history_(plotted_columns()) {
  view_->setPanels(bench_panels());
  series_ = view_->addSeries(QString(), SeriesRole::kRun);
  QCustomPlot* cp = view_->customPlot();
  for (int i = 0; i < cp->plottableCount(); ++i) {
    QCPAbstractPlottable* p = cp->plottable(i);
    if (p->name() == QStringLiteral("T_pm")) p->setName(QStringLiteral("T_cmd"));
    if (p->name() == QStringLiteral("T_a")) p->setName(QStringLiteral("T_meas"));
  }
  view_->setTimeRange(0.0, kWindowS);

  trigger_->setObjectName(QStringLiteral("trigger.bench"));
  whole_session_->setObjectName(QStringLiteral("bench.wholeSession"));
  whole_session_->setText(tr("Whole session"));
  whole_session_->setToolTip(
      tr("Show the whole session (before the last %1 s as its min/max band) instead of the last "
         "%1 s")
          .arg(kWindowS));
  whole_session_->setCheckable(true);
  whole_session_->setAutoRaise(true);
  trigger_->addToFirstRow(whole_session_);
  auto* col = new QVBoxLayout(widget_);
  col->setContentsMargins(0, 0, 0, 0);
  col->setSpacing(0);
  col->addWidget(trigger_);
  col->addWidget(view_, 1);
  QObject::connect(whole_session_, &QToolButton::toggled, view_, [this] {
    view_->setAutoscale(true);
    followLive();
    view_->redraw();
  });
  QObject::connect(trigger_, &TriggerBar::captured, view_, [this] { showCapture(); });
  QObject::connect(trigger_, &TriggerBar::activeChanged, view_, [this] { showRoll(); });
  // The view has just shown or hidden the clicked live trace: its band follows.
  QObject::connect(cp, &QCustomPlot::legendClick, view_, [this] {
    if (history_series_ < 0) return;
    drawHistory();
    view_->redraw();
  });
}

BenchPlot::~BenchPlot() {
  if (widget_->parent() == nullptr) delete widget_;  // never laid out; else its parent owns it
}

Sample BenchPlot::plotSample(const hw::BenchSample& b) const {
  Sample s;
  s.t = b.rig_time - rig_t0_;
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

void BenchPlot::clear() {
  view_->removeSeries(SeriesRole::kReference);  // a replayed log's simulation
  view_->removeSeries(SeriesRole::kGhost);      // the last session's envelope
  history_series_ = -1;
  history_.clear();
  window_.clear();
  view_->setSeriesData(series_, std::span<const Sample>());
  view_->setTimeRange(0.0, kWindowS);
  rig_t0_ = 0.0;
  samples_received_ = 0;
  last_sample_ = {};
  trigger_->restart();  // the new link's time starts at 0 again
}

void BenchPlot::show(const std::vector<Sample>& fresh) {
  if (fresh.empty()) return;
  samples_received_ += fresh.size();
  history_.append(fresh);
  window_.insert(window_.end(), fresh.begin(), fresh.end());
  const double now = window_.back().t;
  if (window_.front().t < now - 2.0 * kWindowS) {
    // Keep the last window raw: one rebuild every kWindowS seconds, with the envelope of what
    // came before it, and appends in between.
    const auto first = std::lower_bound(window_.begin(), window_.end(), now - kWindowS,
                                        [](const Sample& s, double t) { return s.t < t; });
    window_.erase(window_.begin(), first);
    if (!capture_shown_) view_->setSeriesData(series_, window_);
    drawHistory();
  } else if (!capture_shown_) {
    view_->appendSeriesData(series_, fresh);
  }
  trigger_->push(fresh);  // the samples drawn; a capture it completes is shown by showCapture()
  if (view_->autoscale() && !capture_shown_) followLive();
  view_->redraw();
}

void BenchPlot::stateChanged(hw::BenchState before, hw::BenchState now) {
  using hw::BenchState;
  if (now == BenchState::kArmed && before != BenchState::kArmed) {
    trigger_->event(TriggerBar::Source::kArm);
  }
  if (before == BenchState::kArmed && (now == BenchState::kDisarmed || now == BenchState::kError)) {
    trigger_->event(TriggerBar::Source::kDisarm);
  }
  if (now == BenchState::kEStopped && before != BenchState::kEStopped) {
    trigger_->event(TriggerBar::Source::kEStop);
  }
}

void BenchPlot::showCapture() {
  // The capture's own samples: they stay drawn after the raw window has moved past them.
  const TriggeredCapture& c = *trigger_->capture();
  const TriggerSettings& s = c.settings();
  capture_shown_ = true;
  view_->setSeriesData(series_, c.capture());
  const double t0_s = c.trigger_time() - s.pre_fraction * s.window_s;
  view_->setTimeRange(t0_s, t0_s + s.window_s);
  const bool level = trigger_->source() == TriggerBar::Source::kLevel;
  view_->setTriggerMarks(c.trigger_time(), level ? trigger_->columnName() : QString(), s.level);
  view_->redraw();
}

void BenchPlot::showRoll() {
  if (!capture_shown_) return;
  capture_shown_ = false;
  view_->setSeriesData(series_, window_);
  view_->setTriggerMarks(std::nan(""), QString(), 0.0);
  if (view_->autoscale()) followLive();
  view_->redraw();
}

void BenchPlot::drawHistory() {
  const std::vector<PlotSpec>& panels = bench_panels();
  const bool added = history_series_ < 0;
  if (added) history_series_ = view_->addSeries(QString(), SeriesRole::kGhost);
  // Every bucket that starts before the raw samples: the one they start in overlaps them, so no
  // sample falls between the band and the raw traces.
  view_->setSeriesData(history_series_, history_.band(window_.front().t));
  for (std::size_t p = 0; p < panels.size(); ++p) {
    for (std::size_t c = 0; c < panels[p].y.size(); ++c) {
      const QCPAbstractPlottable* live =
          view_->plottable(series_, static_cast<int>(p), static_cast<int>(c));
      QCPAbstractPlottable* band =
          view_->plottable(history_series_, static_cast<int>(p), static_cast<int>(c));
      if (added) {
        QColor colour = live->pen().color();
        colour.setAlpha(kBandAlpha);
        band->setPen(QPen(colour, 1.0));  // width 1: see PlotView::addSeries
      }
      // Zero throughout (hidden by the view) or hidden by the user with its live trace.
      band->setVisible(band->visible() && live->visible());
    }
  }
}

void BenchPlot::followLive() {
  const double start = !history_.empty() ? history_.bucket(0).t0
                       : window_.empty() ? 0.0
                                         : window_.front().t;
  const double now = window_.empty() ? start : window_.back().t;
  const double from = whole_session_->isChecked() ? start : std::max(start, now - kWindowS);
  view_->setTimeRange(from, std::max(now, start + kWindowS));
}

void BenchPlot::showReplay(const BenchReplay& replay) {
  capture_shown_ = false;  // the log is shown, not the live trigger's capture
  view_->setTriggerMarks(std::nan(""), QString(), 0.0);
  window_ = replay.rig;
  view_->removeSeries(SeriesRole::kReference);
  view_->removeSeries(SeriesRole::kGhost);  // the log is drawn whole, raw
  history_series_ = -1;
  history_.clear();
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
