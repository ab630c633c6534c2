#pragma once
// The Trigger row above a live plot (issue 16): which column, the level, the edge, single / normal
// / auto, the pre-trigger share and the window, Run (Arm in single mode) and Stop, and what the
// trigger is doing. It forwards the samples the plot draws to vsa::TriggeredCapture (the Qt-free
// engine) and says when a capture is ready; the plot's owner shows it.
#include <QString>
#include <QWidget>
#include <optional>
#include <span>

#include "vsa/core/sample.hpp"
#include "vsa/core/trigger.hpp"

class QComboBox;
class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSpinBox;

namespace vsa::widgets {

class NumberField;

class TriggerBar : public QWidget {
  Q_OBJECT

 public:
  // What triggers: a column crossing the level, or an event of the bench.
  enum class Source { kLevel, kArm, kDisarm, kEStop };
  // With `bench_events`, a Source box offers the bench's arm, fault/disarm and e-stop too.
  explicit TriggerBar(bool bench_events = false, QWidget* parent = nullptr);
  // A widget at the right end of the first row (the Bench tab's Whole session button), where the
  // row has room: beside the bar it would widen the plot's column.
  void addToFirstRow(QWidget* widget);

  // Run (or Arm) was pressed and Stop was not: samples are being watched.
  bool active() const { return capture_.has_value(); }
  // Single mode after its capture, until Arm: no sample is watched.
  bool waitingForArm() const;
  // The engine while active (its last capture, trigger time, state), else nullptr.
  const TriggeredCapture* capture() const { return capture_ ? &*capture_ : nullptr; }
  Source source() const;
  // The CSV name of the column watched, e.g. "e1".
  QString columnName() const;

  // Samples in time order, the ones the plot draws. Emits captured() when a capture completed.
  void push(std::span<const Sample> samples);
  // An event of the bench: triggers at the newest sample when it is the source chosen, so the
  // window before it (a fault's, the e-stop's) is in the capture.
  void event(Source source);
  // Sets the column (a CSV name, e.g. "e1") and the level, as the user would, and presses Run
  // (for demos and screenshots: vsa-workbench --trigger e1:0.01). False for an unknown column.
  bool start(const QString& column, double level);
  // A new run: time starts again, so the samples watched so far are dropped (still active). In
  // single mode after its capture the new run is not watched until Arm is pressed.
  void restart();

 signals:
  void captured();
  void activeChanged(bool active);

 private:
  TriggerSettings settings() const;
  void run();
  void stop();
  void settingsChanged();
  void showState();

  QComboBox* source_ = nullptr;  // only with bench_events
  QComboBox* column_ = nullptr;
  NumberField* level_ = nullptr;
  QComboBox* edge_ = nullptr;
  QComboBox* mode_ = nullptr;
  QSpinBox* pre_percent_ = nullptr;
  QDoubleSpinBox* window_s_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* stop_ = nullptr;
  QLabel* status_ = nullptr;
  QHBoxLayout* first_row_ = nullptr;
  std::optional<TriggeredCapture> capture_;
  bool hold_ = false;  // single mode: a new run began after the capture; Arm watches it
};

}  // namespace vsa::widgets
