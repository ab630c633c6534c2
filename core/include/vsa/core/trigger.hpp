#pragma once
// Triggered capture, as an oscilloscope does it (issue 16), Qt-free: samples stream in; a capture
// of `window_s` seconds is taken around the instant a column crosses a level (rising, falling or
// either), `pre_fraction` of it before the trigger. Single (one capture, then idle until re-armed),
// normal (re-arms after each capture) or auto (as normal, and a window without a trigger is
// captured anyway, so the display never freezes). An event (the bench's arm, a fault, the e-stop)
// triggers through force(), so the moments before a fault are always in the capture.
#include <cstddef>
#include <deque>
#include <vector>

#include "vsa/core/sample.hpp"

namespace vsa {

enum class TriggerEdge { kRising, kFalling, kEither };
enum class TriggerMode { kSingle, kNormal, kAuto };

struct TriggerSettings {
  double Sample::*column = &Sample::e1;
  double level = 0.0;
  TriggerEdge edge = TriggerEdge::kRising;
  TriggerMode mode = TriggerMode::kNormal;
  double window_s = 0.1;      // s, the capture's length
  double pre_fraction = 0.2;  // of the window before the trigger, 0…1
};

class TriggeredCapture {
 public:
  enum class State {
    kArmed,    // waiting for a trigger
    kFilling,  // triggered: taking the rest of the window
    kIdle,     // single mode after its capture: re-arm() to take another
  };

  // Throws std::invalid_argument (naming the setting) for a level that is not finite, a window
  // that is not > 0, or a pre-trigger fraction outside 0…1.
  explicit TriggeredCapture(const TriggerSettings& settings);

  // Samples in time order. Returns true when a capture completed in this call (capture() holds it;
  // the newest one when several completed).
  bool push(const std::vector<Sample>& samples);
  bool push(const Sample& s);
  // Triggers at the newest sample's time (an event, not a crossing); ignored unless armed.
  void force();
  void arm();  // back to kArmed (single mode's next capture); keeps the history

  State state() const { return state_; }
  const TriggerSettings& settings() const { return settings_; }
  // The last completed capture: samples with t in [t_trigger − pre·W, t_trigger + (1 − pre)·W].
  const std::vector<Sample>& capture() const { return capture_; }
  double trigger_time() const { return capture_trigger_s_; }  // s, of capture()
  bool forced() const { return capture_forced_; }             // by force() or auto mode
  std::size_t captures() const { return captures_; }

 private:
  bool crossed(double before, double after) const;
  void trigger_at(double t_s, bool forced);
  bool finish_if_full();

  TriggerSettings settings_;
  State state_ = State::kArmed;
  std::deque<Sample> history_;  // the last pre·W seconds (and the filling window)
  bool have_prev_ = false;
  Sample prev_{};
  double trigger_s_ = 0.0;
  bool trigger_forced_ = false;
  double armed_since_s_ = 0.0;  // auto mode: when the wait for a trigger began
  bool armed_clock_set_ = false;
  std::vector<Sample> capture_;
  double capture_trigger_s_ = 0.0;
  bool capture_forced_ = false;
  std::size_t captures_ = 0;
};

}  // namespace vsa
