#pragma once
// How a PlotView looks and leaves the program: the system palette on an axis rect, the trace
// colours, and export of the whole plot to PNG, PDF (QCustomPlot) or SVG (QSvgGenerator).
#include <QColor>
#include <QPalette>
#include <QString>

class QCustomPlot;
class QCPAxisRect;
class QCPItemStraightLine;

namespace vsa::widgets {

// The i-th trace colour (an eight-colour cycle that reads on light and dark backgrounds).
QColor trace_color(int i);
// Background, axes, grid, legend and cursor of one panel in the colours of `palette`.
void style_panel(QCPAxisRect* rect, QCPItemStraightLine* cursor, const QPalette& palette);
// Writes `plot` as `path` (.png, .pdf or .svg) at w × h pixels; false with `error` set if not.
bool export_plot(QCustomPlot* plot, const QString& path, int w, int h, QString* error);

}  // namespace vsa::widgets
