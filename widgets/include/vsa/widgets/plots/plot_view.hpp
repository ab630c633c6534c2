#pragma once
// A stack of QCustomPlot panels on one shared time axis (or X–Y panels for a non-time x column).
// A panel shows columns of vsa::Sample; a series is one run drawn in every panel: the live run, a
// study variant, the pinned reference or the faint ghost of the previous result.
#include <QString>
#include <QWidget>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/workbench/plot_layout.hpp"
#include "vsa/workbench/trace_store.hpp"

class QCustomPlot;
class QDragEnterEvent;
class QDragMoveEvent;
class QDropEvent;
class QCPAbstractPlottable;
class QCPAxis;
class QCPAxisRect;
class QCPAbstractLegendItem;
class QCPItemStraightLine;
class QCPItemText;
class QCPLegend;
class QCPRange;
class QCPTextElement;
class QKeyEvent;
class QMouseEvent;

namespace vsa::widgets {

enum class SeriesRole { kRun, kReference, kGhost };

class PlotView : public QWidget {
  Q_OBJECT

 public:
  explicit PlotView(QWidget* parent = nullptr);

  // Replaces every panel (and every series). A panel's y2 columns are drawn on axes right of its
  // data, one per unit.
  void setPanels(const std::vector<PlotSpec>& panels);
  std::size_t panelCount() const { return panels_.size(); }
  const PlotSpec& panelSpec(int panel) const {
    return panels_.at(static_cast<std::size_t>(panel)).spec;
  }

  // A free layout (issue 16): a right click on a panel offers its signals, its place, its x and
  // a reset; a signal dropped from the signal list (mime type kSignalMime, the column's CSV name)
  // on a panel's data goes into it, on the axis below its data into a new panel below it, and
  // elsewhere into a new panel at the bottom. The view only asks (layoutEditRequested); the model
  // edits the layout and the view's owner lays it out again.
  static constexpr const char* kSignalMime = "application/x-vsa-signal";
  void setLayoutEditable(bool on);
  bool layoutEditable() const { return editable_; }
  // The panel whose row (its axes, labels and legend) holds `pos`, in the view's pixels; -1 if
  // none.
  int panelAt(const QPoint& pos) const;
  // What a signal dropped at `pos` would do.
  workbench::LayoutEdit dropEdit(const QPoint& pos, const std::string& column) const;
  // A title row above the panels (empty removes it).
  void setTitle(const QString& title);
  QString title() const;

  // A new series drawn in every panel; returns its index. An empty label names traces by column.
  // A run series gets a colour per column, or with `colour` >= 0 that one colour in every panel
  // (trace_color(colour): one per study variant) and a line style per column.
  int addSeries(const QString& label, SeriesRole role, int colour = -1);
  // Room for `points` samples in every trace of `series`, so that appending a live run of that
  // length never reallocates (and copies) the traces' data on the GUI thread.
  void reserveSeries(int series, int points);
  // A complete run. A trace that is zero throughout (T̂d of a law without an observer) is not
  // drawn and has no legend entry.
  void setSeriesData(int series, std::span<const Sample> samples);
  // A complete run kept in a TraceStore (shared, not copied). Its time traces hold only what the
  // visible range needs, re-read just before a frame whose range or width changed: the raw
  // samples when the range holds at most kRawSamplesPerPixel per pixel column, else one min and
  // one max per pixel column from the store's envelope (a chattering torque is drawn as its band
  // at any zoom). X–Y traces get every n-th raw sample, at most kCurvePoints.
  void setSeriesData(int series, const workbench::TraceStore& samples);
  // A stored series drawn at its samples' time + t_offset_s (an imported log moved onto the runs'
  // time); the read-outs, the cursors' statistics and the spectra see it where it is drawn.
  void setSeriesOffset(int series, double t_offset_s);
  static constexpr int kRawSamplesPerPixel = 4;
  static constexpr int kCurvePoints = 20000;
  // The store of a series set from a TraceStore has grown by `samples` (the live run, appended
  // by the model): the bounds take them in and the next frame fills the window from the store;
  // X–Y traces append every n-th of them (at most 2 × kCurvePoints points, thinned as it grows).
  void storeGrew(int series, std::span<const Sample> samples);
  // More samples of a streaming run (every trace stays drawn).
  void appendSeriesData(int series, std::span<const Sample> samples);
  void removeSeries(SeriesRole role);
  void clearSeries();
  int seriesCount() const { return static_cast<int>(series_.size()); }
  // Points of one trace (series, panel, column index in that panel), for tests and read-outs.
  int pointCount(int series, int panel, int column) const;
  SeriesRole seriesRole(int series) const;
  // The drawn object of one trace (series, panel, column index in that panel).
  QCPAbstractPlottable* plottable(int series, int panel, int column) const;
  QCPLegend* legend(int panel) const { return panels_.at(static_cast<std::size_t>(panel)).legend; }
  QCPAxisRect* axisRect(int panel) const {
    return panels_.at(static_cast<std::size_t>(panel)).rect;
  }

  // The run's time span: shown by every time panel now and whenever autoscale is on (autoscale
  // fits the values in it, and the x range of X–Y panels).
  void setTimeRange(double t0, double t1);
  // Shows [t0, t1] of the time span as a user's zoom does: autoscale off until it is asked for.
  void zoomTime(double t0, double t1);
  void setAutoscale(bool on);
  bool autoscale() const { return autoscale_; }
  std::pair<double, double> timeRange() const;

  // Queued redraw (coalesced by Qt): call after changing data.
  void redraw();

  // PNG exports have kPngScale × the pixels of the size shown (sharp on print and HiDPI).
  static constexpr double kPngScale = 2.0;
  // Writes the panels as PNG, SVG or PDF (by the file's suffix) at the size shown (a hidden view
  // at 800 × 260 per panel), or at width × height (then PNG at scale 1), without the cursor and
  // its read-out. False with a message on failure.
  bool exportImage(const QString& path, QString* error, int width = 0, int height = 0);

  QCustomPlot* customPlot() const { return plot_; }

  // The values of the hovered panel's traces at time t, e.g. "t = 1.250 s │ θ = 0.38 rad, …";
  // empty for an X–Y panel or when no trace has data there.
  QString readoutAt(int panel, double t) const;
  // Draws the cursor line at time t in every time panel (NaN hides it).
  void setCursor(double t);
  // The box beside the cursor with the hovered panel's values (one line per trace).
  QCPItemText* hoverLabel() const { return hover_; }

  // Measure (issue 16): two cursors, A and B, across every time panel. A press within kGrabPx of
  // one drags it; a click places the selected one; [ selects A, ] selects B, ← and → move the
  // selected one by a pixel column (with Shift by ten). MeasurePanel reads the window between.
  static constexpr int kGrabPx = 5;
  void setMeasuring(bool on);
  bool measuring() const { return measuring_; }
  void setMeasureCursor(int which, double t_s);  // which: 0 is A, 1 is B
  double measureCursor(int which) const { return measure_t_s_.at(static_cast<std::size_t>(which)); }
  int selectedCursor() const { return selected_cursor_; }
  // A drawn time trace of a run or the reference (ghosts and hidden traces are left out).
  struct TraceRef {
    int series = 0, panel = 0, column = 0;
    QString name, unit;
    QString sample_column;  // its name in the CSV, e.g. "T_pm"
  };
  std::vector<TraceRef> measurableTraces() const;

  // A triggered capture shown (issue 16): a vertical line at the trigger instant t_s in every time
  // panel and a horizontal one at `level` in the panels that draw `column` (a CSV name, e.g.
  // "e1"). NaN t_s hides both.
  void setTriggerMarks(double t_s, const QString& column, double level);
  double triggerMarkTime() const { return trigger_t_s_; }  // s, NaN when none is shown
  // The level line of a panel, or nullptr when the panel has none.
  QCPItemStraightLine* triggerLevelLine(int panel) const {
    return panels_.at(static_cast<std::size_t>(panel)).trigger_level;
  }
  // The raw samples of a trace with t0 ≤ t ≤ t1: a stored run's read from its TraceStore (never
  // the envelope drawn), else the trace's points, which are every sample appended.
  void rawWindow(const TraceRef& trace, double t0_s, double t1_s, std::vector<double>& t_s,
                 std::vector<double>& y) const;

 signals:
  // The cursor read-out while the mouse moves over a panel.
  void readout(const QString& text);
  // A measure cursor moved, was selected, or Measure was switched on or off.
  void measureCursorsChanged();
  // The user asked for another layout (setLayoutEditable).
  void layoutEditRequested(const vsa::workbench::LayoutEdit& edit);
  void layoutResetRequested();

 protected:
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dragMoveEvent(QDragMoveEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  struct Trace {
    QCPAbstractPlottable* plottable = nullptr;
    double Sample::*x = nullptr;
    double Sample::*x_minus = nullptr;  // x is x − x_minus (a deflection) when set
    double Sample::*y = nullptr;
    bool curve = false;
    std::size_t axis = 0;  // the panel's value axis it is drawn on (0 left, k ≥ 1 a y2 unit's)
    // Bounds of all the data, kept as it is appended: autoscale over the whole run then reads
    // them instead of scanning every point each frame. Empty (lo > hi) without finite data.
    double x_lo = 1.0, x_hi = 0.0, y_lo = 1.0, y_hi = 0.0;
  };
  struct Series {
    SeriesRole role = SeriesRole::kRun;
    std::vector<std::vector<Trace>> traces;      // [panel][column]
    std::optional<workbench::TraceStore> store;  // set: the time traces are filled from it
    double t_offset_s = 0.0;                     // drawn at the store's t + t_offset_s
    // X–Y traces of a store: every curve_stride-th of the curve_seen samples so far.
    std::size_t curve_stride = 1, curve_seen = 0;
  };
  // What the stored series' time traces were filled for: a frame with another range or width
  // fills them again.
  struct Fill {
    double t0 = 0.0, t1 = 0.0;
    int width_px = 0;
    bool operator==(const Fill&) const = default;
  };
  struct Panel {
    PlotSpec spec;
    QCPAxisRect* rect = nullptr;
    QCPLegend* legend = nullptr;
    std::vector<QCPAxis*> values;  // [0] the left axis, [k] the k-th unit of its y2 columns
    QCPItemStraightLine* cursor = nullptr;
    std::array<QCPItemStraightLine*, 2> measure{};  // cursors A and B
    QCPItemStraightLine* trigger_t = nullptr;       // the trigger instant
    QCPItemStraightLine* trigger_level = nullptr;   // the trigger level
    QString label, short_label;  // the y label, and the one for a panel too short for it
    bool time_axis = true;
  };

  void fitValues();
  void fillStored();
  void fillWindow(Series& s, const QCPRange& range, int width_px);
  void hideZeroTraces(Series& s);
  void thinCurves(Series& s);
  void fitLayout();
  void applyPalette();
  void onMouseMove(QMouseEvent* event);
  void showHover(std::size_t panel, double t, double x_px);
  void toggleTrace(QCPAbstractLegendItem* item);
  void dimHiddenEntries();
  void dropTraces(Series& series);
  static void appendTrace(Trace& trace, std::span<const Sample> samples);
  static void widenBounds(Trace& trace, double x, double y);
  static void appendPoints(Trace& trace, const QVector<double>& xs, const QVector<double>& ys);
  void syncTimeAxes(QCPAxisRect* source);
  void showMeasureCursors();
  bool grabMeasureCursor(const QPoint& pos);
  void releaseMeasureCursor(const QPoint& pos);
  const Panel* timePanelAt(const QPoint& pos) const;
  void showPanelMenu(const QPoint& pos);

  QCustomPlot* plot_ = nullptr;
  QCPTextElement* title_ = nullptr;
  QCPItemText* hover_ = nullptr;
  std::vector<Panel> panels_;
  std::vector<Series> series_;
  bool autoscale_ = true;
  double span_t0_s_ = 0.0, span_t1_s_ = 0.0;  // the time span (empty: the axis as it is)
  QPoint press_pos_;                          // where the mouse went down (drag or click)
  bool syncing_ = false;
  bool stale_ = false;          // data changed while hidden
  std::optional<Fill> filled_;  // empty: the stored series must be filled at the next frame
  int color_cursor_ = 0;
  bool measuring_ = false;
  std::array<double, 2> measure_t_s_{0.0, 0.0};
  int selected_cursor_ = 0;
  int dragged_cursor_ = -1;  // the cursor the mouse holds, or -1
  double trigger_t_s_ = std::numeric_limits<double>::quiet_NaN();
  bool editable_ = false;
};

}  // namespace vsa::widgets
