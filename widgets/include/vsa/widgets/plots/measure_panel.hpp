#pragma once
// Measure (issue 16, items 2 and 3): what lies between a PlotView's two cursors. The read-out of
// t_A, t_B, Δt and 1/Δt; a table with a row per drawn trace (Δy = y(B) − y(A), min, max, mean, RMS,
// peak-to-peak) that Copy (Ctrl+C) puts on the clipboard as tab-separated text; and the amplitude
// spectrum or PSD of one trace over the window on a logarithmic frequency axis, with its dominant
// peak marked and read out. The numbers come from vsa::measure (core) over the raw samples.
#include <QString>
#include <QTimer>
#include <QWidget>
#include <vector>

#include "vsa/widgets/plots/plot_view.hpp"

class QComboBox;
class QCustomPlot;
class QCPGraph;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace vsa::widgets {

class MeasurePanel : public QWidget {
  Q_OBJECT

 public:
  explicit MeasurePanel(QWidget* parent = nullptr);

  // The plot measured (nullptr: none; the panel says where Measure works).
  void setView(PlotView* view);
  PlotView* view() const { return view_; }
  // Measures again after delay_ms, at the next pass of the event loop by default (coalesced: a
  // drag costs one measurement per pass, not one per event; a live run's frames ask with a delay).
  void scheduleRefresh(int delay_ms = 0);
  static constexpr int kLiveRefreshMs = 100;  // while a live run grows: ten measurements a second
  // Measures now.
  void refresh();
  // The table as tab-separated text, a header row first, the values at full precision.
  QString tableText() const;
  void copy();

  QCustomPlot* spectrumPlot() const { return spectrum_; }

 private:
  void measureSpectrum();

  PlotView* view_ = nullptr;
  std::vector<PlotView::TraceRef> traces_;  // the table's rows
  QLabel* readout_ = nullptr;
  QTableWidget* table_ = nullptr;
  QComboBox* trace_ = nullptr;
  QComboBox* scaling_ = nullptr;
  QComboBox* window_ = nullptr;
  QSpinBox* segments_ = nullptr;
  QDoubleSpinBox* from_hz_ = nullptr;
  QLabel* peak_ = nullptr;
  QCustomPlot* spectrum_ = nullptr;
  QCPGraph* curve_ = nullptr;
  QCPGraph* peak_mark_ = nullptr;
  QTimer pending_;
};

}  // namespace vsa::widgets
