#pragma once
// How a PlotView looks and leaves the program: its panels (an axis rect with labels from the
// columns' units and a legend; a cursor line), the system palette on them, the trace colours,
// and export of the whole plot to PNG, PDF (QCustomPlot) or SVG (QSvgGenerator).
#include <QColor>
#include <QPalette>
#include <QString>

#include "vsa/core/scenario.hpp"

class QCustomPlot;
class QCPAxisRect;
class QCPItemStraightLine;
class QCPMarginGroup;

namespace vsa::widgets {

// A new panel for `spec` in row `row` of `plot`: y labelled "title [unit of the first column]", x
// by its column ("t [s]" on the last time panel only), a legend at the top right.
QCPAxisRect* add_panel(QCustomPlot* plot, int row, const PlotSpec& spec, bool last,
                       QCPMarginGroup* margins, const QString& font_family);
// A hidden vertical cursor line across a time panel.
QCPItemStraightLine* add_cursor(QCustomPlot* plot, QCPAxisRect* rect);

// The i-th trace colour (an eight-colour cycle that reads on light and dark backgrounds).
QColor trace_color(int i);
// Background, axes, grid, legend and cursor of one panel in the colours of `palette`.
void style_panel(QCPAxisRect* rect, QCPItemStraightLine* cursor, const QPalette& palette);
// Writes `plot` as `path` (.png, .pdf or .svg) at w × h pixels; false with `error` set if not.
bool export_plot(QCustomPlot* plot, const QString& path, int w, int h, QString* error);

}  // namespace vsa::widgets
