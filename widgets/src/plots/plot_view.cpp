#include "vsa/widgets/plots/plot_view.hpp"

#include <qcustomplot.h>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/plots/plot_style.hpp"
#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

PlotView::PlotView(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  plot_->setAutoAddPlottableToLegend(false);
  // Any zoom or pan by the user ends autoscale; a double click brings it back.
  connect(plot_, &QCustomPlot::mousePress, this, [this] { autoscale_ = false; });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this] { autoscale_ = false; });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    setAutoscale(true);
    redraw();
  });
  connect(plot_, &QCustomPlot::mouseMove, this, &PlotView::onMouseMove);
  applyPalette();
}

void PlotView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) redraw();
}

void PlotView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::PaletteChange) applyPalette();
  QWidget::changeEvent(event);
}

void PlotView::applyPalette() {
  // Follow the system light/dark palette: background, axes, grid and legends.
  plot_->setBackground(palette().color(QPalette::Base));
  for (const Panel& p : panels_) style_panel(p.rect, p.cursor, palette());
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::onMouseMove(QMouseEvent* event) {
  const QPointF pos = event->position();
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    if (!p.time_axis || !p.rect->rect().contains(pos.toPoint())) continue;
    const double t = p.rect->axis(QCPAxis::atBottom)->pixelToCoord(pos.x());
    setCursor(t);
    emit readout(readoutAt(static_cast<int>(i), t));
    return;
  }
}

void PlotView::setCursor(double t) {
  for (const Panel& p : panels_) {
    if (p.cursor == nullptr) continue;
    p.cursor->setVisible(std::isfinite(t));
    if (!std::isfinite(t)) continue;
    p.cursor->point1->setCoords(t, 0.0);
    p.cursor->point2->setCoords(t, 1.0);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString PlotView::readoutAt(int panel, double t) const {
  const std::size_t pi = static_cast<std::size_t>(panel);
  if (pi >= panels_.size() || !panels_[pi].time_axis) return {};
  QStringList parts;
  for (const Series& s : series_) {
    if (s.role == SeriesRole::kGhost) continue;
    for (const Trace& trace : s.traces[pi]) {
      const auto* graph = static_cast<const QCPGraph*>(trace.plottable);
      const auto it = graph->data()->findBegin(t, false);
      if (it == graph->data()->constEnd()) continue;
      parts << QStringLiteral("%1 = %2").arg(graph->name()).arg(it->value, 0, 'g', 4);
    }
  }
  if (parts.isEmpty()) return {};
  const SampleColumn* y =
      panels_[pi].spec.y.empty() ? nullptr : find_sample_column(panels_[pi].spec.y.front());
  return QStringLiteral("t = %1 s │ %2%3")
      .arg(t, 0, 'f', 4)
      .arg(parts.join(QStringLiteral(", ")))
      .arg(y != nullptr ? QStringLiteral(" [%1]").arg(utf8(y->unit)) : QString());
}

void PlotView::setPanels(const std::vector<PlotSpec>& panels) {
  clearSeries();
  plot_->clearItems();
  plot_->plotLayout()->clear();
  title_ = nullptr;
  panels_.clear();
  color_cursor_ = 0;
  auto* margins = new QCPMarginGroup(plot_);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Panel p;
    p.spec = panels[i];
    p.time_axis = p.spec.x == "t";
    p.rect = add_panel(plot_, static_cast<int>(i), p.spec, i + 1 == panels.size(), margins,
                       font().family());
    if (p.time_axis) {
      connect(p.rect->axis(QCPAxis::atBottom),
              QOverload<const QCPRange&>::of(&QCPAxis::rangeChanged), this,
              [this, rect = p.rect] { syncTimeAxes(rect); });
    }
    if (p.time_axis) p.cursor = add_cursor(plot_, p.rect);
    panels_.push_back(p);
  }
  applyPalette();
}

void PlotView::setTitle(const QString& title) {
  QCPLayoutGrid* layout = plot_->plotLayout();
  if (title.isEmpty()) {
    if (title_ != nullptr) {
      layout->remove(title_);
      layout->simplify();
      title_ = nullptr;
    }
    return;
  }
  if (title_ == nullptr) {
    layout->insertRow(0);
    title_ = new QCPTextElement(plot_, title, QFont(font().family(), 11, QFont::Bold));
    title_->setTextColor(palette().color(QPalette::Text));
    layout->addElement(0, 0, title_);
  }
  title_->setText(title);
}

QString PlotView::title() const {
  return title_ != nullptr ? title_->text() : QString();
}

int PlotView::addSeries(const QString& label, SeriesRole role) {
  Series s;
  s.role = role;
  for (Panel& p : panels_) {
    std::vector<Trace> traces;
    auto* legend = qobject_cast<QCPLegend*>(p.rect->insetLayout()->elementAt(0));
    for (const std::string& col : p.spec.y) {
      const SampleColumn* yc = find_sample_column(col);
      const SampleColumn* xc = find_sample_column(p.spec.x);
      if (yc == nullptr || xc == nullptr) continue;
      Trace trace;
      trace.x = xc->member;
      trace.y = yc->member;
      trace.curve = !p.time_axis;
      QCPAxis* xa = p.rect->axis(QCPAxis::atBottom);
      QCPAxis* ya = p.rect->axis(QCPAxis::atLeft);
      if (trace.curve) {
        trace.plottable = new QCPCurve(xa, ya);
      } else {
        trace.plottable = plot_->addGraph(xa, ya);
      }
      // Width 1 only: Qt's raster engine draws wider antialiased polylines over 100× slower,
      // which would cap the live redraw of dense (chattering) traces at a frame per second.
      QPen pen;
      switch (role) {
        case SeriesRole::kRun:
          pen = QPen(trace_color(color_cursor_++), 1.0);
          break;
        case SeriesRole::kReference:
          pen = QPen(QColor(40, 40, 40), 1.0, Qt::DashLine);
          break;
        case SeriesRole::kGhost:
          pen = QPen(QColor(150, 150, 150, 140), 1.0);
          break;
      }
      trace.plottable->setPen(pen);
      if (role == SeriesRole::kGhost)
        trace.plottable->setLayer(QStringLiteral("grid"));  // under the runs
      const QString symbol = utf8(yc->symbol);
      const QString name = label.isEmpty() ? symbol : QStringLiteral("%1 %2").arg(symbol, label);
      trace.plottable->setName(role == SeriesRole::kReference ? name + tr(" (ref)") : name);
      if (legend != nullptr && role != SeriesRole::kGhost) trace.plottable->addToLegend(legend);
      traces.push_back(trace);
    }
    s.traces.push_back(std::move(traces));
  }
  series_.push_back(std::move(s));
  return static_cast<int>(series_.size()) - 1;
}

void PlotView::reserveSeries(int series, int points) {
  // QCustomPlot has no reserve: filling a trace and clearing it keeps the capacity (QList::clear
  // does not shrink).
  for (auto& panel : series_.at(static_cast<std::size_t>(series)).traces) {
    for (Trace& trace : panel) {
      if (trace.curve) {
        auto* points_of = static_cast<QCPCurve*>(trace.plottable)->data().data();
        points_of->set(QVector<QCPCurveData>(points), true);
        points_of->clear();
      } else {
        auto* points_of = static_cast<QCPGraph*>(trace.plottable)->data().data();
        points_of->set(QVector<QCPGraphData>(points), true);
        points_of->clear();
      }
    }
  }
}

void PlotView::setSeriesData(int series, std::span<const Sample> samples) {
  for (auto& panel : series_.at(static_cast<std::size_t>(series)).traces) {
    for (Trace& trace : panel) {
      if (trace.curve) {
        static_cast<QCPCurve*>(trace.plottable)->data()->clear();
      } else {
        static_cast<QCPGraph*>(trace.plottable)->data()->clear();
      }
      trace.x_lo = trace.y_lo = 1.0;
      trace.x_hi = trace.y_hi = 0.0;
    }
  }
  appendSeriesData(series, samples);
}

void PlotView::appendSeriesData(int series, std::span<const Sample> samples) {
  if (samples.empty()) return;
  QVector<double> xs(static_cast<int>(samples.size())), ys(static_cast<int>(samples.size()));
  for (auto& panel : series_.at(static_cast<std::size_t>(series)).traces) {
    for (Trace& trace : panel) {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const double x = samples[i].*trace.x, y = samples[i].*trace.y;
        xs[static_cast<int>(i)] = x;
        ys[static_cast<int>(i)] = y;
        if (!std::isfinite(x) || !std::isfinite(y)) continue;  // QCustomPlot draws a gap
        if (trace.x_lo > trace.x_hi) {
          trace.x_lo = trace.x_hi = x;
          trace.y_lo = trace.y_hi = y;
        } else {
          trace.x_lo = std::min(trace.x_lo, x);
          trace.x_hi = std::max(trace.x_hi, x);
          trace.y_lo = std::min(trace.y_lo, y);
          trace.y_hi = std::max(trace.y_hi, y);
        }
      }
      if (trace.curve) {
        static_cast<QCPCurve*>(trace.plottable)->addData(xs, ys);
      } else {
        static_cast<QCPGraph*>(trace.plottable)->addData(xs, ys, true);
      }
    }
  }
}

void PlotView::removeSeries(SeriesRole role) {
  for (auto it = series_.begin(); it != series_.end();) {
    if (it->role != role) {
      ++it;
      continue;
    }
    dropTraces(*it);
    it = series_.erase(it);
  }
}

void PlotView::dropTraces(Series& series) {
  // QCustomPlot only cleans its default legend when a plottable goes; these legends are ours.
  for (std::size_t pi = 0; pi < series.traces.size(); ++pi) {
    auto* legend = qobject_cast<QCPLegend*>(panels_[pi].rect->insetLayout()->elementAt(0));
    for (Trace& trace : series.traces[pi]) {
      if (legend != nullptr) {
        if (QCPPlottableLegendItem* item = legend->itemWithPlottable(trace.plottable)) {
          legend->removeItem(item);
        }
      }
      plot_->removePlottable(trace.plottable);
    }
  }
  series.traces.clear();
}

void PlotView::clearSeries() {
  for (Series& s : series_) dropTraces(s);
  series_.clear();
  color_cursor_ = 0;
}

int PlotView::pointCount(int series, int panel, int column) const {
  const Trace& trace = series_.at(static_cast<std::size_t>(series))
                           .traces.at(static_cast<std::size_t>(panel))
                           .at(static_cast<std::size_t>(column));
  return trace.curve ? static_cast<QCPCurve*>(trace.plottable)->dataCount()
                     : static_cast<QCPGraph*>(trace.plottable)->dataCount();
}

void PlotView::setTimeRange(double t0, double t1) {
  for (Panel& p : panels_) {
    if (p.time_axis) p.rect->axis(QCPAxis::atBottom)->setRange(t0, t1);
  }
}

std::pair<double, double> PlotView::timeRange() const {
  for (const Panel& p : panels_) {
    if (p.time_axis) {
      const QCPRange r = p.rect->axis(QCPAxis::atBottom)->range();
      return {r.lower, r.upper};
    }
  }
  return {0.0, 0.0};
}

void PlotView::setAutoscale(bool on) {
  autoscale_ = on;
}

void PlotView::syncTimeAxes(QCPAxisRect* source) {
  if (syncing_) return;
  syncing_ = true;
  const QCPRange r = source->axis(QCPAxis::atBottom)->range();
  for (Panel& p : panels_) {
    if (p.time_axis && p.rect != source) p.rect->axis(QCPAxis::atBottom)->setRange(r);
  }
  syncing_ = false;
}

void PlotView::fitValues() {
  for (std::size_t pi = 0; pi < panels_.size(); ++pi) {
    Panel& p = panels_[pi];
    QCPAxis* ya = p.rect->axis(QCPAxis::atLeft);
    QCPAxis* xa = p.rect->axis(QCPAxis::atBottom);
    bool first = true;
    QCPRange yr, xr;
    for (const Series& s : series_) {
      for (const Trace& trace : s.traces[pi]) {
        if (trace.x_lo > trace.x_hi) continue;  // no finite point
        const QCPRange k(trace.x_lo, trace.x_hi);
        QCPRange r(trace.y_lo, trace.y_hi);
        // Zoomed into part of a run: scan the points in view.
        if (p.time_axis && (xa->range().lower > k.lower || xa->range().upper < k.upper)) {
          bool found = false;
          r = trace.plottable->getValueRange(found, QCP::sdBoth, xa->range());
          if (!found) continue;
        }
        if (first) {
          yr = r;
          xr = k;
          first = false;
        } else {
          yr.expand(r);
          xr.expand(k);
        }
      }
    }
    if (first) continue;
    const double pad = std::max(yr.size() * 0.06, 1e-9 + std::abs(yr.center()) * 1e-3);
    ya->setRange(yr.lower - pad, yr.upper + pad);
    if (!p.time_axis) xa->setRange(xr.lower, xr.upper);
  }
}

void PlotView::redraw() {
  if (!isVisible()) {  // a hidden tab: draw once when it is shown
    stale_ = true;
    return;
  }
  stale_ = false;
  if (autoscale_) fitValues();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

bool PlotView::exportImage(const QString& path, QString* error, int width, int height) {
  if (autoscale_) fitValues();
  return export_plot(plot_, path, width > 0 ? width : std::max(plot_->width(), 800),
                     height > 0 ? height : std::max(plot_->height(), 600), error);
}

}  // namespace vsa::widgets
