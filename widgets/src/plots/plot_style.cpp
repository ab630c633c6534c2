#include "vsa/widgets/plots/plot_style.hpp"

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QFileInfo>
#include <QSvgGenerator>
#include <iterator>
#include <string_view>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/utf8.hpp"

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

QCPAxisRect* add_panel(QCustomPlot* plot, int row, const PlotSpec& spec, bool last,
                       QCPMarginGroup* margins, const QString& font_family) {
  auto* rect = new QCPAxisRect(plot);
  plot->plotLayout()->addElement(row, 0, rect);
  rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  rect->axis(QCPAxis::atLeft)->setLabel(axis_label(spec));
  if (spec.x != "t") {
    const SampleColumn* xc = find_sample_column(spec.x);
    rect->axis(QCPAxis::atBottom)
        ->setLabel(xc ? QStringLiteral("%1 [%2]").arg(utf8(xc->symbol), utf8(xc->unit))
                      : QString::fromStdString(spec.x));
  } else if (last) {
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("t [s]"));
  }
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer(QStringLiteral("legend"));
  legend->setVisible(true);
  legend->setFont(QFont(font_family, 8));
  legend->setRowSpacing(0);
  return rect;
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

QColor trace_color(int i) {
  static const QColor colors[] = {QColor(31, 119, 180),  QColor(214, 39, 40),   QColor(44, 160, 44),
                                  QColor(255, 127, 14),  QColor(148, 103, 189), QColor(140, 86, 75),
                                  QColor(227, 119, 194), QColor(23, 190, 207)};
  constexpr int n = static_cast<int>(std::size(colors));
  return colors[((i % n) + n) % n];
}

void style_panel(QCPAxisRect* rect, QCPItemStraightLine* cursor, const QPalette& palette) {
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
  if (auto* legend = qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(0))) {
    QColor fill = base;
    fill.setAlpha(210);
    legend->setBrush(fill);
    legend->setBorderPen(QPen(text, 0));
    legend->setTextColor(text);
  }
  if (cursor != nullptr) cursor->setPen(QPen(palette.color(QPalette::Highlight), 0));
}

bool export_plot(QCustomPlot* plot, const QString& path, int w, int h, QString* error) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  bool ok = false;
  if (suffix == QStringLiteral("png")) {
    ok = plot->savePng(path, w, h);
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
