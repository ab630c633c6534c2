#pragma once
// How a PlotView looks and leaves the program: its panels (an axis rect with labels from the
// columns' units, and its legend in a column right of the data, so it never covers a trace), a
// cursor line and its read-out, the system palette on them, the trace colours, and export of the
// whole plot to PNG, PDF (QCustomPlot) or SVG (QSvgGenerator).
#include <QColor>
#include <QPalette>
#include <QString>
#include <Qt>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

class QCustomPlot;
class QCPAxis;
class QCPAxisRect;
class QCPItemStraightLine;
class QCPItemText;
class QCPLegend;
class QCPMarginGroup;

namespace vsa::widgets {

// A panel's x: one column, or the difference of two ("theta_pm-theta": the transmission's
// deflection θ_pm − θ). `minus` is null for a plain column; `column` is null for an unknown name.
struct XColumn {
  const SampleColumn* column = nullptr;
  const SampleColumn* minus = nullptr;
};
XColumn x_column(std::string_view spec);

struct PanelParts {
  QCPAxisRect* rect = nullptr;
  QCPLegend* legend = nullptr;
  std::vector<QCPAxis*> values;  // the value axes: [0] the left one, [k] the k-th right one
};
// A new panel for `spec` in row `row` of `plot`: y labelled "title [unit of the first column]", x
// by its column ("t [s]" on the last time panel only), the y2 columns on right axes, one per unit
// (workbench::right_axis_units) labelled right_axis_label, its legend right of it in column 1.
PanelParts add_panel(QCustomPlot* plot, int row, const PlotSpec& spec, bool last,
                     QCPMarginGroup* margins, const QString& font_family);
// The label of a panel's right axis for `unit`: "ω, ω_pm [rad/s]" of its y2 columns in that unit
// (empty without).
QString right_axis_label(const PlotSpec& spec, const std::string& unit);
// The y label of a panel too short for its full label: "symbol [unit]" of its first column.
QString short_axis_label(const PlotSpec& spec);
// A hidden vertical cursor line across a time panel.
QCPItemStraightLine* add_cursor(QCustomPlot* plot, QCPAxisRect* rect);
// A hidden box of text beside the cursor (placed in pixels), for the values at the cursor.
QCPItemText* add_hover_label(QCustomPlot* plot, const QString& font_family);

// The i-th trace colour (an eight-colour cycle that reads on light and dark backgrounds).
QColor trace_color(int i);
// The i-th line style (solid, dashed, dotted, …): columns of one panel when colour tells the
// variants apart.
Qt::PenStyle trace_style(int i);
// Background, axes, grid, legend, cursor and read-out of one panel in the colours of `palette`.
void style_panel(const PanelParts& panel, QCPItemStraightLine* cursor, QCPItemText* hover,
                 const QPalette& palette);
// Writes `plot` as `path` (.png, .pdf or .svg) at w × h (PNG: times `png_scale` pixels); false
// with `error` set if not.
bool export_plot(QCustomPlot* plot, const QString& path, int w, int h, double png_scale,
                 QString* error);

}  // namespace vsa::widgets
