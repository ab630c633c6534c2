#pragma once
// The Sweep tab (issue 13): one or two keys of the live scenario swept on a grid (FROM:TO:N each,
// the CLI's `--grid`) or sampled Monte Carlo (normal:MEAN:SD or uniform:LO:HI each, N samples from
// a seed, the CLI's `--random`) on a pool of threads, with progress and Cancel. One metric is drawn
// with its colour scale: a heat map for a grid, a disc per sample for Monte Carlo. Refused and
// diverged points are grey with a mark of their own; a summary line gives the metric's mean and SD
// and the share refused and diverged; hovering a point reads out its values and status; clicking
// one applies its values to the live scenario and asks for the Live tab. The sweep runs in
// vsa::workbench::SweepJob (Qt-free); this widget only polls it and draws.
#include <QString>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "vsa/workbench/sweep_job.hpp"
#include "vsa/workbench/workbench.hpp"

class QComboBox;
class QCustomPlot;
class QCPColorMap;
class QCPColorScale;
class QCPGraph;
class QLabel;
class QLineEdit;
class QMouseEvent;
class QProgressBar;
class QPushButton;
class QFormLayout;

namespace vsa::widgets {

class SampleScatter;

class SweepTab : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kPollIntervalMs = 50;

  explicit SweepTab(workbench::Workbench& model, QWidget* parent = nullptr);
  ~SweepTab() override;

  QCustomPlot* plot() const { return plot_; }
  QCPColorMap* map() const { return map_; }
  SampleScatter* scatter() const { return scatter_; }
  // The job of the last Run (null before the first); for the tests and Export.
  const workbench::SweepJob* job() const { return job_.get(); }
  // The sweep's points, rows and metric values as `vsa-sim sweep` writes them; false with the
  // reason shown.
  bool exportCsv(const QString& path);

 signals:
  void message(const QString& text, bool error);
  void showLive();  // a cell was applied to the live scenario

 private:
  struct Axis {
    QComboBox* key = nullptr;
    QLineEdit* from = nullptr;
    QLineEdit* to = nullptr;
    QLineEdit* n = nullptr;
    QComboBox* distribution = nullptr;  // Monte Carlo: "normal" or "uniform"
    QLineEdit* a = nullptr;             // normal: mean; uniform: lo
    QLineEdit* b = nullptr;             // normal: SD; uniform: hi
    QFormLayout* form = nullptr;
  };
  // `optional`: the axis may have no key (a sweep of the other key alone).
  Axis addAxis(const QString& name, const char* id, const char* key, const char* from,
               const char* to, const char* n, bool optional);
  bool monteCarlo() const;  // the mode chosen (the job's may differ until Run)
  void showMode();
  void run();
  void poll();
  void draw();
  std::size_t rows() const;  // the map's cells per column: the y key's N, or 1 without one
  void drawSummary(std::size_t metric, bool shown);
  // The point drawn in the cell under the pixel, if it ran.
  const workbench::SweepPoint* pointAt(const QPoint& pixel) const;
  void hover(QMouseEvent* event);
  void click(QMouseEvent* event);
  void showMessage(const QString& text, bool error);
  QString pointText(const workbench::SweepPoint& p) const;

  workbench::Workbench& model_;
  Axis x_, y_;
  QComboBox* mode_ = nullptr;
  QWidget* samples_box_ = nullptr;
  QLineEdit* samples_ = nullptr;
  QLineEdit* seed_ = nullptr;
  QComboBox* metric_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* message_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QCPColorMap* map_ = nullptr;
  QCPColorScale* scale_ = nullptr;
  SampleScatter* scatter_ = nullptr;  // the Monte Carlo samples
  QCPGraph* invalid_ = nullptr;       // a cross on every refused cell
  QCPGraph* diverged_ = nullptr;      // a ring on every diverged (or failed) cell
  QTimer poll_timer_;
  std::unique_ptr<workbench::SweepJob> job_;
  std::vector<std::optional<workbench::SweepPoint>> points_;  // by point index
  // Monte Carlo: the axes' ranges (lower, upper), holding every sample of the run.
  std::pair<double, double> mc_x_{0.0, 1.0}, mc_y_{-0.5, 0.5};
};

}  // namespace vsa::widgets
