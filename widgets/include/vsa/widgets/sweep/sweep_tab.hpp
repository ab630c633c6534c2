#pragma once
// The Sweep tab (issue 13): one or two keys of the live scenario swept on a grid (FROM:TO:N each,
// the CLI's `--grid`) on a pool of threads, with progress and Cancel, and one metric drawn as a
// heat map with its colour scale. Refused and diverged points are grey cells with a mark of their
// own; hovering a cell reads out its values and status; clicking a cell applies its two values to
// the live scenario and asks for the Live tab. The sweep runs in vsa::workbench::SweepJob
// (Qt-free); this widget only polls it and draws.
#include <QString>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>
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

namespace vsa::widgets {

class SweepTab : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kPollIntervalMs = 50;

  explicit SweepTab(workbench::Workbench& model, QWidget* parent = nullptr);
  ~SweepTab() override;

  QCustomPlot* plot() const { return plot_; }
  QCPColorMap* map() const { return map_; }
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
  };
  // `optional`: the axis may have no key (a sweep of the other key alone).
  Axis addAxis(const QString& name, const char* id, const char* key, const char* from,
               const char* to, const char* n, bool optional);
  void run();
  void poll();
  void draw();
  std::size_t rows() const;  // the map's cells per column: the y key's N, or 1 without one
  // The point drawn in the cell under the pixel, if it ran.
  const workbench::SweepPoint* pointAt(const QPoint& pixel) const;
  void hover(QMouseEvent* event);
  void click(QMouseEvent* event);
  void showMessage(const QString& text, bool error);
  QString pointText(const workbench::SweepPoint& p) const;

  workbench::Workbench& model_;
  Axis x_, y_;
  QComboBox* metric_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* message_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QCPColorMap* map_ = nullptr;
  QCPColorScale* scale_ = nullptr;
  QCPGraph* invalid_ = nullptr;   // a cross on every refused cell
  QCPGraph* diverged_ = nullptr;  // a ring on every diverged (or failed) cell
  QTimer poll_timer_;
  std::unique_ptr<workbench::SweepJob> job_;
  std::vector<std::optional<workbench::SweepPoint>> points_;  // by point index
};

}  // namespace vsa::widgets
