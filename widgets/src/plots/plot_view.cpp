#include "vsa/widgets/plots/plot_view.hpp"

#include <qcustomplot.h>
#include <QApplication>
#include <QFontMetrics>
#include <QKeyEvent>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/plots/plot_style.hpp"
#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

namespace {

constexpr int kHoverGapPx = 8;  // between the cursor line and its read-out

// Left edge of a read-out `width` px wide beside the cursor at `cursor_px`: to its right, or to its
// left where the right side would leave the data area [left, right]; never outside it.
int hover_left(int cursor_px, int width, int left, int right) {
  int x = cursor_px + kHoverGapPx;
  if (x + width > right) x = cursor_px - kHoverGapPx - width;
  return std::clamp(x, left, std::max(left, right - width));
}

struct AxisLabel {
  QString text;
  QFont font;
};

// The first of these whose widest line fits `height_px` (the rotated label's room): the full label,
// the short one ("symbol [unit]"), the short one on two lines, and that one point and two points
// smaller; the last of them when none fits.
AxisLabel fitted_label(const QString& full, const QString& short_label, const QFont& base,
                       int height_px) {
  QString two_lines = short_label;
  two_lines.replace(QStringLiteral(" ["), QStringLiteral("\n["));
  const double points = base.pointSizeF() > 0.0 ? base.pointSizeF() : 9.0;
  const std::pair<const QString*, double> candidates[] = {
      {&full, 0.0}, {&short_label, 0.0}, {&two_lines, 0.0}, {&two_lines, 1.0}, {&two_lines, 2.0}};
  AxisLabel label;
  for (const auto& [text, smaller] : candidates) {
    label = {*text, base};
    label.font.setPointSizeF(points - smaller);
    if (QFontMetrics(label.font).boundingRect(QRect(), 0, label.text).width() <= height_px) break;
  }
  return label;
}

// A QCustomPlot whose size hints leave the legends' column out: its width changes as entries come
// and go (and wrap), and that must not move the widgets beside the plot.
class Canvas : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  QSize minimumSizeHint() const override { return withoutLegends(QCustomPlot::minimumSizeHint()); }
  QSize sizeHint() const override { return withoutLegends(QCustomPlot::sizeHint()); }

 private:
  QSize withoutLegends(QSize hint) const {
    QCPLayoutGrid* grid = plotLayout();
    if (grid->columnCount() < 2) return hint;
    int legends_px = 0;
    for (int row = 0; row < grid->rowCount(); ++row) {
      if (QCPLayoutElement* cell = grid->element(row, 1)) {
        legends_px = std::max(legends_px, cell->minimumOuterSizeHint().width());
      }
    }
    return {std::max(0, hint.width() - legends_px - grid->columnSpacing()), hint.height()};
  }
};

}  // namespace

PlotView::PlotView(QWidget* parent) : QWidget(parent), plot_(new Canvas(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  plot_->setAutoAddPlottableToLegend(false);
  // A zoom or pan by the user ends autoscale (a wheel turn, or a drag beyond the drag distance:
  // a click is neither); a double click brings it back.
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* event) {
    press_pos_ = event->position().toPoint();
    grabMeasureCursor(press_pos_);
  });
  connect(plot_, &QCustomPlot::mouseRelease, this,
          [this](QMouseEvent* event) { releaseMeasureCursor(event->position().toPoint()); });
  connect(plot_, &QCustomPlot::mouseWheel, this, [this] { autoscale_ = false; });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    setAutoscale(true);
    redraw();
  });
  connect(plot_, &QCustomPlot::mouseMove, this, &PlotView::onMouseMove);
  connect(plot_, &QCustomPlot::legendClick, this,
          [this](QCPLegend*, QCPAbstractLegendItem* item) { toggleTrace(item); });
  connect(plot_, &QCustomPlot::afterLayout, this, [this] {
    fitLayout();
    fillStored();  // after the layout: the axis rects have their final width
  });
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

void PlotView::leaveEvent(QEvent* event) {
  QWidget::leaveEvent(event);
  setCursor(std::nan(""));
}

void PlotView::applyPalette() {
  // Follow the system light/dark palette: background, axes, grid and legends.
  plot_->setBackground(palette().color(QPalette::Base));
  for (const Panel& p : panels_) {
    style_panel({p.rect, p.legend, p.values}, p.cursor, hover_, palette());
    // A solid, B dashed: told apart without colour, and neither is the hover cursor's colour.
    if (p.measure[0] != nullptr) p.measure[0]->setPen(QPen(QColor(214, 96, 0), 0));
    if (p.measure[1] != nullptr) p.measure[1]->setPen(QPen(QColor(214, 96, 0), 0, Qt::DashLine));
  }
  if (title_ != nullptr) title_->setTextColor(palette().color(QPalette::Text));
  dimHiddenEntries();
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::fitLayout() {
  // Runs inside each replot, after the layout: what depends on the panels' heights is chosen here
  // and the layout redone once if anything changed (labels change only the left margin, legend
  // columns only the legends' width, so the heights stay).
  if (panels_.empty()) return;
  int row_px = panels_.front().rect->outerRect().height();
  for (const Panel& p : panels_) row_px = std::min(row_px, p.rect->outerRect().height());
  bool changed = false;
  for (const Panel& p : panels_) {
    // A label longer than its panel would run into the next one's.
    QCPAxis* y = p.rect->axis(QCPAxis::atLeft);
    const AxisLabel wanted = fitted_label(p.label, p.short_label, plot_->font(), p.rect->height());
    if (y->label() != wanted.text || y->labelFont() != wanted.font) {
      y->setLabel(wanted.text);
      y->setLabelFont(wanted.font);
      y->setSelectedLabelFont(wanted.font);
      changed = true;
    }
    // Legend entries in as many columns as its row's height needs.
    if (p.legend->itemCount() == 0) continue;
    const int entry_px = p.legend->item(0)->minimumOuterSizeHint().height();
    const QMargins m = p.legend->margins();
    const int rows = std::max(1, (row_px - 8 - m.top() - m.bottom()) / std::max(1, entry_px));
    if (p.legend->wrap() != rows) {
      p.legend->setWrap(rows);
      p.legend->setFillOrder(QCPLayoutGrid::foRowsFirst, true);
      changed = true;
    }
  }
  if (!changed) return;
  QCPLayoutGrid* layout = plot_->plotLayout();
  layout->update(QCPLayoutElement::upPreparation);
  layout->update(QCPLayoutElement::upMargins);
  layout->update(QCPLayoutElement::upLayout);
}

void PlotView::onMouseMove(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (dragged_cursor_ >= 0) {
    // The panel it was grabbed in gives the time, beside the panels too: they share the axis.
    const Panel* grabbed = timePanelAt(press_pos_);
    setMeasureCursor(dragged_cursor_,
                     grabbed->rect->axis(QCPAxis::atBottom)->pixelToCoord(pos.x()));
    return;
  }
  if (event->buttons() != Qt::NoButton &&
      (pos - press_pos_).manhattanLength() >= QApplication::startDragDistance()) {
    autoscale_ = false;  // a drag pans the view
  }
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    if (!p.time_axis || !p.rect->rect().contains(pos)) continue;
    const double t = p.rect->axis(QCPAxis::atBottom)->pixelToCoord(pos.x());
    setCursor(t);
    showHover(i, t, pos.x());
    emit readout(readoutAt(static_cast<int>(i), t));
    return;
  }
  setCursor(std::nan(""));
}

void PlotView::showHover(std::size_t panel, double t, double x_px) {
  if (hover_ == nullptr) return;
  const Panel& p = panels_[panel];
  QStringList lines{QStringLiteral("t = %1 s").arg(t, 0, 'f', 4)};
  for (const Series& s : series_) {
    if (s.role == SeriesRole::kGhost) continue;
    for (const Trace& trace : s.traces[panel]) {
      const auto* graph = static_cast<const QCPGraph*>(trace.plottable);
      if (!graph->visible()) continue;
      const auto it = graph->data()->findBegin(t, false);
      if (it == graph->data()->constEnd()) continue;
      lines << QStringLiteral("%1 = %2").arg(graph->name()).arg(it->value, 0, 'g', 4);
    }
  }
  if (lines.size() == 1) {
    hover_->setVisible(false);
    return;
  }
  hover_->setText(lines.join(QLatin1Char('\n')));
  const QMargins pad = hover_->padding();
  const QRect text =
      QFontMetrics(hover_->font()).boundingRect(QRect(), Qt::AlignLeft, hover_->text());
  const int w = text.width() + pad.left() + pad.right() + 2;
  const int h = text.height() + pad.top() + pad.bottom() + 2;
  const QRect area = p.rect->rect();
  // Inside the hovered panel's data area; a read-out taller than the panel starts at the panel's
  // top and stays inside the plot.
  const int x = hover_left(static_cast<int>(x_px), w, area.left(), area.right());
  const int y = std::clamp(area.top() + 2, 0, std::max(0, plot_->height() - h));
  hover_->position->setCoords(x, y);
  hover_->setVisible(true);
}

void PlotView::setCursor(double t) {
  if (hover_ != nullptr && !std::isfinite(t)) hover_->setVisible(false);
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
      if (!graph->visible()) continue;
      const auto it = graph->data()->findBegin(t, false);
      if (it == graph->data()->constEnd()) continue;
      QString part = QStringLiteral("%1 = %2").arg(graph->name()).arg(it->value, 0, 'g', 4);
      // Two units in the panel: each value with its own.
      if (!panels_[pi].spec.y2.empty()) {
        for (const SampleColumn& c : kSampleColumns) {
          if (c.member == trace.y) part += QStringLiteral(" %1").arg(utf8(c.unit));
        }
      }
      parts << part;
    }
  }
  if (parts.isEmpty()) return {};
  if (!panels_[pi].spec.y2.empty()) {
    return QStringLiteral("t = %1 s │ %2").arg(t, 0, 'f', 4).arg(parts.join(QStringLiteral(", ")));
  }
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
  hover_ = nullptr;
  panels_.clear();
  color_cursor_ = 0;
  span_t0_s_ = span_t1_s_ = 0.0;
  trigger_t_s_ = std::numeric_limits<double>::quiet_NaN();
  auto* margins = new QCPMarginGroup(plot_);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Panel p;
    p.spec = panels[i];
    p.time_axis = p.spec.x == "t";
    const PanelParts parts = add_panel(plot_, static_cast<int>(i), p.spec, i + 1 == panels.size(),
                                       margins, font().family());
    p.rect = parts.rect;
    p.legend = parts.legend;
    p.values = parts.values;
    p.label = p.rect->axis(QCPAxis::atLeft)->label();
    if (p.values.size() > 1) {  // the wheel and a drag move every value axis with the time
      const QList<QCPAxis*> values(p.values.begin(), p.values.end());
      p.rect->setRangeDragAxes({p.rect->axis(QCPAxis::atBottom)}, values);
      p.rect->setRangeZoomAxes({p.rect->axis(QCPAxis::atBottom)}, values);
    }
    p.short_label = short_axis_label(p.spec);
    if (p.time_axis) {
      connect(p.rect->axis(QCPAxis::atBottom),
              QOverload<const QCPRange&>::of(&QCPAxis::rangeChanged), this,
              [this, rect = p.rect] { syncTimeAxes(rect); });
    }
    if (p.time_axis) p.cursor = add_cursor(plot_, p.rect);
    if (p.time_axis) p.measure = {add_cursor(plot_, p.rect), add_cursor(plot_, p.rect)};
    if (p.time_axis) {
      p.trigger_t = add_cursor(plot_, p.rect);
      p.trigger_t->setPen(QPen(QColor(200, 30, 30), 0));
      p.trigger_level = add_cursor(plot_, p.rect);
      p.trigger_level->setPen(QPen(QColor(200, 30, 30), 0, Qt::DotLine));
      // Across the panel at a value: x as a share of the rect, y in the value's unit.
      for (QCPItemPosition* pos : {p.trigger_level->point1, p.trigger_level->point2}) {
        pos->setAxisRect(p.rect);
        pos->setTypeX(QCPItemPosition::ptAxisRectRatio);
        pos->setTypeY(QCPItemPosition::ptPlotCoords);
      }
    }
    panels_.push_back(p);
  }
  hover_ = add_hover_label(plot_, font().family());
  applyPalette();
  showMeasureCursors();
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

int PlotView::addSeries(const QString& label, SeriesRole role, int colour) {
  Series s;
  s.role = role;
  for (Panel& p : panels_) {
    std::vector<Trace> traces;
    QCPLegend* legend = p.legend;
    const XColumn xc = x_column(p.spec.x);
    int column = 0;
    // The left axis's columns, then the right ones': a trace's column index counts all.
    std::vector<const std::string*> columns;
    for (const std::string& col : p.spec.y) columns.push_back(&col);
    for (const std::string& col : p.spec.y2) columns.push_back(&col);
    for (const std::string* col : columns) {
      const SampleColumn* yc = find_sample_column(*col);
      if (yc == nullptr || xc.column == nullptr) continue;
      Trace trace;
      trace.x = xc.column->member;
      trace.x_minus = xc.minus != nullptr ? xc.minus->member : nullptr;
      trace.y = yc->member;
      trace.curve = !p.time_axis;
      trace.axis = static_cast<std::size_t>(std::max(0, workbench::value_axis_of(p.spec, *col)));
      QCPAxis* xa = p.rect->axis(QCPAxis::atBottom);
      QCPAxis* ya = p.values.at(trace.axis);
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
          pen = colour >= 0 ? QPen(QBrush(trace_color(colour)), 1.0, trace_style(column))
                            : QPen(trace_color(color_cursor_++), 1.0);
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
      ++column;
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
  series_.at(static_cast<std::size_t>(series)).store.reset();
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
  hideZeroTraces(series_.at(static_cast<std::size_t>(series)));
}

void PlotView::setSeriesData(int series, const workbench::TraceStore& samples) {
  Series& s = series_.at(static_cast<std::size_t>(series));
  s.store = samples;
  const std::size_t n = samples.size();
  // X–Y traces: every n-th raw sample (a decimated curve; the envelope pairs no x with y).
  std::vector<Sample> every_nth;
  s.curve_stride = std::max<std::size_t>(1, (n + kCurvePoints - 1) / kCurvePoints);
  s.curve_seen = n;
  samples.for_each_piece(0, n, [&, i = std::size_t{0}](std::span<const Sample> piece) mutable {
    for (const Sample& x : piece) {
      if (i++ % s.curve_stride == 0) every_nth.push_back(x);
    }
  });
  for (auto& panel : s.traces) {
    for (Trace& trace : panel) {
      trace.x_lo = trace.y_lo = 1.0;
      trace.x_hi = trace.y_hi = 0.0;
      if (trace.curve) {
        static_cast<QCPCurve*>(trace.plottable)->data()->clear();
        appendTrace(trace, every_nth);
        continue;
      }
      static_cast<QCPGraph*>(trace.plottable)->data()->clear();
      // Autoscale's bounds from the envelope's top: the whole run without reading it.
      const workbench::MinMaxPyramid::Bin all = samples.envelope(trace.y).query(0, n);
      if (n == 0 || all.empty()) continue;
      trace.x_lo = samples.front().t + s.t_offset_s;
      trace.x_hi = samples.back().t + s.t_offset_s;
      trace.y_lo = all.lo;
      trace.y_hi = all.hi;
    }
  }
  hideZeroTraces(s);
  // Filled now for the range and width shown (a test or a read-out sees the points before the
  // next frame); the frame refills when either has changed.
  filled_.reset();
  fillStored();
}

void PlotView::fillStored() {
  const auto time =
      std::find_if(panels_.begin(), panels_.end(), [](const Panel& p) { return p.time_axis; });
  if (time == panels_.end()) return;
  const QCPRange range = time->rect->axis(QCPAxis::atBottom)->range();
  // A view never laid out (hidden, not shown yet) has no axis width: the canvas's stands in.
  const int width_px = time->rect->width() > 0 ? time->rect->width() : plot_->width();
  const Fill now{range.lower, range.upper, width_px};
  if (filled_ == now) return;
  filled_ = now;
  for (Series& s : series_) {
    if (s.store) fillWindow(s, range, now.width_px);
  }
}

void PlotView::fillWindow(Series& s, const QCPRange& range, int width_px) {
  const workbench::TraceStore& store = *s.store;
  const std::size_t n = store.size();
  if (n == 0 || width_px <= 0 || range.size() <= 0.0) return;
  // The range on the store's own clock; the points are drawn back at t + offset.
  const double off = s.t_offset_s;
  const double lower = range.lower - off;
  // One sample beyond each end of the range, so that the lines run to the edges.
  std::size_t first = store.lower_bound(lower);
  first = first > 0 ? first - 1 : 0;
  const std::size_t last = std::min(n, store.lower_bound(range.upper - off) + 1);
  const bool raw = store.raw_available() &&
                   last - first <= static_cast<std::size_t>(kRawSamplesPerPixel) * width_px;
  std::vector<Sample> window;
  if (raw) window = store.read(first, last - first);
  // Envelope: pixel column k reads the level-0 bins from the one holding its left edge to the
  // one holding its right edge (neighbours share a bin: no sample falls between two columns).
  const double px_s = range.size() / width_px;
  std::vector<std::size_t> edges;
  if (!raw) {
    const std::vector<double>& bin_t = store.bin_start_t();
    for (int k = 0; k <= width_px; ++k) {
      const auto after = std::upper_bound(bin_t.begin(), bin_t.end(), lower + k * px_s);
      edges.push_back(after == bin_t.begin() ? 0
                                             : static_cast<std::size_t>(after - bin_t.begin()) - 1);
    }
  }
  for (std::size_t pi = 0; pi < s.traces.size(); ++pi) {
    if (!panels_[pi].time_axis) continue;
    for (Trace& trace : s.traces[pi]) {
      QVector<QCPGraphData> points;
      if (raw) {
        points.reserve(static_cast<qsizetype>(window.size()));
        for (const Sample& x : window) points.append(QCPGraphData(x.t + off, x.*trace.y));
      } else {
        const workbench::MinMaxPyramid& envelope = store.envelope(trace.y);
        points.reserve(2 * width_px);
        for (int k = 0; k < width_px; ++k) {
          const double left = lower + k * px_s;
          if (left + px_s < store.front().t || left > store.back().t) continue;  // no data there
          const workbench::MinMaxPyramid::Bin b = envelope.query_bins(edges[k], edges[k + 1] + 1);
          if (b.empty()) continue;
          // Min then max at the column's centre: a vertical stroke per column, a band overall.
          const double t = range.lower + (k + 0.5) * px_s;
          points.append(QCPGraphData(t, b.lo));
          points.append(QCPGraphData(t, b.hi));
        }
      }
      static_cast<QCPGraph*>(trace.plottable)->data()->set(points, true);
    }
  }
}

void PlotView::setSeriesOffset(int series, double t_offset_s) {
  Series& s = series_.at(static_cast<std::size_t>(series));
  const double shift = t_offset_s - s.t_offset_s;
  s.t_offset_s = t_offset_s;
  for (std::size_t pi = 0; pi < s.traces.size(); ++pi) {
    if (!panels_[pi].time_axis) continue;
    for (Trace& trace : s.traces[pi]) {
      if (trace.x_lo > trace.x_hi) continue;  // no data: nothing to move
      trace.x_lo += shift;
      trace.x_hi += shift;
    }
  }
  filled_.reset();
}

void PlotView::hideZeroTraces(Series& s) {
  for (std::size_t pi = 0; pi < s.traces.size(); ++pi) {
    for (Trace& trace : s.traces[pi]) {
      // Zero throughout says nothing (no observer, no friction) and would cover the axis line.
      const bool zero = trace.y_lo == 0.0 && trace.y_hi == 0.0;
      trace.plottable->setVisible(!zero);
      QCPLegend* legend = panels_[pi].legend;
      if (zero) {
        if (QCPPlottableLegendItem* item = legend->itemWithPlottable(trace.plottable)) {
          legend->removeItem(item);
        }
      } else if (s.role != SeriesRole::kGhost && !legend->hasItemWithPlottable(trace.plottable)) {
        trace.plottable->addToLegend(legend);
      }
    }
  }
}

void PlotView::appendSeriesData(int series, std::span<const Sample> samples) {
  if (samples.empty()) return;
  for (auto& panel : series_.at(static_cast<std::size_t>(series)).traces) {
    for (Trace& trace : panel) appendTrace(trace, samples);
  }
}

void PlotView::appendTrace(Trace& trace, std::span<const Sample> samples) {
  if (samples.empty()) return;
  QVector<double> xs(static_cast<int>(samples.size())), ys(static_cast<int>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double x = trace.x_minus != nullptr ? samples[i].*trace.x - samples[i].*trace.x_minus
                                              : samples[i].*trace.x;
    const double y = samples[i].*trace.y;
    xs[static_cast<int>(i)] = x;
    ys[static_cast<int>(i)] = y;
    widenBounds(trace, x, y);
  }
  appendPoints(trace, xs, ys);
}

void PlotView::widenBounds(Trace& trace, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;  // QCustomPlot draws a gap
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

void PlotView::storeGrew(int series, std::span<const Sample> samples) {
  Series& s = series_.at(static_cast<std::size_t>(series));
  if (samples.empty() || !s.store) return;
  // X–Y traces take every curve_stride-th sample; past 2 × kCurvePoints points they keep every
  // other one and the stride doubles, so that a long run's curve stays at most that many points.
  std::vector<Sample> every_nth;
  for (const Sample& x : samples) {
    if (s.curve_seen++ % s.curve_stride == 0) every_nth.push_back(x);
  }
  bool thin = false;
  for (std::size_t pi = 0; pi < s.traces.size(); ++pi) {
    for (Trace& trace : s.traces[pi]) {
      if (trace.curve) {
        appendTrace(trace, every_nth);
        thin = thin || static_cast<QCPCurve*>(trace.plottable)->dataCount() > 2 * kCurvePoints;
        continue;
      }
      for (const Sample& x : samples) widenBounds(trace, x.t + s.t_offset_s, x.*trace.y);
    }
  }
  if (thin) thinCurves(s);
  filled_.reset();  // the next frame reads the window again, with the new samples
}

void PlotView::thinCurves(Series& s) {
  s.curve_stride *= 2;
  for (auto& panel : s.traces) {
    for (Trace& trace : panel) {
      if (!trace.curve) continue;
      auto* points = static_cast<QCPCurve*>(trace.plottable)->data().data();
      QVector<QCPCurveData> kept;
      kept.reserve(points->size() / 2 + 1);
      int i = 0;
      for (auto it = points->constBegin(); it != points->constEnd(); ++it, ++i) {
        if (i % 2 == 0) kept.append(*it);
      }
      points->set(kept, true);
    }
  }
}

void PlotView::appendPoints(Trace& trace, const QVector<double>& xs, const QVector<double>& ys) {
  // A batch added to an empty QCustomPlot container replaces its vector (QCPDataContainer::add
  // calls set()), which would drop the capacity reserveSeries() kept: then every trace of the
  // view reallocates and copies at the same drain, a 15–25 ms block on the GUI thread late in a
  // long run. One point appended alone goes into the kept capacity, so the first one is.
  auto* graph = trace.curve ? nullptr : static_cast<QCPGraph*>(trace.plottable);
  auto* curve = trace.curve ? static_cast<QCPCurve*>(trace.plottable) : nullptr;
  qsizetype from = 0;
  if (graph != nullptr ? graph->data()->isEmpty() : curve->data()->isEmpty()) {
    if (graph != nullptr) {
      graph->addData(xs.front(), ys.front());
    } else {
      curve->addData(xs.front(), ys.front());
    }
    from = 1;
    if (xs.size() == 1) return;
  }
  const QVector<double> x = from == 0 ? xs : xs.mid(from);
  const QVector<double> y = from == 0 ? ys : ys.mid(from);
  if (graph != nullptr) {
    graph->addData(x, y, true);
  } else {
    curve->addData(x, y);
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
    QCPLegend* legend = panels_[pi].legend;
    for (Trace& trace : series.traces[pi]) {
      if (QCPPlottableLegendItem* item = legend->itemWithPlottable(trace.plottable)) {
        legend->removeItem(item);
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

SeriesRole PlotView::seriesRole(int series) const {
  return series_.at(static_cast<std::size_t>(series)).role;
}

QCPAbstractPlottable* PlotView::plottable(int series, int panel, int column) const {
  return series_.at(static_cast<std::size_t>(series))
      .traces.at(static_cast<std::size_t>(panel))
      .at(static_cast<std::size_t>(column))
      .plottable;
}

void PlotView::setTimeRange(double t0, double t1) {
  span_t0_s_ = t0;
  span_t1_s_ = t1;
  for (Panel& p : panels_) {
    if (p.time_axis) p.rect->axis(QCPAxis::atBottom)->setRange(t0, t1);
  }
}

void PlotView::zoomTime(double t0, double t1) {
  autoscale_ = false;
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
    QCPAxis* xa = p.rect->axis(QCPAxis::atBottom);
    // Autoscale undoes a time zoom as well: the whole span again.
    if (p.time_axis && span_t1_s_ > span_t0_s_) xa->setRange(span_t0_s_, span_t1_s_);
    // Each value axis fits its own traces; the x range all of them.
    std::vector<std::optional<QCPRange>> yr(p.values.size());
    std::optional<QCPRange> xr;
    for (const Series& s : series_) {
      for (const Trace& trace : s.traces[pi]) {
        if (trace.x_lo > trace.x_hi || !trace.plottable->visible()) continue;
        const QCPRange k(trace.x_lo, trace.x_hi);
        QCPRange r(trace.y_lo, trace.y_hi);
        // Zoomed into part of a run: scan the points in view.
        if (p.time_axis && (xa->range().lower > k.lower || xa->range().upper < k.upper)) {
          bool found = false;
          r = trace.plottable->getValueRange(found, QCP::sdBoth, xa->range());
          if (!found) continue;
        }
        const auto widen = [](std::optional<QCPRange>& range, const QCPRange& by) {
          if (range) {
            range->expand(by);
          } else {
            range = by;
          }
        };
        widen(xr, k);
        widen(yr.at(trace.axis), r);
      }
    }
    for (std::size_t a = 0; a < yr.size(); ++a) {
      if (!yr[a]) continue;
      const double pad = std::max(yr[a]->size() * 0.06, 1e-9 + std::abs(yr[a]->center()) * 1e-3);
      p.values[a]->setRange(yr[a]->lower - pad, yr[a]->upper + pad);
    }
    if (xr && !p.time_axis) xa->setRange(xr->lower, xr->upper);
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
  const bool asked = width > 0 && height > 0;
  const int panels = static_cast<int>(std::max<std::size_t>(1, panels_.size()));
  const QSize size = asked         ? QSize(width, height)
                     : isVisible() ? plot_->size()
                                   : QSize(800, 60 + 260 * panels);
  // The figure, not the pointer: the cursor line and its read-out stay out of the file.
  std::vector<QCPAbstractItem*> hidden;
  for (int i = 0; i < plot_->itemCount(); ++i) {
    QCPAbstractItem* item = plot_->item(i);
    if (item->visible()) {
      item->setVisible(false);
      hidden.push_back(item);
    }
  }
  const bool ok =
      export_plot(plot_, path, size.width(), size.height(), asked ? 1.0 : kPngScale, error);
  for (QCPAbstractItem* item : hidden) item->setVisible(true);
  plot_->replot(QCustomPlot::rpQueuedReplot);
  return ok;
}

void PlotView::toggleTrace(QCPAbstractLegendItem* item) {
  auto* entry = qobject_cast<QCPPlottableLegendItem*>(item);
  if (entry == nullptr) return;
  entry->plottable()->setVisible(!entry->plottable()->visible());
  dimHiddenEntries();
  redraw();
}

void PlotView::dimHiddenEntries() {
  // A hidden trace keeps its entry, greyed, so that a second click shows it again.
  const QColor shown = palette().color(QPalette::Text);
  const QColor hidden = palette().color(QPalette::Disabled, QPalette::Text);
  for (const Panel& p : panels_) {
    for (int i = 0; i < p.legend->itemCount(); ++i) {
      auto* entry = qobject_cast<QCPPlottableLegendItem*>(p.legend->item(i));
      if (entry != nullptr) entry->setTextColor(entry->plottable()->visible() ? shown : hidden);
    }
  }
}

void PlotView::setTriggerMarks(double t_s, const QString& column, double level) {
  trigger_t_s_ = t_s;
  const bool shown = std::isfinite(t_s);
  const std::string name = column.toStdString();
  for (Panel& p : panels_) {
    if (p.trigger_t == nullptr) continue;
    p.trigger_t->setVisible(shown);
    p.trigger_t->point1->setCoords(t_s, 0.0);
    p.trigger_t->point2->setCoords(t_s, 1.0);
    const int axis = workbench::value_axis_of(p.spec, name);
    // At the level on the axis the column is drawn against.
    for (QCPItemPosition* pos : {p.trigger_level->point1, p.trigger_level->point2}) {
      pos->setAxes(p.rect->axis(QCPAxis::atBottom),
                   p.values.at(static_cast<std::size_t>(std::max(0, axis))));
    }
    p.trigger_level->setVisible(shown && axis >= 0);
    p.trigger_level->point1->setCoords(0.0, level);
    p.trigger_level->point2->setCoords(1.0, level);
  }
  redraw();
}

// Measure: the two cursors. -----------------------------------------------------------------

void PlotView::setMeasuring(bool on) {
  measuring_ = on;
  // Keyboard focus only while measuring: the cursor keys then need it, and otherwise the plot
  // stays out of the Tab order.
  setFocusPolicy(on ? Qt::StrongFocus : Qt::NoFocus);
  if (on) {
    // Cursors outside the view (or never placed) start at a quarter and three quarters of it.
    const auto [t0, t1] = timeRange();
    const auto outside = [&](double t) { return !(t >= t0 && t <= t1); };
    if (outside(measure_t_s_[0]) || outside(measure_t_s_[1]) ||
        measure_t_s_[0] == measure_t_s_[1]) {
      measure_t_s_ = {t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)};
    }
    setFocus();
  }
  dragged_cursor_ = -1;
  showMeasureCursors();
  emit measureCursorsChanged();
}

void PlotView::setMeasureCursor(int which, double t_s) {
  measure_t_s_.at(static_cast<std::size_t>(which)) = t_s;
  selected_cursor_ = which;
  showMeasureCursors();
  emit measureCursorsChanged();
}

void PlotView::showMeasureCursors() {
  for (const Panel& p : panels_) {
    for (std::size_t k = 0; k < p.measure.size(); ++k) {
      if (p.measure[k] == nullptr) continue;
      p.measure[k]->setVisible(measuring_);
      p.measure[k]->point1->setCoords(measure_t_s_[k], 0.0);
      p.measure[k]->point2->setCoords(measure_t_s_[k], 1.0);
      // The selected cursor drawn thicker: the one the keys move.
      QPen pen = p.measure[k]->pen();
      pen.setWidthF(static_cast<int>(k) == selected_cursor_ ? 2.0 : 0.0);
      p.measure[k]->setPen(pen);
    }
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

const PlotView::Panel* PlotView::timePanelAt(const QPoint& pos) const {
  for (const Panel& p : panels_) {
    if (p.time_axis && p.rect->rect().contains(pos)) return &p;
  }
  return nullptr;
}

bool PlotView::grabMeasureCursor(const QPoint& pos) {
  const Panel* p = measuring_ ? timePanelAt(pos) : nullptr;
  if (p == nullptr) return false;
  const QCPAxis* t_axis = p->rect->axis(QCPAxis::atBottom);
  for (int k = 0; k < 2; ++k) {
    if (std::abs(t_axis->coordToPixel(measure_t_s_[static_cast<std::size_t>(k)]) - pos.x()) >
        kGrabPx) {
      continue;
    }
    dragged_cursor_ = k;
    selected_cursor_ = k;
    // Emitted before the axis rect sees the press: the drag moves the cursor, not the view.
    plot_->setInteraction(QCP::iRangeDrag, false);
    showMeasureCursors();
    emit measureCursorsChanged();
    return true;
  }
  return false;
}

void PlotView::releaseMeasureCursor(const QPoint& pos) {
  if (dragged_cursor_ >= 0) {
    dragged_cursor_ = -1;
    plot_->setInteraction(QCP::iRangeDrag, true);
    return;
  }
  // A click (not a pan) places the selected cursor where it was made.
  const Panel* p = measuring_ ? timePanelAt(pos) : nullptr;
  if (p == nullptr || (pos - press_pos_).manhattanLength() >= QApplication::startDragDistance()) {
    return;
  }
  setMeasureCursor(selected_cursor_, p->rect->axis(QCPAxis::atBottom)->pixelToCoord(pos.x()));
}

void PlotView::keyPressEvent(QKeyEvent* event) {
  const auto time =
      std::find_if(panels_.begin(), panels_.end(), [](const Panel& p) { return p.time_axis; });
  if (!measuring_ || time == panels_.end()) {
    QWidget::keyPressEvent(event);
    return;
  }
  const QCPRange range = time->rect->axis(QCPAxis::atBottom)->range();
  const double pixel_s = range.size() / std::max(1, time->rect->width());
  const double step_s = (event->modifiers() & Qt::ShiftModifier) ? 10.0 * pixel_s : pixel_s;
  const std::size_t k = static_cast<std::size_t>(selected_cursor_);
  switch (event->key()) {
    case Qt::Key_BracketLeft:
      selected_cursor_ = 0;
      showMeasureCursors();
      emit measureCursorsChanged();
      break;
    case Qt::Key_BracketRight:
      selected_cursor_ = 1;
      showMeasureCursors();
      emit measureCursorsChanged();
      break;
    // The keys keep the cursor in view, where the user sees it.
    case Qt::Key_Left:
      setMeasureCursor(selected_cursor_, std::max(range.lower, measure_t_s_[k] - step_s));
      break;
    case Qt::Key_Right:
      setMeasureCursor(selected_cursor_, std::min(range.upper, measure_t_s_[k] + step_s));
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

std::vector<PlotView::TraceRef> PlotView::measurableTraces() const {
  std::vector<TraceRef> traces;
  for (std::size_t si = 0; si < series_.size(); ++si) {
    const Series& s = series_[si];
    if (s.role == SeriesRole::kGhost) continue;
    for (std::size_t pi = 0; pi < s.traces.size(); ++pi) {
      if (!panels_[pi].time_axis) continue;
      for (std::size_t ci = 0; ci < s.traces[pi].size(); ++ci) {
        const Trace& trace = s.traces[pi][ci];
        if (!trace.plottable->visible()) continue;
        const SampleColumn* column = nullptr;
        for (const SampleColumn& c : kSampleColumns) {
          if (c.member == trace.y) column = &c;
        }
        traces.push_back({static_cast<int>(si), static_cast<int>(pi), static_cast<int>(ci),
                          trace.plottable->name(),
                          column != nullptr ? utf8(column->unit) : QString(),
                          column != nullptr ? utf8(column->name) : QString()});
      }
    }
  }
  return traces;
}

void PlotView::rawWindow(const TraceRef& ref, double t0_s, double t1_s, std::vector<double>& t_s,
                         std::vector<double>& y) const {
  t_s.clear();
  y.clear();
  const Series& s = series_.at(static_cast<std::size_t>(ref.series));
  const Trace& trace =
      s.traces.at(static_cast<std::size_t>(ref.panel)).at(static_cast<std::size_t>(ref.column));
  const auto keep = [&](double t, double v) {
    if (!std::isfinite(v)) return;  // drawn as a gap; not a value to measure
    t_s.push_back(t);
    y.push_back(v);
  };
  if (s.store) {
    const double off = s.t_offset_s;  // the store's clock is the drawn time − off
    const std::size_t first = s.store->lower_bound(t0_s - off);
    const std::size_t last = s.store->lower_bound(std::nextafter(t1_s - off, INFINITY));
    s.store->for_each_piece(first, last, [&](std::span<const Sample> piece) {
      for (const Sample& x : piece) keep(x.t + off, x.*trace.y);
    });
    return;
  }
  const auto* graph = static_cast<const QCPGraph*>(trace.plottable);
  for (auto it = graph->data()->findBegin(t0_s, false);
       it != graph->data()->constEnd() && it->key <= t1_s; ++it) {
    keep(it->key, it->value);
  }
}

}  // namespace vsa::widgets
