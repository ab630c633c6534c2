#pragma once
#include <cstddef>
// Time signals: the open-loop motor torque of Section 3 and the external disturbance T_dd.

namespace vsa {

struct Signal {
  enum class Type { kNone, kConstant, kStep, kSine, kChirp };
  Type type = Type::kNone;
  double amplitude = 0.0;     // signal units (N·m for torques)
  double offset = 0.0;        // added to every type but kNone
  double frequency_hz = 1.0;  // sine; chirp start frequency
  double phase_rad = 0.0;     // sine
  double t0 = 0.0;            // s, step time; chirp start
  double f1_hz = 10.0;        // chirp end frequency
  double sweep_s = 4.0;       // s, chirp duration (linear sweep, then holds f1)

  double value(double t) const;
};

// A signal's values at the three stage times of RK4 step n (t = n·h): t, t + h/2 and t + h.
// Steps are asked for in sequence, so a sine is advanced by angle addition (exact to rounding) and
// recomputed with sin/cos every kRefresh steps or whenever the sequence jumps: one transcendental
// pair per 256 steps instead of four sines per step (docs/model.md, "Speed").
struct StepValues {
  double start = 0.0, mid = 0.0, end = 0.0;
};

class SignalStepper {
 public:
  static constexpr unsigned kRefresh = 256;
  SignalStepper() = default;
  SignalStepper(const Signal& s, double h);
  StepValues step(std::size_t n) {
    if (signal_.type == Signal::Type::kNone) return {};
    if (signal_.type == Signal::Type::kSine) return sine_step(n);
    return general_step(n);
  }

 private:
  StepValues sine_step(std::size_t n) {
    if (n != next_n_ || since_refresh_ >= kRefresh) refresh(n);
    const double a = signal_.amplitude, o = signal_.offset;
    const double s_mid = sin_ * cos_half_ + cos_ * sin_half_;
    const double s_end = sin_ * cos_full_ + cos_ * sin_full_;
    const double c_end = cos_ * cos_full_ - sin_ * sin_full_;
    const StepValues v{o + a * sin_, o + a * s_mid, o + a * s_end};
    sin_ = s_end;
    cos_ = c_end;
    next_n_ = n + 1;
    ++since_refresh_;
    return v;
  }
  void refresh(std::size_t n);  // exact sin/cos of the phase at t = n·h
  StepValues general_step(std::size_t n) const;

  Signal signal_{};
  double h_ = 0.0;
  double omega_ = 0.0;                      // rad/s
  double cos_half_ = 1.0, sin_half_ = 0.0;  // of ω·h/2
  double cos_full_ = 1.0, sin_full_ = 0.0;  // of ω·h
  std::size_t next_n_ = 0;                  // the step whose start (sin_, cos_) describe
  unsigned since_refresh_ = kRefresh;
  double sin_ = 0.0, cos_ = 1.0;  // of the phase at t = next_n_·h
};

}  // namespace vsa
