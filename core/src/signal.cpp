#include "vsa/core/signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vsa {

namespace {

// Primitive polynomials over GF(2) of degree 2 … 24, one per degree (bit i = coefficient of x^i):
// the taps of the maximal-length LFSR table (x^n + … + 1). signal_test checks every period.
constexpr std::uint32_t kPrimitive[kMaxPrbsOrder + 1] = {
    0,
    0,
    (1u << 2) | (1u << 1) | 1u,                              // x²+x+1
    (1u << 3) | (1u << 2) | 1u,                              // x³+x²+1
    (1u << 4) | (1u << 3) | 1u,                              // x⁴+x³+1
    (1u << 5) | (1u << 3) | 1u,                              // x⁵+x³+1
    (1u << 6) | (1u << 5) | 1u,                              // x⁶+x⁵+1
    (1u << 7) | (1u << 6) | 1u,                              // x⁷+x⁶+1
    (1u << 8) | (1u << 6) | (1u << 5) | (1u << 4) | 1u,      // x⁸+x⁶+x⁵+x⁴+1
    (1u << 9) | (1u << 5) | 1u,                              // x⁹+x⁵+1
    (1u << 10) | (1u << 7) | 1u,                             // x¹⁰+x⁷+1
    (1u << 11) | (1u << 9) | 1u,                             // x¹¹+x⁹+1
    (1u << 12) | (1u << 11) | (1u << 10) | (1u << 4) | 1u,   // x¹²+x¹¹+x¹⁰+x⁴+1
    (1u << 13) | (1u << 12) | (1u << 11) | (1u << 8) | 1u,   // x¹³+x¹²+x¹¹+x⁸+1
    (1u << 14) | (1u << 13) | (1u << 12) | (1u << 2) | 1u,   // x¹⁴+x¹³+x¹²+x²+1
    (1u << 15) | (1u << 14) | 1u,                            // x¹⁵+x¹⁴+1
    (1u << 16) | (1u << 15) | (1u << 13) | (1u << 4) | 1u,   // x¹⁶+x¹⁵+x¹³+x⁴+1
    (1u << 17) | (1u << 14) | 1u,                            // x¹⁷+x¹⁴+1
    (1u << 18) | (1u << 11) | 1u,                            // x¹⁸+x¹¹+1
    (1u << 19) | (1u << 18) | (1u << 17) | (1u << 14) | 1u,  // x¹⁹+x¹⁸+x¹⁷+x¹⁴+1
    (1u << 20) | (1u << 17) | 1u,                            // x²⁰+x¹⁷+1
    (1u << 21) | (1u << 19) | 1u,                            // x²¹+x¹⁹+1
    (1u << 22) | (1u << 21) | 1u,                            // x²²+x²¹+1
    (1u << 23) | (1u << 18) | 1u,                            // x²³+x¹⁸+1
    (1u << 24) | (1u << 23) | (1u << 22) | (1u << 17) | 1u,  // x²⁴+x²³+x²²+x¹⁷+1
};

int checked_order(int order) {
  if (order < kMinPrbsOrder || order > kMaxPrbsOrder) {
    throw std::invalid_argument("PRBS order " + std::to_string(order) + " outside [" +
                                std::to_string(kMinPrbsOrder) + ", " +
                                std::to_string(kMaxPrbsOrder) + "]");
  }
  return order;
}

// a·b mod p over GF(2), a and b of degree < n.
std::uint32_t mulmod(std::uint32_t a, std::uint32_t b, std::uint32_t p, int n) {
  std::uint32_t r = 0;
  const std::uint32_t top = 1u << n;
  while (b != 0) {
    if ((b & 1u) != 0) r ^= a;
    b >>= 1;
    a <<= 1;
    if ((a & top) != 0) a ^= p;
  }
  return r;
}

// x^m mod p: the Galois LFSR's state after m steps from the seed 1.
std::uint32_t x_power(std::uint64_t m, std::uint32_t p, int n) {
  std::uint32_t result = 1, base = 2;  // 1 and x (n ≥ 2, so x is reduced)
  while (m != 0) {
    if ((m & 1u) != 0) result = mulmod(result, base, p, n);
    base = mulmod(base, base, p, n);
    m >>= 1;
  }
  return result;
}

// One LFSR step: multiply by x mod p.
std::uint32_t times_x(std::uint32_t state, std::uint32_t p, int n) {
  state <<= 1;
  if ((state & (1u << n)) != 0) state ^= p;
  return state;
}

int top_bit(std::uint32_t state, int n) {
  return static_cast<int>((state >> (n - 1)) & 1u);
}

}  // namespace

std::uint32_t prbs_polynomial(int order) {
  return kPrimitive[checked_order(order)];
}

int prbs_bit(int order, std::uint64_t m) {
  const int n = checked_order(order);
  return top_bit(x_power(m, kPrimitive[n], n), n);
}

std::vector<MultisineLine> multisine_lines(const Signal& s) {
  std::vector<MultisineLine> lines;
  if (!(s.period_s > 0.0)) return lines;
  const double df = 1.0 / s.period_s;
  const auto k0 = static_cast<long long>(std::ceil(s.frequency_hz / df - 1e-9));
  const auto k1 = static_cast<long long>(std::floor(s.f1_hz / df + 1e-9));
  if (k1 - std::max(1LL, k0) + 1 > static_cast<long long>(kMaxMultisineLines)) {
    throw std::invalid_argument("multisine of " + std::to_string(k1 - std::max(1LL, k0) + 1) +
                                " lines (period_s · band); at most " +
                                std::to_string(kMaxMultisineLines));
  }
  for (long long k = std::max(1LL, k0); k <= k1; ++k) {
    lines.push_back({static_cast<double>(k) * df, 0.0, 0.0});
  }
  const auto n = static_cast<double>(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto k = static_cast<double>(i + 1);
    lines[i].amplitude = s.amplitude / std::sqrt(n);
    lines[i].phase_rad = -std::numbers::pi * k * (k - 1.0) / n;  // Schroeder
  }
  return lines;
}

double Signal::value(double t) const {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  switch (type) {
    case Type::kNone:
      return 0.0;
    case Type::kConstant:
      return offset + amplitude;
    case Type::kStep:
      return offset + (t >= t0 ? amplitude : 0.0);
    case Type::kSine:
      return offset + amplitude * std::sin(kTwoPi * frequency_hz * t + phase_rad);
    case Type::kChirp: {
      if (t < t0) return offset;
      const double tau = t - t0;
      const double k = (f1_hz - frequency_hz) / sweep_s;  // Hz/s
      const double phase = tau <= sweep_s
                               ? kTwoPi * (frequency_hz * tau + 0.5 * k * tau * tau)
                               : kTwoPi * (frequency_hz * sweep_s + 0.5 * k * sweep_s * sweep_s +
                                           f1_hz * (tau - sweep_s));
      return offset + amplitude * std::sin(phase);
    }
    case Type::kMultisine: {
      if (t < t0) return offset;
      const double tau = t - t0;
      double sum = 0.0;
      for (const MultisineLine& l : multisine_lines(*this)) {
        sum += l.amplitude * std::cos(kTwoPi * l.frequency_hz * tau + l.phase_rad);
      }
      return offset + sum;
    }
    case Type::kPrbs: {
      if (t < t0 || !(bit_s > 0.0)) return offset;
      const int n = prbs_polynomial(prbs_order) != 0 ? prbs_order : 0;  // throws outside 2 … 24
      const auto period = (std::uint64_t{1} << n) - 1;
      const auto m = static_cast<std::uint64_t>(std::floor((t - t0) / bit_s)) % period;
      return offset + (prbs_bit(prbs_order, m) != 0 ? amplitude : -amplitude);
    }
  }
  return 0.0;
}

SignalStepper::SignalStepper(const Signal& s, double h)
    : signal_(s), h_(h), omega_(2.0 * std::numbers::pi * s.frequency_hz) {
  cos_half_ = std::cos(0.5 * omega_ * h);
  sin_half_ = std::sin(0.5 * omega_ * h);
  cos_full_ = std::cos(omega_ * h);
  sin_full_ = std::sin(omega_ * h);
  if (s.type == Signal::Type::kMultisine) {
    ms_lines_ = multisine_lines(s);
    for (const MultisineLine& l : ms_lines_) {
      const double w = 2.0 * std::numbers::pi * l.frequency_hz;
      ms_half_.push_back(std::polar(1.0, 0.5 * w * h));
      ms_full_.push_back(std::polar(1.0, w * h));
    }
    ms_phasor_.assign(ms_lines_.size(), {});
  }
}

void SignalStepper::multisine_refresh(std::size_t n) {
  const double tau = static_cast<double>(n) * h_ - signal_.t0;
  for (std::size_t i = 0; i < ms_lines_.size(); ++i) {
    const MultisineLine& l = ms_lines_[i];
    ms_phasor_[i] =
        std::polar(l.amplitude, 2.0 * std::numbers::pi * l.frequency_hz * tau + l.phase_rad);
  }
  since_refresh_ = 0;
}

StepValues SignalStepper::multisine_step(std::size_t n) {
  const double t = static_cast<double>(n) * h_;
  // Before t0, or a step across it: the exact values (the phasors start at t0).
  if (t < signal_.t0 || t - signal_.t0 < h_) {
    next_n_ = n + 1;
    since_refresh_ = kRefresh;
    return general_step(n);
  }
  if (n != next_n_ || since_refresh_ >= kRefresh) multisine_refresh(n);
  double start = 0.0, mid = 0.0, end = 0.0;
  for (std::size_t i = 0; i < ms_phasor_.size(); ++i) {
    const std::complex<double> p = ms_phasor_[i];
    const std::complex<double> e = p * ms_full_[i];
    start += p.real();
    mid += (p * ms_half_[i]).real();
    end += e.real();
    ms_phasor_[i] = e;
  }
  next_n_ = n + 1;
  ++since_refresh_;
  const double o = signal_.offset;
  return {o + start, o + mid, o + end};
}

double SignalStepper::prbs_value(double t) {
  const Signal& s = signal_;
  if (t < s.t0 || !(s.bit_s > 0.0)) return s.offset;
  const int n = s.prbs_order;
  const std::uint32_t p = prbs_polynomial(n);
  const auto period = (std::uint64_t{1} << n) - 1;
  const auto m = static_cast<std::uint64_t>(std::floor((t - s.t0) / s.bit_s)) % period;
  if (!prbs_valid_ || m < prbs_index_ || m - prbs_index_ > 64) {
    prbs_state_ = x_power(m, p, n);
    prbs_index_ = m;
    prbs_valid_ = true;
  }
  for (; prbs_index_ < m; ++prbs_index_) prbs_state_ = times_x(prbs_state_, p, n);
  return s.offset + (top_bit(prbs_state_, n) != 0 ? s.amplitude : -s.amplitude);
}

StepValues SignalStepper::prbs_step(std::size_t n) {
  const double t = static_cast<double>(n) * h_;
  return {prbs_value(t), prbs_value(t + 0.5 * h_), prbs_value(t + h_)};
}

void SignalStepper::refresh(std::size_t n) {
  const double phase = omega_ * (static_cast<double>(n) * h_) + signal_.phase_rad;
  sin_ = std::sin(phase);
  cos_ = std::cos(phase);
  since_refresh_ = 0;
}

StepValues SignalStepper::general_step(std::size_t n) const {
  const double t = static_cast<double>(n) * h_;
  return {signal_.value(t), signal_.value(t + 0.5 * h_), signal_.value(t + h_)};
}

}  // namespace vsa
