#include "vsa/widgets/window/plot_tabs.hpp"

#include <qcustomplot.h>
#include <QFileInfo>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>

#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/frequency/frequency_tab.hpp"
#include "vsa/widgets/plots/plot_style.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/study_figure.hpp"
#include "vsa/widgets/plots/trigger_bar.hpp"
#include "vsa/widgets/sweep/sweep_tab.hpp"

namespace vsa::widgets {

PlotTabs::PlotTabs(workbench::Workbench& model, QWidget* parent)
    : QTabWidget(parent), model_(model) {
  setObjectName(QStringLiteral("tabs.plots"));
  live_page_ = new QWidget(this);
  live_trigger_ = new TriggerBar(false, live_page_);
  live_trigger_->setObjectName(QStringLiteral("trigger.live"));
  live_ = new PlotView(live_page_);
  live_->setObjectName(QStringLiteral("plot.live"));
  auto* live_layout = new QVBoxLayout(live_page_);
  live_layout->setContentsMargins(0, 0, 0, 0);
  live_layout->setSpacing(0);
  live_layout->addWidget(live_trigger_);
  live_layout->addWidget(live_, 1);
  connect(live_trigger_, &TriggerBar::captured, this, &PlotTabs::showLiveCapture);
  connect(live_trigger_, &TriggerBar::activeChanged, this, &PlotTabs::showLiveRoll);
  study_ = new PlotView(this);
  study_->setObjectName(QStringLiteral("plot.study"));
  xy_ = new PlotView(this);
  xy_->setObjectName(QStringLiteral("plot.xy"));
  addTab(live_page_, tr("Live"));
  addTab(study_, tr("Study (all variants)"));
  addTab(xy_, tr("X–Y: torque against deflection"));
  bench_ = new BenchPanel(this);
  addTab(bench_, tr("Bench (rig)"));
  // Last: the saved sessions' tab indices keep naming the tabs they named.
  frequency_ = new FrequencyTab(model_, this);
  addTab(frequency_, tr("Frequency"));
  connect(frequency_, &FrequencyTab::message, this, &PlotTabs::message);
  sweep_ = new SweepTab(model_, this);
  addTab(sweep_, tr("Sweep"));
  connect(sweep_, &SweepTab::message, this, &PlotTabs::message);
  connect(sweep_, &SweepTab::showLive, this, [this] { setCurrentWidget(live_page_); });
  // Each torque against the deflection that makes it (Eq. 1): the mechanism's T_vs = ∫K dθ against
  // θ, the transmission's T_a = K_a(θ_pm − θ) + … against θ_pm − θ.
  xy_->setPanels({PlotSpec{"T_vs (mechanism)", {"T_vs"}, "theta"},
                  PlotSpec{"T_a (transmission)", {"T_a"}, "theta_pm-theta"}});
  for (PlotView* v : {live_, study_}) connect(v, &PlotView::readout, this, &PlotTabs::readout);
  // The free layout: the views ask, the model edits (or refuses, with a message), and
  // layoutChanged lays the view out again.
  for (const auto& [view, area] : {std::pair{live_, workbench::PlotArea::kLive},
                                   std::pair{study_, workbench::PlotArea::kStudy}}) {
    view->setLayoutEditable(true);
    connect(view, &PlotView::layoutEditRequested, this,
            [this, a = area](const workbench::LayoutEdit& e) { model_.edit_layout(a, e); });
    connect(view, &PlotView::layoutResetRequested, this,
            [this, a = area] { model_.reset_layout(a); });
  }
  connect(&drain_timer_, &QTimer::timeout, this, &PlotTabs::drain);
  drain_timer_.start(kDrainIntervalMs);
}

void PlotTabs::showStudy() {
  show_study(*study_, model_.document().study(), model_.layout(workbench::PlotArea::kStudy), {});
  study_->setTimeRange(0.0, model_.scenario().sim.duration);
  study_->redraw();
}

void PlotTabs::showStudyTab() {
  setCurrentWidget(study_);
}

void PlotTabs::showResults(const std::vector<workbench::RunResult>& runs) {
  const auto range = study_->timeRange();
  const bool zoomed = !study_->autoscale();
  show_study(*study_, model_.document().study(), model_.layout(workbench::PlotArea::kStudy), runs);
  for (const workbench::RunResult& g : model_.document().ghost()) {  // faint, under the new one
    const int i = study_->addSeries(QString::fromStdString(g.label), SeriesRole::kGhost);
    study_->setSeriesData(i, g.samples);
  }
  // Imported logs beside the runs, each in a colour after the variants', at its offset.
  int colour = static_cast<int>(runs.size());
  for (const workbench::LogOverlay& o : model_.logs()) {
    const int i =
        study_->addSeries(QString::fromStdString(o.log.label), SeriesRole::kRun, colour++);
    study_->setSeriesData(i, o.log.samples);
    study_->setSeriesOffset(i, o.offset_s);
  }
  if (zoomed) study_->zoomTime(range.first, range.second);  // the user's zoom stays
  study_->redraw();
}

void PlotTabs::restartLive(bool layout_changed) {
  const Scenario& s = model_.scenario();
  if (layout_changed || !live_->panelCount()) {
    live_->setPanels(model_.layout(workbench::PlotArea::kLive));
  }
  xy_->clearSeries();
  fillLive();
  constexpr double kMaxXyPoints = 100000.0;
  const double expected = s.sim.duration / s.sim.output_dt + 2.0;
  xy_stride_ = static_cast<std::size_t>(std::max(1.0, std::ceil(expected / kMaxXyPoints)));
  xy_seen_ = 0;
  xy_->reserveSeries(xy_->addSeries(QString(), SeriesRole::kRun),
                     static_cast<int>(std::ceil(expected / static_cast<double>(xy_stride_))));
  live_->setTimeRange(0.0, s.sim.duration);
  live_t_s_ = 0.0;
  live_trigger_->restart();  // the new run's time starts at 0 again
  live_->setAutoscale(true);
  xy_->setAutoscale(true);
  showReference();
  xy_->redraw();
}

void PlotTabs::fillLive() {
  // The Live tab draws from the model's store (its window, or the envelope per pixel column): a
  // run recorded at every step does not grow the plot. The X–Y curves hold every n-th sample,
  // at most 100 000 points per curve (2.4 MB; reserved, so a drain never copies them).
  live_->clearSeries();
  live_->setSeriesData(live_->addSeries(QString(), SeriesRole::kRun), model_.live_samples());
  // The imported logs, each in one colour with a line style per column, at its offset.
  int colour = 1;
  for (const workbench::LogOverlay& o : model_.logs()) {
    const int i = live_->addSeries(QString::fromStdString(o.log.label), SeriesRole::kRun, colour++);
    live_->setSeriesData(i, o.log.samples);
    live_->setSeriesOffset(i, o.offset_s);
  }
}

void PlotTabs::relayoutLive() {
  const auto range = live_->timeRange();
  const bool zoomed = !live_->autoscale();
  live_->setPanels(model_.layout(workbench::PlotArea::kLive));
  fillLive();
  live_->setTimeRange(0.0, std::max(model_.scenario().sim.duration, live_t_s_));
  if (live_trigger_->active() && live_trigger_->capture()->captures() > 0) {
    showLiveCapture();
  } else if (zoomed) {
    live_->zoomTime(range.first, range.second);  // the user's zoom stays
  }
  showReference();
}

void PlotTabs::layoutChanged(workbench::PlotArea area) {
  if (area == workbench::PlotArea::kLive) {
    relayoutLive();
  } else {
    showResults(model_.document().results());
  }
}

void PlotTabs::logsChanged() {
  showResults(model_.document().results());
  relayoutLive();
}

std::optional<workbench::PlotArea> PlotTabs::shownArea() const {
  if (currentWidget() == live_page_) return workbench::PlotArea::kLive;
  if (currentWidget() == study_) return workbench::PlotArea::kStudy;
  return std::nullopt;
}

void PlotTabs::showReference() {
  for (PlotView* v : {live_, xy_}) {
    v->removeSeries(SeriesRole::kReference);
    if (const auto& reference = model_.document().reference()) {
      const int ref = v->addSeries(tr("ref"), SeriesRole::kReference);
      v->setSeriesData(ref, reference->samples);
    }
    v->redraw();
  }
}

PlotView* PlotTabs::measurableView() const {
  if (currentWidget() == live_page_) return live_;
  if (currentWidget() == study_) return study_;
  return nullptr;
}

void PlotTabs::scenarioChanged() {
  frequency_->scenarioChanged();
}

void PlotTabs::autoscale() {
  for (PlotView* v : {live_, study_, xy_}) {
    v->setAutoscale(true);
    v->redraw();
  }
}

void PlotTabs::drain() {
  const std::span<const Sample> batch = model_.drain();
  emit drained();
  // Run shows the whole run again, whatever the user zoomed into before.
  const bool running = model_.run_state() == workbench::RunState::kRunning;
  if (running && !live_running_) {
    live_->setAutoscale(true);
    xy_->setAutoscale(true);
  }
  live_running_ = running;
  if (batch.empty()) return;
  live_->storeGrew(0, batch);
  appendXy(batch);
  const double t = batch.back().t;
  live_t_s_ = t;
  // The samples drawn are the ones the trigger watches; a capture is shown by showLiveCapture().
  live_trigger_->push(batch);
  const bool sweep = live_trigger_->active() && live_trigger_->capture()->captures() > 0;
  if (!sweep && t > live_->timeRange().second && live_->autoscale()) live_->setTimeRange(0.0, t);
  live_->redraw();
  xy_->redraw();
  ++frames_;
  // Back off when a redraw is expensive, so drawing never takes more than about half of the GUI
  // thread (the event loop stays responsive and the simulation keeps its core).
  const double cost_ms = live_->customPlot()->replotTime(false);
  drain_timer_.setInterval(std::clamp(static_cast<int>(2.0 * cost_ms), kDrainIntervalMs, 100));
  emit timeShown(t);
}

void PlotTabs::appendXy(std::span<const Sample> batch) {
  xy_points_.clear();
  for (const Sample& x : batch) {
    if (xy_seen_++ % xy_stride_ == 0) xy_points_.push_back(x);
  }
  xy_->appendSeriesData(0, xy_points_);
}

void PlotTabs::showLiveCapture() {
  // The run's store holds every sample, so the window drawn from it is the capture itself.
  const TriggeredCapture& c = *live_trigger_->capture();
  const TriggerSettings& s = c.settings();
  const double t0_s = c.trigger_time() - s.pre_fraction * s.window_s;
  live_->setTimeRange(t0_s, t0_s + s.window_s);
  live_->setTriggerMarks(c.trigger_time(), live_trigger_->columnName(), s.level);
  live_->redraw();
}

void PlotTabs::showLiveRoll() {
  live_->setTriggerMarks(std::nan(""), QString(), 0.0);
  live_->setTimeRange(0.0, std::max(model_.scenario().sim.duration, live_t_s_));
  live_->redraw();
}

bool PlotTabs::exportTo(const QString& path) {
  if (currentWidget() == sweep_) return sweep_->exportCsv(path);
  if (currentWidget() == frequency_) {
    if (QFileInfo(path).suffix().toLower() == QStringLiteral("csv")) {
      return frequency_->exportCsv(path);
    }
    QString error;
    if (!export_plot(frequency_->plot(), path, frequency_->plot()->width(),
                     frequency_->plot()->height(), 2.0, &error)) {
      emit message(error, true);
      return false;
    }
    emit message(tr("Exported the plots to %1").arg(path), false);
    return true;
  }
  auto* view = currentWidget() == live_page_ ? live_ : qobject_cast<PlotView*>(currentWidget());
  if (view == nullptr) {
    emit message(
        tr("Export works on the Live, Study, X–Y, Frequency and Sweep tabs (the bench panel "
           "logs to CSV)"),
        true);
    return false;
  }
  if (QFileInfo(path).suffix().toLower() == QStringLiteral("csv")) {
    try {
      const auto [t0, t1] = view->timeRange();
      model_.write_csv(path.toStdString(), view == study_, t0, t1);
    } catch (const std::exception& e) {
      emit message(QString::fromUtf8(e.what()), true);
      return false;
    }
    emit message(tr("Exported the data to %1").arg(path), false);
    return true;
  }
  QString error;
  if (!view->exportImage(path, &error)) {
    emit message(error, true);
    return false;
  }
  emit message(tr("Exported the plots to %1").arg(path), false);
  return true;
}

}  // namespace vsa::widgets
