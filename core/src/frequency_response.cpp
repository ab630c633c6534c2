#include "vsa/core/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "fftw_plans.hpp"
#include "vsa/core/constants.hpp"
#include "vsa/core/csv_fields.hpp"

namespace vsa {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bisection of a sign change of g on [a, b] (g(a) and g(b) of opposite signs), 60 halvings.
template <class G>
double bisect(G g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < 60; ++i) {
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

std::vector<double> log_grid(double f_from_hz, double f_to_hz, int points) {
  if (!(f_from_hz > 0.0) || !(f_to_hz > f_from_hz) || !std::isfinite(f_to_hz) || points < 2) {
    throw std::invalid_argument("frequency grid needs 0 < from < to and at least 2 points");
  }
  std::vector<double> f(static_cast<std::size_t>(points));
  const double a = std::log(f_from_hz), b = std::log(f_to_hz);
  for (int i = 0; i < points; ++i) {
    f[static_cast<std::size_t>(i)] = std::exp(a + (b - a) * i / (points - 1));
  }
  f.front() = f_from_hz;
  f.back() = f_to_hz;
  return f;
}

double magnitude_db(std::complex<double> h) {
  return 20.0 * std::log10(std::abs(h));
}

std::vector<double> unwrap_deg(const std::vector<std::complex<double>>& h) {
  std::vector<double> out(h.size());
  double offset = 0.0, prev = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double raw = std::arg(h[i]) * 180.0 / std::numbers::pi;
    if (i > 0) {
      double v = raw + offset;
      while (v - prev > 180.0) {
        offset -= 360.0;
        v -= 360.0;
      }
      while (v - prev < -180.0) {
        offset += 360.0;
        v += 360.0;
      }
    }
    out[i] = raw + offset;
    prev = out[i];
  }
  return out;
}

BodeCurve bode_curve(std::vector<std::complex<double>> h) {
  BodeCurve c;
  c.magnitude_db.reserve(h.size());
  for (const auto& v : h) c.magnitude_db.push_back(magnitude_db(v));
  c.phase_deg = unwrap_deg(h);
  c.h = std::move(h);
  return c;
}

std::vector<std::complex<double>> plant_response(const LinearPlant& p, LinearPlant::Output output,
                                                 const std::vector<double>& f_hz) {
  using cd = std::complex<double>;
  std::vector<cd> out;
  out.reserve(f_hz.size());
  const Eigen::Matrix4cd A = p.A.cast<cd>();
  const Eigen::Vector4cd B = p.B.cast<cd>();
  for (double f : f_hz) {
    const Eigen::Matrix4cd M = cd(0.0, kTwoPi * f) * Eigen::Matrix4cd::Identity() - A;
    const Eigen::Vector4cd x = M.partialPivLu().solve(B);
    out.push_back(p.C.row(output).cast<cd>().dot(x) + p.D(output));
  }
  return out;
}

PlantBode plant_bode(const LinearPlant& p, const std::vector<double>& f_hz) {
  PlantBode b;
  b.f_hz = f_hz;
  b.theta_pm = bode_curve(plant_response(p, LinearPlant::kThetaPm, f_hz));
  b.theta = bode_curve(plant_response(p, LinearPlant::kTheta, f_hz));
  b.omega = bode_curve(plant_response(p, LinearPlant::kOmega, f_hz));
  return b;
}

LoopBode loop_bode(const SampledLoop& loop, const std::vector<double>& f_hz) {
  LoopBode b;
  b.f_hz = f_hz;
  std::vector<std::complex<double>> L, S, T;
  L.reserve(f_hz.size());
  S.reserve(f_hz.size());
  T.reserve(f_hz.size());
  for (double f : f_hz) {
    const std::complex<double> l = loop.loop_gain(f);
    L.push_back(l);
    S.push_back(1.0 / (1.0 + l));
    T.push_back(l / (1.0 + l));
  }
  b.L = bode_curve(std::move(L));
  b.S = bode_curve(std::move(S));
  b.T = bode_curve(std::move(T));
  return b;
}

Margins margins(const SampledLoop& loop) {
  Margins m;
  m.spectral_radius = loop.spectral_radius();
  m.stable = m.spectral_radius < 1.0;
  const double nyquist = 0.5 / loop.discrete.sample_period_s;
  // A log grid from 1e-3 Hz to just below Nyquist finds the crossings, bisection refines them.
  const std::vector<double> f = log_grid(1e-3, nyquist * (1.0 - 1e-9), 4000);
  auto L = [&](double hz) { return loop.loop_gain(hz); };
  m.gain_margin_db = kInf;
  m.phase_margin_deg = kInf;
  m.delay_margin_s = kInf;
  m.phase_crossover_hz = m.gain_crossover_hz = std::numeric_limits<double>::quiet_NaN();
  auto consider_phase_crossover = [&](double hz) {
    const std::complex<double> l = L(hz);
    if (l.real() >= 0.0) return;
    const double gm = -magnitude_db(l);
    if (gm < m.gain_margin_db) {
      m.gain_margin_db = gm;
      m.phase_crossover_hz = hz;
    }
  };
  std::complex<double> prev = L(f[0]);
  for (std::size_t i = 1; i < f.size(); ++i) {
    const std::complex<double> cur = L(f[i]);
    // Phase crossover: Im L changes sign where Re L < 0.
    if ((prev.imag() < 0.0) != (cur.imag() < 0.0) && (prev.real() < 0.0 || cur.real() < 0.0)) {
      consider_phase_crossover(bisect([&](double hz) { return L(hz).imag(); }, f[i - 1], f[i]));
    }
    // Gain crossover: |L| − 1 changes sign.
    if ((std::abs(prev) < 1.0) != (std::abs(cur) < 1.0)) {
      const double hz = bisect([&](double x) { return std::abs(L(x)) - 1.0; }, f[i - 1], f[i]);
      const double pm = 180.0 + std::arg(L(hz)) * 180.0 / std::numbers::pi;  // (0, 360]
      const double pm_wrapped = pm > 180.0 ? pm - 360.0 : pm;
      if (pm_wrapped < m.phase_margin_deg) {
        m.phase_margin_deg = pm_wrapped;
        m.gain_crossover_hz = hz;
      }
      const double dm = (pm_wrapped * std::numbers::pi / 180.0) / (kTwoPi * hz);
      m.delay_margin_s = std::min(m.delay_margin_s, dm);
    }
    prev = cur;
  }
  // At the Nyquist frequency L is real: a crossover there too.
  consider_phase_crossover(nyquist);
  return m;
}

double linear_sampling_limit(const Scenario& s, const OperatingPoint& point, double lo_s,
                             double hi_s, double rel_tol) {
  auto stable = [&](double T) { return sampled_loop(s, point, T).spectral_radius() < 1.0; };
  if (!(lo_s > 0.0) || !(hi_s > lo_s)) throw std::invalid_argument("need 0 < lo < hi");
  if (!stable(lo_s)) throw std::invalid_argument("the sampled loop is unstable at the low period");
  if (stable(hi_s)) throw std::invalid_argument("the sampled loop is stable at the high period");
  double a = lo_s, b = hi_s;
  while ((b - a) > rel_tol * a) {
    const double m = 0.5 * (a + b);
    (stable(m) ? a : b) = m;
  }
  return a;
}

double margin_sampling_estimate(const Scenario& s, const OperatingPoint& point,
                                double fast_period_s) {
  const Margins m = margins(sampled_loop(s, point, fast_period_s));
  // A hold and d periods of delay at period T delay by (d + 1/2)·T; the fast loop already spends
  // (d + 1/2)·T_fast of the same: (d + 1/2)·(T − T_fast) = τ_dm.
  const double d = s.loop.delay_periods + 0.5;
  return fast_period_s + m.delay_margin_s / d;
}

Frf estimate_frf(const std::vector<double>& u, const std::vector<double>& y, double dt_s,
                 int segments) {
  if (u.size() != y.size()) throw std::invalid_argument("input and output differ in length");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("sample period <= 0");
  if (segments < 1) throw std::invalid_argument("segments must be >= 1");
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u[i]) || !std::isfinite(y[i])) {
      throw std::invalid_argument("sample " + std::to_string(i) + " is not a finite number");
    }
  }
  const std::size_t n = u.size();
  const std::size_t len = fftw::welch_segment_length(n, segments);
  const std::size_t hop = len / 2;
  const std::size_t bins = len / 2 + 1;
  const fftw::RealTransform fft(len);
  const std::vector<double> window = fftw::window_values(measure::Window::kHann, len);
  std::vector<double> puu(bins, 0.0), pyy(bins, 0.0);
  std::vector<std::complex<double>> pyu(bins, 0.0), U(bins);
  auto transform = [&](const std::vector<double>& x, std::size_t start, double mean,
                       std::vector<std::complex<double>>& X) {
    for (std::size_t i = 0; i < len; ++i) fft.in.get()[i] = window[i] * (x[start + i] - mean);
    fft.execute();
    for (std::size_t k = 0; k < bins; ++k) X[k] = {fft.out.get()[k][0], fft.out.get()[k][1]};
  };
  std::vector<std::complex<double>> Y(bins);
  int used = 0;
  for (std::size_t start = 0; start + len <= n && used < segments; start += hop, ++used) {
    // Each segment's mean removed (the DC bin is not reported; an offset must not leak).
    double mu = 0.0, my = 0.0;
    for (std::size_t i = 0; i < len; ++i) {
      mu += u[start + i];
      my += y[start + i];
    }
    mu /= static_cast<double>(len);
    my /= static_cast<double>(len);
    transform(u, start, mu, U);
    transform(y, start, my, Y);
    for (std::size_t k = 0; k < bins; ++k) {
      puu[k] += std::norm(U[k]);
      pyy[k] += std::norm(Y[k]);
      pyu[k] += Y[k] * std::conj(U[k]);
    }
  }
  Frf r;
  r.sample_period_s = dt_s;
  r.segments = used;
  r.segment_length = static_cast<int>(len);
  for (std::size_t k = 1; k < bins; ++k) {
    r.f_hz.push_back(static_cast<double>(k) / (static_cast<double>(len) * dt_s));
    r.h.push_back(puu[k] > 0.0 ? pyu[k] / puu[k] : std::complex<double>(0.0, 0.0));
    const double den = puu[k] * pyy[k];
    r.coherence.push_back(den > 0.0 ? std::norm(pyu[k]) / den : 0.0);
  }
  return r;
}

namespace {

double parse_number(const std::string& path, std::size_t row, const std::string& column,
                    const std::string& cell) {
  std::size_t used = 0;
  double v = std::numeric_limits<double>::quiet_NaN();
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(v)) {
    throw std::runtime_error(path + ": row " + std::to_string(row) + ", column '" + column +
                             "': '" + cell + "' is not a finite number");
  }
  return v;
}

}  // namespace

LogColumns read_log_columns(const std::string& path, const std::string& input,
                            const std::string& output, std::size_t min_rows) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty, no header row");
  const std::vector<std::string> header = split_csv(line);
  auto column = [&](const std::string& name) -> long {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<long>(it - header.begin());
  };
  const long ct = column("t"), cu = column(input), cy = column(output);
  const long cv = column("variant"), ca = column("armed");
  for (const auto& [name, index] :
       {std::pair{std::string("t"), ct}, std::pair{input, cu}, std::pair{output, cy}}) {
    if (index < 0) {
      std::string names;
      for (const std::string& h : header) names += (names.empty() ? "" : ", ") + h;
      throw std::runtime_error(path + ": no column '" + name + "' (columns: " + names + ")");
    }
  }
  LogColumns log;
  std::string variant;
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(path + ": row " + std::to_string(row) + " has " +
                               std::to_string(cells.size()) + " cells, the header " +
                               std::to_string(header.size()));
    }
    if (cv >= 0) {
      const std::string& v = cells[static_cast<std::size_t>(cv)];
      if (log.t.empty()) {
        variant = v;
      } else if (v != variant) {
        throw std::runtime_error(path + ": more than one variant ('" + variant + "', '" + v +
                                 "'); run a single variant (--set or a scenario file)");
      }
    }
    // A bench log: only the rows where the controller drove the rig.
    if (ca >= 0 && parse_number(path, row, "armed", cells[static_cast<std::size_t>(ca)]) == 0.0) {
      continue;
    }
    log.t.push_back(parse_number(path, row, "t", cells[static_cast<std::size_t>(ct)]));
    log.input.push_back(parse_number(path, row, input, cells[static_cast<std::size_t>(cu)]));
    log.output.push_back(parse_number(path, row, output, cells[static_cast<std::size_t>(cy)]));
  }
  if (log.t.size() < min_rows) {
    throw std::runtime_error(path + ": " + std::to_string(log.t.size()) + " rows; at least " +
                             std::to_string(min_rows) + " are needed");
  }
  const double mean = (log.t.back() - log.t.front()) / static_cast<double>(log.t.size() - 1);
  if (!(mean > 0.0)) throw std::runtime_error(path + ": time 't' does not increase");
  // A printed time (10 significant digits) or a µs clock: each step within 0.1 % + 1 µs of the
  // mean; a gap or a repeated sample is far outside.
  const double tol = 1e-3 * mean + 1e-6;
  for (std::size_t i = 1; i < log.t.size(); ++i) {
    const double step = log.t[i] - log.t[i - 1];
    if (std::abs(step - mean) > tol) {
      std::ostringstream msg;
      msg << path << ": time 't' is not uniform: step " << step << " s before t = " << log.t[i]
          << " s, the mean step is " << mean << " s";
      throw std::runtime_error(msg.str());
    }
  }
  log.dt_s = mean;
  return log;
}

}  // namespace vsa
