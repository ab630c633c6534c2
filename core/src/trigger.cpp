#include "vsa/core/trigger.hpp"

#include <cmath>
#include <stdexcept>

namespace vsa {

TriggeredCapture::TriggeredCapture(const TriggerSettings& settings) : settings_(settings) {
  if (settings_.column == nullptr) throw std::invalid_argument("trigger: no column");
  if (!std::isfinite(settings_.level)) throw std::invalid_argument("trigger level must be finite");
  if (!(settings_.window_s > 0.0) || !std::isfinite(settings_.window_s)) {
    throw std::invalid_argument("trigger window must be > 0 s");
  }
  if (!(settings_.pre_fraction >= 0.0 && settings_.pre_fraction <= 1.0)) {
    throw std::invalid_argument("pre-trigger fraction must be in 0…1");
  }
}

bool TriggeredCapture::crossed(double before, double after) const {
  const double l = settings_.level;
  const bool rising = before < l && after >= l;
  const bool falling = before > l && after <= l;
  switch (settings_.edge) {
    case TriggerEdge::kRising:
      return rising;
    case TriggerEdge::kFalling:
      return falling;
    case TriggerEdge::kEither:
      return rising || falling;
  }
  return false;
}

void TriggeredCapture::trigger_at(double t_s, bool forced) {
  trigger_s_ = t_s;
  trigger_forced_ = forced;
  state_ = State::kFilling;
}

bool TriggeredCapture::finish_if_full() {
  const double pre = settings_.pre_fraction * settings_.window_s;
  const double end = trigger_s_ + settings_.window_s - pre;
  if (history_.empty() || history_.back().t < end) return false;
  capture_.clear();
  for (const Sample& s : history_) {
    if (s.t >= trigger_s_ - pre && s.t <= end) capture_.push_back(s);
  }
  capture_trigger_s_ = trigger_s_;
  capture_forced_ = trigger_forced_;
  ++captures_;
  state_ = settings_.mode == TriggerMode::kSingle ? State::kIdle : State::kArmed;
  armed_since_s_ = history_.back().t;
  return true;
}

bool TriggeredCapture::push(const Sample& s) {
  const double pre = settings_.pre_fraction * settings_.window_s;
  if (!armed_clock_set_) {
    armed_since_s_ = s.t;
    armed_clock_set_ = true;
  }
  history_.push_back(s);
  bool done = false;
  if (state_ == State::kArmed) {
    const double v = s.*settings_.column;
    if (have_prev_ && crossed(prev_.*settings_.column, v)) {
      // The crossing instant, interpolated between the two samples.
      const double a = prev_.*settings_.column;
      const double f = (settings_.level - a) / (v - a);
      trigger_at(prev_.t + f * (s.t - prev_.t), false);
    } else if (settings_.mode == TriggerMode::kAuto && s.t - armed_since_s_ >= settings_.window_s) {
      trigger_at(s.t - settings_.window_s + pre, true);  // the window that just went by
    }
  }
  if (state_ == State::kFilling) done = finish_if_full();
  prev_ = s;
  have_prev_ = true;
  // Keep what a capture can still need: pre·W before the trigger; while armed, pre·W before now
  // (auto mode: the whole window, which it captures when no trigger comes).
  const double armed_keep = settings_.mode == TriggerMode::kAuto ? settings_.window_s : pre;
  const double keep_from = state_ == State::kFilling ? trigger_s_ - pre : s.t - armed_keep;
  while (history_.size() > 1 && history_.front().t < keep_from) history_.pop_front();
  return done;
}

bool TriggeredCapture::push(const std::vector<Sample>& samples) {
  bool done = false;
  for (const Sample& s : samples) done = push(s) || done;
  return done;
}

void TriggeredCapture::force() {
  if (state_ == State::kArmed && have_prev_) trigger_at(prev_.t, true);
}

void TriggeredCapture::arm() {
  if (state_ == State::kIdle) {
    state_ = State::kArmed;
    armed_since_s_ = have_prev_ ? prev_.t : 0.0;
  }
}

}  // namespace vsa
