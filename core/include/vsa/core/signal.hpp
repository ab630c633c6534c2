#pragma once
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>
// Time signals: the open-loop motor torque of Section 3 and the external disturbance T_dd, and the
// excitations of a measured frequency response (issue 14: multisine, PRBS; docs/scenarios.md).

namespace vsa {

struct Signal {
  enum class Type { kNone, kConstant, kStep, kSine, kChirp, kMultisine, kPrbs };
  Type type = Type::kNone;
  double amplitude = 0.0;     // signal units (N·m for torques)
  double offset = 0.0;        // added to every type but kNone
  double frequency_hz = 1.0;  // sine; chirp start frequency
  double phase_rad = 0.0;     // sine
  double t0 = 0.0;            // s, step time; chirp start
  double f1_hz = 10.0;        // chirp end frequency
  double sweep_s = 4.0;       // s, chirp duration (linear sweep, then holds f1)
  // Multisine: the harmonics k/period_s inside [frequency_hz, f1_hz], Schroeder phases, the same
  // RMS as a sine of `amplitude` (each of the N lines has amplitude/√N); starts at t0.
  double period_s = 1.0;  // s
  // PRBS: a maximal-length sequence of 2^prbs_order − 1 bits of bit_s each, ±amplitude, from t0.
  int prbs_order = 10;  // 2 … kMaxPrbsOrder
  double bit_s = 1e-3;  // s

  double value(double t) const;
};

inline constexpr int kMinPrbsOrder = 2;
inline constexpr int kMaxPrbsOrder = 24;
// More lines than this (period_s × (f1_hz − frequency_hz)) are refused: std::invalid_argument.
inline constexpr std::size_t kMaxMultisineLines = 100000;

// The lines of a multisine: frequency (Hz), amplitude (signal units) and phase (rad) of each
// cosine, in ascending frequency. Schroeder's phases φ_k = −π·k·(k − 1)/N (k = 1 … N) keep the
// crest factor (peak/RMS) of a flat spectrum near 1.4–1.8 instead of up to √(2N) for equal phases.
// Empty when no harmonic of 1/period_s lies in [frequency_hz, f1_hz].
struct MultisineLine {
  double frequency_hz;
  double amplitude;
  double phase_rad;
};
std::vector<MultisineLine> multisine_lines(const Signal& s);

// Bit m (0 or 1) of the maximal-length sequence of order n (period 2^n − 1): the top coefficient
// of x^m mod p(x) for the primitive polynomial p of degree n (Galois LFSR seeded with 1).
int prbs_bit(int order, std::uint64_t m);
// The primitive polynomial of degree `order` (bit i = coefficient of x^i, x^order included).
std::uint32_t prbs_polynomial(int order);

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
    if (signal_.type == Signal::Type::kMultisine) return multisine_step(n);
    if (signal_.type == Signal::Type::kPrbs) return prbs_step(n);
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
  // Every line's phasor advanced by rotation as the sine's (refreshed every kRefresh steps).
  StepValues multisine_step(std::size_t n);
  void multisine_refresh(std::size_t n);
  // The LFSR stepped forward bit by bit (jumps recomputed from x^m mod p).
  StepValues prbs_step(std::size_t n);
  double prbs_value(double t);

  Signal signal_{};
  double h_ = 0.0;
  double omega_ = 0.0;                      // rad/s
  double cos_half_ = 1.0, sin_half_ = 0.0;  // of ω·h/2
  double cos_full_ = 1.0, sin_full_ = 0.0;  // of ω·h
  std::size_t next_n_ = 0;                  // the step whose start (sin_, cos_) describe
  unsigned since_refresh_ = kRefresh;
  double sin_ = 0.0, cos_ = 1.0;  // of the phase at t = next_n_·h
  // Multisine: per line a·e^{jφ(t)} at t = next_n_·h and the rotations e^{jωh/2}, e^{jωh}.
  std::vector<std::complex<double>> ms_phasor_, ms_half_, ms_full_;
  std::vector<MultisineLine> ms_lines_;
  // PRBS: the bit index and the LFSR state x^index mod p.
  std::uint64_t prbs_index_ = 0;
  std::uint32_t prbs_state_ = 1;
  bool prbs_valid_ = false;
};

}  // namespace vsa
