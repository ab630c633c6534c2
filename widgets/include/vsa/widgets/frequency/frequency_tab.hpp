#pragma once
// The Frequency tab (issue 14): the Bode plot of the linearised plant T_pm → θ_pm, θ or θ̇ of the
// current scenario and, for a closed loop, the sampled loop gain L (S and T on request), with the
// load mode, the antiresonance and the transmission mode marked and the margins read out. The
// curves follow every scenario edit (recomputed once per event-loop pass); a measured FRF from a
// CSV log is estimated off the GUI thread and overlaid with its coherence; Pin keeps the curves
// as a grey ghost; Export CSV writes the columns of `vsa-sim bode`. The maths is vsa::core's
// (linearise.hpp, frequency_response.hpp); this widget only draws it.
#include <QFutureWatcher>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "vsa/core/frequency_response.hpp"
#include "vsa/workbench/workbench.hpp"

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QLabel;
class QLineEdit;
class QPushButton;

namespace vsa::widgets {

class FrequencyTab : public QWidget {
  Q_OBJECT

 public:
  // The model's grid: 0.1 Hz to 10 kHz (the transmission mode sits at 1.8–3.6 kHz), log-spaced.
  static constexpr double kFromHz = 0.1;
  static constexpr double kToHz = 10000.0;
  static constexpr int kPoints = 1000;
  // Measured points below this coherence are drawn faded: the estimate is not to be trusted.
  static constexpr double kGoodCoherence = 0.95;

  explicit FrequencyTab(workbench::Workbench& model, QWidget* parent = nullptr);
  ~FrequencyTab() override;

  QCustomPlot* plot() const { return plot_; }
  // Asks for a recompute from the current scenario; edits within one event-loop pass (a slider
  // drag) are drawn once.
  void scenarioChanged();
  // Writes the curves shown (the columns of `vsa-sim bode`); false with the reason shown.
  bool exportCsv(const QString& path);
  // Starts the H1 estimate of `path` (a `vsa-sim run` CSV or a bench log) off the GUI thread.
  void loadMeasured(const QString& path);

 signals:
  void message(const QString& text, bool error);
  void measuredShown();  // the measured FRF is drawn, or its error shown

 private:
  struct Marker {
    QCPItemStraightLine* magnitude = nullptr;
    QCPItemStraightLine* phase = nullptr;
    QCPItemText* label = nullptr;
  };
  struct Measured {
    Frf frf;
    std::string error;
  };

  void recompute();
  void drawModel();
  void drawMeasured(const Measured& m);
  void pin();
  void showMessage(const QString& text, bool error);
  Marker addMarker(const char* name, double label_y);
  void placeMarker(Marker& m, double f_hz, const QString& text);
  void rescale();

  workbench::Workbench& model_;
  QTimer recompute_timer_;
  QCustomPlot* plot_ = nullptr;
  QCPAxisRect* magnitude_rect_ = nullptr;
  QCPAxisRect* phase_rect_ = nullptr;
  QCPAxisRect* coherence_rect_ = nullptr;
  QCPGraph* model_magnitude_ = nullptr;
  QCPGraph* model_phase_ = nullptr;
  QCPGraph* loop_magnitude_ = nullptr;
  QCPGraph* loop_phase_ = nullptr;
  QCPGraph* sensitivity_ = nullptr;
  QCPGraph* complementary_ = nullptr;
  QCPGraph* ghost_magnitude_ = nullptr;  // null until Pin
  QCPGraph* ghost_phase_ = nullptr;
  QCPGraph* measured_magnitude_ = nullptr;  // coherence ≥ kGoodCoherence
  QCPGraph* measured_phase_ = nullptr;
  QCPGraph* faded_magnitude_ = nullptr;  // coherence < kGoodCoherence
  QCPGraph* faded_phase_ = nullptr;
  QCPGraph* coherence_ = nullptr;
  QCPItemText* no_measurement_ = nullptr;  // in the empty coherence plot
  Marker load_mode_, antiresonance_, transmission_;
  QComboBox* output_ = nullptr;
  QCheckBox* show_st_ = nullptr;
  QLineEdit* frf_input_ = nullptr;
  QLineEdit* frf_output_ = nullptr;
  QPushButton* load_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* message_ = nullptr;
  QFutureWatcher<Measured> measuring_;
  // What is drawn, for Export.
  PlantBode plant_;
  std::optional<LoopBode> loop_;
};

}  // namespace vsa::widgets
