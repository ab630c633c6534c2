#pragma once
// The bench panel's plots: the live view (drained from the loop's SPSC sample ring each poll, t in
// rig time since the first sample so a stalled rig draws no plateau) and the replay view (a log's
// armed rows with the simulation over them). The live view keeps the last kWindowS…2·kWindowS s
// raw and the whole session as a min/max envelope in fixed memory (SessionEnvelope), drawn as a
// band before the raw part: zoomed out, or with "Whole session" on, the user sees every spike of
// an hours-long session while memory stays flat.
#include <QCoreApplication>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/workbench/session_envelope.hpp"

class QToolButton;
class QWidget;

namespace vsa::widgets {

class PlotView;
class TriggerBar;
struct BenchReplay;

class BenchPlot {
  Q_DECLARE_TR_FUNCTIONS(BenchPlot)

 public:
  static constexpr double kWindowS = 10.0;                   // s of raw samples the live view keeps
  static constexpr std::size_t kMaxSamplesPerDrain = 50000;  // bounds the work of one timer tick

  BenchPlot();   // the widget has no parent until the caller lays it out
  ~BenchPlot();  // deletes the widget if it was never laid out
  BenchPlot(const BenchPlot&) = delete;
  BenchPlot& operator=(const BenchPlot&) = delete;

  // The plot with the row of its controls above it: what the caller lays out.
  QWidget* widget() const { return widget_; }
  PlotView* view() const { return view_; }
  // Checked: autoscale shows the whole session (0 … now), else the last kWindowS s. A click turns
  // autoscale on again after a zoom or pan.
  QToolButton* wholeSessionButton() const { return whole_session_; }
  // The Trigger row (issue 16): fed the samples drawn; while it shows a capture the view holds
  // the capture's samples (they outlive the raw window) instead of rolling.
  TriggerBar* trigger() const { return trigger_; }
  // The rig's state changed (after the samples up to it were drained): arm, a disarm or fault and
  // the e-stop are trigger events.
  void stateChanged(hw::BenchState before, hw::BenchState now);
  // A new link: no samples, no replayed simulation, the time axis at 0…kWindowS.
  void clear();
  // Takes what `source` has sampled since the last call (at most kMaxSamplesPerDrain) and
  // redraws. Source: hw::BenchLoop, hw::OnRigSession, anything with pop_sample(hw::BenchSample&).
  template <class Source>
  void drain(Source& source) {
    fresh_.clear();
    hw::BenchSample b;
    while (fresh_.size() < kMaxSamplesPerDrain && source.pop_sample(b)) {
      if (samples_received_ == 0 && fresh_.empty()) rig_t0_ = b.rig_time;
      fresh_.push_back(plotSample(b));
      last_sample_ = b;
    }
    show(fresh_);
  }
  void showReplay(const BenchReplay& replay);

  // The raw samples shown (T_cmd in Sample::T_pm, T_meas in Sample::T_a).
  const std::vector<Sample>& plotted() const { return window_; }
  // The whole live session's envelope (of the plotted columns).
  const workbench::SessionEnvelope& history() const { return history_; }
  // The series drawing the envelope before the raw samples; -1 while there is none (no sample
  // has left the raw window yet, or a replay is shown).
  int historySeries() const { return history_series_; }
  const hw::BenchSample& lastSample() const { return last_sample_; }
  std::uint64_t samplesReceived() const { return samples_received_; }

 private:
  Sample plotSample(const hw::BenchSample& b) const;
  void show(const std::vector<Sample>& fresh);
  void drawHistory();
  void followLive();  // the time range autoscale shows
  void hideEmptySimTraces();
  void showCapture();
  void showRoll();

  QWidget* widget_ = nullptr;
  PlotView* view_ = nullptr;
  QToolButton* whole_session_ = nullptr;
  TriggerBar* trigger_ = nullptr;
  bool capture_shown_ = false;  // the view holds the trigger's capture, not the raw window
  int series_ = -1;
  int history_series_ = -1;
  std::vector<Sample> window_;
  // One drain's samples, kept between drains: a backlog drained at kMaxSamplesPerDrain (7.2 MB)
  // then allocates and page-faults once, not at every tick.
  std::vector<Sample> fresh_;
  workbench::SessionEnvelope history_;
  double rig_t0_ = 0.0;  // s, rig clock at the first sample: the plots' t = 0
  hw::BenchSample last_sample_{};
  std::uint64_t samples_received_ = 0;
};

}  // namespace vsa::widgets
