#pragma once
// Frequency responses (issue 14): the linear model's Bode plots and loop margins, and the
// measured H1 estimate with Welch averaging from a run or a bench log (FFTW3).
// docs/model.md, "Frequency domain (issue 14)".
#include <complex>
#include <string>
#include <vector>

#include "vsa/core/linearise.hpp"

namespace vsa {

// `points` frequencies from f_from to f_to (Hz), evenly spaced on a log axis. Throws
// std::invalid_argument unless 0 < f_from < f_to and points ≥ 2.
std::vector<double> log_grid(double f_from_hz, double f_to_hz, int points);

// Phases in degrees made continuous: each differs from the one before by less than 180°.
std::vector<double> unwrap_deg(const std::vector<std::complex<double>>& h);
double magnitude_db(std::complex<double> h);

// A response on a grid: magnitude in dB, phase in degrees (unwrapped from the first point).
struct BodeCurve {
  std::vector<std::complex<double>> h;
  std::vector<double> magnitude_db;
  std::vector<double> phase_deg;
};
BodeCurve bode_curve(std::vector<std::complex<double>> h);

// C_i·(j2πf·I − A)⁻¹·B + D_i of the continuous plant at each frequency.
std::vector<std::complex<double>> plant_response(const LinearPlant& p, LinearPlant::Output output,
                                                 const std::vector<double>& f_hz);

// The three plant curves T_pm → θ_pm, θ, θ̇.
struct PlantBode {
  std::vector<double> f_hz;
  BodeCurve theta_pm, theta, omega;
};
PlantBode plant_bode(const LinearPlant& p, const std::vector<double>& f_hz);

// The sampled loop on a grid (f below the Nyquist frequency 1/(2T)): L broken at the plant input,
// S = 1/(1 + L) and T = L/(1 + L) at the same point.
struct LoopBode {
  std::vector<double> f_hz;
  BodeCurve L, S, T;
};
LoopBode loop_bode(const SampledLoop& loop, const std::vector<double>& f_hz);

// Stability margins of the sampled loop, searched on (0, Nyquist): the smallest gain margin over
// the phase crossovers (L real and negative), the smallest phase margin over the gain crossovers
// (|L| = 1) and the delay margin PM/ω_c (the extra delay that closes the loop, s). Infinite when
// there is no crossover. `stable` is the spectral radius of the closed loop being below 1.
struct Margins {
  double gain_margin_db = 0.0;
  double phase_crossover_hz = 0.0;
  double phase_margin_deg = 0.0;
  double gain_crossover_hz = 0.0;
  double delay_margin_s = 0.0;
  double spectral_radius = 0.0;
  bool stable = false;
};
Margins margins(const SampledLoop& loop);

// The slowest sample period (s) in [lo, hi] at which the sampled linear loop of `s` at `point`
// is still stable (spectral radius < 1), by bisection to a relative width `rel_tol`. Throws
// std::invalid_argument unless the loop is stable at lo and unstable at hi.
double linear_sampling_limit(const Scenario& s, const OperatingPoint& point, double lo_s,
                             double hi_s, double rel_tol = 1e-4);

// The estimate of the same limit from the margins of the loop sampled at `fast_period_s` (far
// below the limit): a zero-order hold at period T delays by T/2 on average, so the loop closes
// when T/2 exceeds the delay margin: T ≈ 2·τ_dm. docs/model.md explains why it overestimates.
double margin_sampling_estimate(const Scenario& s, const OperatingPoint& point,
                                double fast_period_s);

// ---- measured frequency response ----

// One H1 estimate: frequencies of the FFT bins (Hz), H1 = P_yu/P_uu, coherence
// γ² = |P_yu|²/(P_uu·P_yy), averaged over Welch segments (Hann window, 50 % overlap).
struct Frf {
  std::vector<double> f_hz;
  std::vector<std::complex<double>> h;
  std::vector<double> coherence;
  double sample_period_s = 0.0;
  int segments = 0;
  int segment_length = 0;  // samples
};

// u and y sampled every dt seconds; the record is cut into `segments` Hann-windowed segments
// of length ⌊2n/(segments + 1)⌋ overlapping by half. Bins 1 … length/2 (no DC). Throws
// std::invalid_argument for mismatched lengths, non-finite values, segments < 1 or segments too
// short (< 16 samples).
Frf estimate_frf(const std::vector<double>& u, const std::vector<double>& y, double dt_s,
                 int segments);

// A table of named columns (a `vsa-sim run` CSV or a bench log) read for an FRF.
struct LogColumns {
  std::vector<double> t, input, output;
  double dt_s = 0.0;
};
// Reads columns `t`, `input` and `output` of a CSV with a header row (quoted cells allowed; a
// `variant` column, if any, must hold one value: pass a single-variant run). Refuses, naming the
// file: a missing column, a cell that is not a finite number, fewer than `min_rows` rows, a time
// that does not increase uniformly (every step within 1e-6 relative of the mean, the tolerance
// of printed times). Throws std::runtime_error.
LogColumns read_log_columns(const std::string& path, const std::string& input,
                            const std::string& output, std::size_t min_rows = 64);

}  // namespace vsa
