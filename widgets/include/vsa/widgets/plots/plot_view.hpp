#pragma once
// A stack of QCustomPlot panels on one shared time axis (or X–Y panels for a non-time x column).
// A panel shows columns of vsa::Sample; a series is one run drawn in every panel: the live run, a
// study variant, the pinned reference or the faint ghost of the previous result.
#include <QString>
#include <QWidget>
#include <span>
#include <string>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

class QCustomPlot;
class QCPAbstractPlottable;
class QCPAxisRect;
class QCPItemStraightLine;
class QCPTextElement;
class QMouseEvent;

namespace vsa::widgets {

enum class SeriesRole { kRun, kReference, kGhost };

class PlotView : public QWidget {
  Q_OBJECT

 public:
  explicit PlotView(QWidget* parent = nullptr);

  // Replaces every panel (and every series).
  void setPanels(const std::vector<PlotSpec>& panels);
  std::size_t panelCount() const { return panels_.size(); }
  // A title row above the panels (empty removes it).
  void setTitle(const QString& title);
  QString title() const;

  // A new series drawn in every panel; returns its index. An empty label names traces by column.
  int addSeries(const QString& label, SeriesRole role);
  // Room for `points` samples in every trace of `series`, so that appending a live run of that
  // length never reallocates (and copies) the traces' data on the GUI thread.
  void reserveSeries(int series, int points);
  void setSeriesData(int series, std::span<const Sample> samples);
  void appendSeriesData(int series, std::span<const Sample> samples);
  void removeSeries(SeriesRole role);
  void clearSeries();
  int seriesCount() const { return static_cast<int>(series_.size()); }
  // Points of one trace (series, panel, column index in that panel), for tests and read-outs.
  int pointCount(int series, int panel, int column) const;

  // Time range shown by every time panel; autoscale fits the values (and the x range of X–Y
  // panels).
  void setTimeRange(double t0, double t1);
  void setAutoscale(bool on);
  bool autoscale() const { return autoscale_; }
  std::pair<double, double> timeRange() const;

  // Queued redraw (coalesced by Qt): call after changing data.
  void redraw();

  // Writes the panels as PNG, SVG or PDF (by the file's suffix). False with a message on failure.
  bool exportImage(const QString& path, QString* error, int width = 0, int height = 0);

  QCustomPlot* customPlot() const { return plot_; }

  // The values of the hovered panel's traces at time t, e.g. "t = 1.250 s │ θ = 0.38 rad, …";
  // empty for an X–Y panel or when no trace has data there.
  QString readoutAt(int panel, double t) const;
  // Draws the cursor line at time t in every time panel (NaN hides it).
  void setCursor(double t);

 signals:
  // The cursor read-out while the mouse moves over a panel.
  void readout(const QString& text);

 protected:
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  struct Trace {
    QCPAbstractPlottable* plottable = nullptr;
    double Sample::*x = nullptr;
    double Sample::*y = nullptr;
    bool curve = false;
    // Bounds of all the data, kept as it is appended: autoscale over the whole run then reads
    // them instead of scanning every point each frame. Empty (lo > hi) without finite data.
    double x_lo = 1.0, x_hi = 0.0, y_lo = 1.0, y_hi = 0.0;
  };
  struct Series {
    SeriesRole role = SeriesRole::kRun;
    std::vector<std::vector<Trace>> traces;  // [panel][column]
  };
  struct Panel {
    PlotSpec spec;
    QCPAxisRect* rect = nullptr;
    QCPItemStraightLine* cursor = nullptr;
    bool time_axis = true;
  };

  void fitValues();
  void applyPalette();
  void onMouseMove(QMouseEvent* event);
  void dropTraces(Series& series);
  void syncTimeAxes(QCPAxisRect* source);

  QCustomPlot* plot_ = nullptr;
  QCPTextElement* title_ = nullptr;
  std::vector<Panel> panels_;
  std::vector<Series> series_;
  bool autoscale_ = true;
  bool syncing_ = false;
  bool stale_ = false;  // data changed while hidden
  int color_cursor_ = 0;
};

}  // namespace vsa::widgets
