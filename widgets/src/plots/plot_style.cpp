#include "vsa/widgets/plots/plot_style.hpp"

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QFileInfo>
#include <QSvgGenerator>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/utf8.hpp"
#include "vsa/workbench/plot_layout.hpp"

namespace vsa::widgets {

namespace {

QString axis_label(const PlotSpec& spec) {
  QString unit;
  if (!spec.y.empty()) {
    if (const SampleColumn* c = find_sample_column(spec.y.front())) unit = utf8(c->unit);
  }
  return unit.isEmpty() ? QString::fromStdString(spec.title)
                        : QStringLiteral("%1 [%2]").arg(QString::fromStdString(spec.title), unit);
}

}  // namespace

QString right_axis_label(const PlotSpec& spec, const std::string& unit) {
  QStringList symbols;
  for (const std::string& name : spec.y2) {
    const SampleColumn* c = find_sample_column(name);
    if (c != nullptr && c->unit == unit) symbols << utf8(c->symbol);
  }
  if (symbols.isEmpty()) return {};
  return QStringLiteral("%1 [%2]").arg(symbols.join(QStringLiteral(", ")), utf8(unit));
}

namespace {

QString x_label(const std::string& spec) {
  const XColumn x = x_column(spec);
  if (x.column == nullptr) return QString::fromStdString(spec);
  const QString symbol = x.minus == nullptr ? utf8(x.column->symbol)
                                            : QStringLiteral("%1 − %2").arg(utf8(x.column->symbol),
                                                                            utf8(x.minus->symbol));
  return QStringLiteral("%1 [%2]").arg(symbol, utf8(x.column->unit));
}

}  // namespace

XColumn x_column(std::string_view spec) {
  const std::size_t dash = spec.find('-');
  if (dash == std::string_view::npos) return {find_sample_column(spec), nullptr};
  const SampleColumn* a = find_sample_column(spec.substr(0, dash));
  const SampleColumn* b = find_sample_column(spec.substr(dash + 1));
  // A difference only of two columns in one unit (an angle minus an angle).
  if (a == nullptr || b == nullptr || std::string_view(a->unit) != b->unit) return {};
  return {a, b};
}

QString short_axis_label(const PlotSpec& spec) {
  const SampleColumn* c = spec.y.empty() ? nullptr : find_sample_column(spec.y.front());
  if (c == nullptr) return axis_label(spec);
  return QStringLiteral("%1 [%2]").arg(utf8(c->symbol), utf8(c->unit));
}

PanelParts add_panel(QCustomPlot* plot, int row, const PlotSpec& spec, bool last,
                     QCPMarginGroup* margins, const QString& font_family) {
  auto* rect = new QCPAxisRect(plot);
  // Its background is drawn on the background layer, under the grid and the ghost traces (which
  // are drawn on the grid layer); on the main layer it covered both.
  rect->setLayer(QStringLiteral("background"));
  plot->plotLayout()->addElement(row, 0, rect);
  rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  rect->axis(QCPAxis::atLeft)->setLabel(axis_label(spec));
  std::vector<QCPAxis*> values{rect->axis(QCPAxis::atLeft)};
  // Each further unit: an axis of its own right of the data (the first the rect's own, the
  // others added outside it), without a grid of its own.
  for (const std::string& unit : workbench::right_axis_units(spec)) {
    QCPAxis* right =
        values.size() == 1 ? rect->axis(QCPAxis::atRight) : rect->addAxis(QCPAxis::atRight);
    right->setVisible(true);
    right->grid()->setVisible(false);
    right->setLabel(right_axis_label(spec, unit));
    values.push_back(right);
  }
  if (spec.x != "t") {
    rect->axis(QCPAxis::atBottom)->setLabel(x_label(spec.x));
  } else if (last) {
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("t [s]"));
  }
  // The legend right of the data (never over a trace), at the top of a cell as tall as its row;
  // the spacer below it takes the rest of the height.
  auto* cell = new QCPLayoutGrid;
  plot->plotLayout()->addElement(row, 1, cell);
  auto* legend = new QCPLegend;
  cell->addElement(0, 0, legend);
  cell->addElement(1, 0, new QCPLayoutElement(plot));
  cell->setRowStretchFactor(0, 0.001);
  cell->setRowSpacing(0);
  cell->setMargins(QMargins(0, 6, 4, 0));
  legend->setLayer(QStringLiteral("legend"));
  legend->setVisible(true);
  legend->setFont(QFont(font_family, 8));
  legend->setRowSpacing(0);
  legend->setFillOrder(QCPLayoutGrid::foRowsFirst);
  plot->plotLayout()->setColumnStretchFactor(1, 0.001);  // as wide as the widest legend
  plot->plotLayout()->setColumnSpacing(4);
  return {rect, legend, std::move(values)};
}

QCPItemStraightLine* add_cursor(QCustomPlot* plot, QCPAxisRect* rect) {
  auto* cursor = new QCPItemStraightLine(plot);
  cursor->setClipAxisRect(rect);
  for (QCPItemPosition* pos : {cursor->point1, cursor->point2}) {
    pos->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    pos->setTypeY(QCPItemPosition::ptAxisRectRatio);
  }
  cursor->setVisible(false);
  return cursor;
}

QCPItemText* add_hover_label(QCustomPlot* plot, const QString& font_family) {
  auto* label = new QCPItemText(plot);
  label->setLayer(QStringLiteral("legend"));  // over the traces
  label->setClipToAxisRect(false);
  label->position->setType(QCPItemPosition::ptAbsolute);
  label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  label->setTextAlignment(Qt::AlignLeft);
  label->setFont(QFont(font_family, 8));
  label->setPadding(QMargins(4, 2, 4, 2));
  label->setVisible(false);
  return label;
}

QColor trace_color(int i) {
  static const QColor colors[] = {QColor(31, 119, 180),  QColor(214, 39, 40),   QColor(44, 160, 44),
                                  QColor(255, 127, 14),  QColor(148, 103, 189), QColor(140, 86, 75),
                                  QColor(227, 119, 194), QColor(23, 190, 207)};
  constexpr int n = static_cast<int>(std::size(colors));
  return colors[((i % n) + n) % n];
}

Qt::PenStyle trace_style(int i) {
  static const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine,
                                        Qt::DashDotDotLine};
  constexpr int n = static_cast<int>(std::size(styles));
  return styles[((i % n) + n) % n];
}

void style_panel(const PanelParts& panel, QCPItemStraightLine* cursor, QCPItemText* hover,
                 const QPalette& palette) {
  QCPAxisRect* rect = panel.rect;
  const QColor base = palette.color(QPalette::Base), text = palette.color(QPalette::Text);
  QColor grid = palette.color(QPalette::Mid);
  grid.setAlpha(110);
  rect->setBackground(base);
  for (QCPAxis* a : rect->axes()) {
    a->setBasePen(QPen(text, 0));
    a->setTickPen(QPen(text, 0));
    a->setSubTickPen(QPen(text, 0));
    a->setTickLabelColor(text);
    a->setLabelColor(text);
    a->grid()->setPen(QPen(grid, 0, Qt::DotLine));
    a->grid()->setZeroLinePen(QPen(grid, 0));
  }
  if (QCPLegend* legend = panel.legend) {
    legend->setBrush(base);
    legend->setBorderPen(QPen(grid, 0));
    legend->setTextColor(text);
  }
  if (cursor != nullptr) cursor->setPen(QPen(palette.color(QPalette::Highlight), 0));
  if (hover != nullptr) {
    QColor fill = base;
    fill.setAlpha(235);
    hover->setBrush(fill);
    hover->setPen(QPen(text, 0));
    hover->setColor(text);
  }
}

bool export_plot(QCustomPlot* plot, const QString& path, int w, int h, double png_scale,
                 QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (suffix == QStringLiteral("png")) {
    ok = plot->savePng(path, w, h, png_scale);
  } else if (suffix == QStringLiteral("pdf")) {
    ok = plot->savePdf(path, w, h);
  } else if (suffix == QStringLiteral("svg")) {
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(QSize(w, h));
    svg.setViewBox(QRect(0, 0, w, h));
    svg.setTitle(QStringLiteral("VSA Workbench plot"));
    QCPPainter painter;
    ok = painter.begin(&svg);
    if (ok) {
      plot->toPainter(&painter, w, h);
      ok = painter.end();
    }
  } else {
    if (error != nullptr) {
      *error = QCoreApplication::translate("PlotView",
                                           "unknown image format \"%1\" (use .png, .svg or .pdf)")
                   .arg(suffix);
    }
    return false;
  }
  if (!ok && error != nullptr) {
    *error = QCoreApplication::translate("PlotView", "could not write %1").arg(path);
  }
  return ok;
}

}  // namespace vsa::widgets
