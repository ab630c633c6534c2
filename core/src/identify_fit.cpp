// The output-error fit of a record (issue 15): multiple shooting over segments, each simulated
// open loop from its fitted starting θ, θ_pm and velocity, driven by the recorded T_pm; Ceres
// Solver minimises the scaled residuals, and a sandwich over the segments around its covariance
// gives the standard errors (docs/model.md, "Identification (issue 15)").
#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "vsa/core/identify.hpp"
#include "vsa/core/keys.hpp"
#include "vsa/core/rk4.hpp"

namespace vsa {

namespace {

// |correlation| above this names the pair as not separately identifiable.
constexpr double kCorrelationLimit = 0.99;
// A relative standard error above this says the record hardly informs the parameter.
constexpr double kPoorRelativeError = 0.5;

enum Channel : std::size_t { kChTheta = 0, kChThetaPm, kChOmega, kChOmegaPm };
constexpr std::string_view kChannelNames[] = {"theta", "theta_pm", "omega", "omega_pm"};

struct Segment {
  std::size_t begin = 0;  // row of the starting state
  std::size_t end = 0;    // last row (inclusive), residuals for begin … end
  std::size_t rows() const { return end - begin + 1; }
};

// A segment's fitted starting state: θ and θ_pm (rad) at its first row, and the velocity of
// both bodies (rad/s; the transmission's deflection rate is not identifiable from a start).
constexpr std::size_t kStartSize = 3;
enum Start : std::size_t { kStartTheta = 0, kStartThetaPm, kStartOmega };

bool is_identifiable(std::string_view key) {
  return std::find(std::begin(kIdentifiableKeys), std::end(kIdentifiableKeys), key) !=
         std::end(kIdentifiableKeys);
}

// Everything a segment's simulation reads; immutable while Ceres evaluates blocks in parallel.
struct FitContext {
  const IdentRecord* record = nullptr;
  Scenario base;
  std::vector<const ScenarioKey*> keys;
  std::vector<double> scale;  // the starting values: parameters are fitted as ratios to them
  std::vector<std::size_t> channels;
  std::vector<double> weight;  // per channel, 1/std(measured)
  IdentifyOptions options;

  Scenario scenario_at(const double* ratio) const {
    Scenario s = base;
    for (std::size_t i = 0; i < keys.size(); ++i) keys[i]->set(s, ratio[i] * scale[i]);
    return s;
  }

  double input(std::size_t row, double t) const {
    const IdentRecord& r = *record;
    if (row + 1 >= r.size()) return r.T_pm_Nm[row];
    if (options.hold == InputHold::kZeroOrder) return r.T_pm_Nm[row + 1];
    // Catmull–Rom through the rows k−1 … k+2 (one-sided at the ends): a sampled smooth signal
    // with an error of O(h⁴), where a straight line between rows is off by (ω·h)²/8.
    const std::vector<double>& u = r.T_pm_Nm;
    const double a = (t - r.t_s[row]) / (r.t_s[row + 1] - r.t_s[row]);
    const double p0 = row > 0 ? u[row - 1] : 2.0 * u[row] - u[row + 1];
    const double p3 = row + 2 < r.size() ? u[row + 2] : 2.0 * u[row + 1] - u[row];
    const double p1 = u[row], p2 = u[row + 1];
    return p1 + 0.5 * a *
                    ((p2 - p0) +
                     a * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + a * (3.0 * (p1 - p2) + p3 - p0)));
  }

  // Simulates `seg` from its fitted starting state `start` (θ, θ_pm and the velocity v0 of both
  // bodies; the LuGre state at its steady state for v0). Writes weighted residuals (rows
  // begin … end, channels interleaved: at the first row the starting state against the record),
  // and the simulated θ̇ per row if asked. False when the simulation leaves the finite numbers.
  bool simulate(const Segment& seg, const double* ratio, const double* start, double* residuals,
                std::vector<double>* omega_out = nullptr) const {
    const IdentRecord& r = *record;
    const Scenario s = scenario_at(ratio);
    const PlantModel m = plant_model(s);
    StateVector x{};
    const double v0 = start[kStartOmega];
    x[kTheta] = start[kStartTheta];
    x[kThetaPm] = start[kStartThetaPm];
    x[kOmega] = v0;
    x[kOmegaPm] = v0;
    if (m.friction.enabled && v0 != 0.0) {
      // ż = 0 at v0, except below the Stribeck velocity, where the steady state's sign flips
      // with v0's: there the bristles are taken deflected in proportion, so that z0 (and the
      // fit's Jacobian for a segment that starts at rest) is continuous in v0. With the flip, the
      // resting first segment of a bench log (all zeros until armed) had a velocity column 10⁵
      // times any other: Ceres refused the covariance and the fit was pulled (docs/model.md).
      const double ramp = std::min(1.0, std::abs(v0) / m.friction.v_s);
      x[kZ] = std::copysign(ramp * m.lugre.stribeck(v0) / m.friction.delta0, v0);
    }
    const bool disturbed = s.disturbance.type != Signal::Type::kNone;
    const double bristle_rate =
        m.friction.delta0 / std::max(1e-12, std::min(m.friction.T_c, m.friction.T_s));
    std::size_t out = 0;
    const auto residual_row = [&](std::size_t row) {
      const double sim[] = {x[kTheta], x[kThetaPm], x[kOmega], x[kOmegaPm]};
      for (std::size_t c = 0; c < channels.size(); ++c) {
        const std::size_t ch = channels[c];
        const double meas = ch == kChTheta     ? r.theta_rad[row]
                            : ch == kChThetaPm ? r.theta_pm_rad[row]
                            : ch == kChOmega   ? r.omega_rad_s[row]
                                               : r.omega_pm_rad_s[row];
        residuals[out++] = (sim[ch] - meas) * weight[c];
      }
      if (omega_out != nullptr) (*omega_out)[row] = x[kOmega];
    };
    residual_row(seg.begin);
    for (std::size_t k = seg.begin; k < seg.end; ++k) {
      const double t0 = r.t_s[k], span = r.t_s[k + 1] - t0;
      // The LuGre bristle state relaxes at δ0·|θ̇|/g(θ̇), stiff at speed: the sub-step keeps RK4
      // inside its accurate range (h·rate ≤ 1) as well as below substep_s.
      const double rate = m.friction.enabled ? bristle_rate * std::abs(x[kOmega]) : 0.0;
      const int n = std::max(
          1, static_cast<int>(std::ceil(std::max(span / options.substep_s - 1e-9, span * rate))));
      const double h = span / n;
      for (int i = 0; i < n; ++i) {
        const double t = t0 + i * h;
        x = rk4_step_staged<kLoadChainSize>(
            [&](Rk4Stage, double time, const StateVector& state) {
              PlantInput u;
              u.T_pm = input(k, time);
              if (disturbed) u.T_dd = s.disturbance.value(time);
              return plant_derivative(time, state, u, m);
            },
            t, x, h);
      }
      if (!std::isfinite(x[kTheta]) || !std::isfinite(x[kThetaPm])) return false;
      residual_row(k + 1);
    }
    return true;
  }
};

struct SegmentResidual {
  const FitContext* context;
  Segment segment;
  bool operator()(double const* const* parameters, double* residuals) const {
    return context->simulate(segment, parameters[0], parameters[1], residuals);
  }
};

class ProgressForwarder : public ceres::IterationCallback {
 public:
  ProgressForwarder(const IdentifyRequest& request, bool* cancelled)
      : request_(request), cancelled_(cancelled) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    const bool cancel_flag = request_.cancel != nullptr && request_.cancel->load();
    const bool keep = !request_.progress || request_.progress({s.iteration, s.cost});
    if (cancel_flag || !keep) {
      *cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const IdentifyRequest& request_;
  bool* cancelled_;
};

double standard_deviation(const std::vector<double>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0.0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size()));
}

// The slope of θ over up to ±5 rows around `row` (least squares), a starting velocity.
double slope_at(const IdentRecord& r, std::size_t row) {
  const std::size_t lo = row >= 5 ? row - 5 : 0, hi = std::min(r.size() - 1, row + 5);
  double st = 0.0, sy = 0.0;
  const double n = static_cast<double>(hi - lo + 1);
  for (std::size_t i = lo; i <= hi; ++i) {
    st += r.t_s[i];
    sy += r.theta_rad[i];
  }
  double num = 0.0, den = 0.0;
  for (std::size_t i = lo; i <= hi; ++i) {
    num += (r.t_s[i] - st / n) * (r.theta_rad[i] - sy / n);
    den += (r.t_s[i] - st / n) * (r.t_s[i] - st / n);
  }
  return den > 0.0 ? num / den : 0.0;
}

double speed_at(const IdentRecord& r, std::size_t row) {
  return std::abs(r.has_velocities() ? r.omega_rad_s[row] : slope_at(r, row));
}

// Segments of about segment_s. Each boundary moves, within a fifth of a segment, to the row of
// the highest speed: a segment starts with the LuGre state at its steady state for the starting
// velocity, which is exact while sliding but not while stuck (z then holds the history).
std::vector<Segment> make_segments(const IdentRecord& r, double segment_s) {
  std::vector<Segment> out;
  std::size_t b = 0;
  while (b + 1 < r.size()) {
    std::size_t e = b + 1;
    while (e + 1 < r.size() && r.t_s[e] - r.t_s[b] < segment_s) ++e;
    if (r.t_s.back() - r.t_s[e] < 0.5 * segment_s) {
      e = r.size() - 1;  // a short remainder joins the last segment
    } else {
      const std::size_t reach = std::max<std::size_t>(1, (e - b) / 5);
      std::size_t best = e;
      for (std::size_t k = e - reach; k <= std::min(r.size() - 2, e + reach); ++k) {
        if (speed_at(r, k) > speed_at(r, best)) best = k;
      }
      e = best;
    }
    out.push_back({b, e});
    b = e;
  }
  return out;
}

FitContext make_context(const IdentifyRequest& q) {
  FitContext c;
  c.record = &q.record;
  c.base = q.base;
  c.options = q.options;
  const std::string& o = q.record.origin;
  if (q.keys.empty()) throw IdentifyError("no parameters to fit: name at least one scenario key");
  for (const std::string& name : q.keys) {
    const ScenarioKey* k = find_scenario_key(name);
    if (k == nullptr) throw IdentifyError("unknown scenario key \"" + name + "\" (vsa-sim keys)");
    if (!is_identifiable(name)) {
      throw IdentifyError("scenario key \"" + name + "\" cannot be fitted to a record of θ, θ_pm " +
                          "and T_pm (fit one of plant.J, plant.C, plant.m, plant.L1, plant.K_a, " +
                          "plant.C_a, plant.J_pm, plant.C_pm, friction.*, stiffness.K0)");
    }
    if (std::find(c.keys.begin(), c.keys.end(), k) != c.keys.end()) {
      throw IdentifyError("scenario key \"" + name + "\" is named twice");
    }
    if (k->in_use != nullptr && !k->in_use(q.base)) {
      throw IdentifyError("scenario key \"" + name + "\" is not in use by the base scenario " +
                          "(e.g. friction.enabled is false, or the stiffness is not constant)");
    }
    const double v = k->get(q.base);
    if (!(v > 0.0)) {
      throw IdentifyError("scenario key \"" + name + "\" starts at " + std::to_string(v) +
                          ": a fit needs a positive starting value (parameters are fitted as " +
                          "ratios to it)");
    }
    c.keys.push_back(k);
    c.scale.push_back(v);
  }
  const auto named = [&q](std::string_view key) {
    return std::find(q.keys.begin(), q.keys.end(), key) != q.keys.end();
  };
  if (named("plant.m") && named("plant.L1")) {
    throw IdentifyError(
        "plant.m and plant.L1 enter the model only as the gravity torque m·g·L1·sin θ: a record "
        "identifies their product, not both; fit one of them with the other fixed");
  }
  if (q.base.chain.enabled) {
    throw IdentifyError(o +
                        ": the base scenario drives the stiffness-motor chain, which a record " +
                        "of θ, θ_pm and T_pm does not measure (set stiffness.drive to prescribed)");
  }
  if (!(q.options.segment_s > 0.0) || !(q.options.substep_s > 0.0) ||
      q.options.max_iterations < 1 || q.options.threads < 1) {
    throw IdentifyError("identify options: segment_s and substep_s must be > 0, max_iterations " +
                        std::string("and threads ≥ 1"));
  }
  validate_record(q.record);
  c.channels = {kChTheta, kChThetaPm};
  if (q.options.fit_velocities) {
    if (!q.record.has_velocities()) {
      throw IdentifyError(o + ": fitting velocities needs the columns omega and omega_pm");
    }
    c.channels.push_back(kChOmega);
    c.channels.push_back(kChOmegaPm);
  }
  for (const std::size_t ch : c.channels) {
    const std::vector<double>& v = ch == kChTheta     ? q.record.theta_rad
                                   : ch == kChThetaPm ? q.record.theta_pm_rad
                                   : ch == kChOmega   ? q.record.omega_rad_s
                                                      : q.record.omega_pm_rad_s;
    const double sd = standard_deviation(v);
    if (!(sd > 0.0)) {
      throw IdentifyError(o + ": column " + std::string(kChannelNames[ch]) +
                          " never changes: the record has no motion to fit");
    }
    c.weight.push_back(1.0 / sd);
  }
  return c;
}

// θ̇ goes both ways by more than ten Stribeck velocities and 1 % of its largest magnitude (the
// transmission's ringing at a start is no reversal).
bool reverses(const std::vector<double>& omega, double v_s) {
  double hi = 0.0, lo = 0.0;
  for (const double w : omega) {
    hi = std::max(hi, w);
    lo = std::min(lo, w);
  }
  const double threshold = std::max(10.0 * v_s, 0.01 * std::max(hi, -lo));
  return hi > threshold && -lo > threshold;
}

}  // namespace

IdentifyResult identify(const IdentifyRequest& q) {
  const FitContext c = make_context(q);
  const IdentRecord& r = q.record;
  const std::vector<Segment> segments = make_segments(r, q.options.segment_s);
  const std::size_t p = c.keys.size(), nc = c.channels.size();

  std::vector<double> ratio(p, 1.0);
  // The segments' starting states, from the record to begin with: fitted, because a measured
  // start carries its noise into every row of the segment (docs/model.md, "Standard errors").
  std::vector<std::array<double, kStartSize>> start(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::size_t b = segments[i].begin;
    start[i] = {r.theta_rad[b], r.theta_pm_rad[b],
                r.has_velocities() ? r.omega_rad_s[b] : slope_at(r, b)};
  }
  std::size_t n_residuals = 0;
  for (const Segment& s : segments) n_residuals += s.rows() * nc;
  const std::size_t n_unknowns = p + kStartSize * segments.size();
  if (n_residuals <= n_unknowns) {
    throw IdentifyError(r.origin + ": " + std::to_string(n_residuals) + " residuals for " +
                        std::to_string(n_unknowns) + " unknowns: the record is too short");
  }

  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> blocks(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<SegmentResidual, ceres::FORWARD>(
        new SegmentResidual{&c, segments[i]});
    cost->AddParameterBlock(static_cast<int>(p));
    cost->AddParameterBlock(static_cast<int>(kStartSize));
    cost->SetNumResiduals(static_cast<int>(segments[i].rows() * nc));
    blocks[i] = problem.AddResidualBlock(cost, nullptr, ratio.data(), start[i].data());
  }
  for (std::size_t i = 0; i < p; ++i) {
    const ValueRange& range = c.keys[i]->range;
    // Ratios stay within 10⁻³ … 10³ of the start and inside the key's range.
    const double lo = std::max(range.lo / c.scale[i], 1e-3),
                 hi = std::min(range.hi / c.scale[i], 1e3);
    problem.SetParameterLowerBound(ratio.data(), static_cast<int>(i), lo);
    problem.SetParameterUpperBound(ratio.data(), static_cast<int>(i), hi);
  }

  IdentifyResult res;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.num_threads = q.options.threads;
  options.max_num_iterations = q.options.max_iterations;
  options.function_tolerance = 1e-9;
  // The bounds are far from the solution: project steps onto them instead of a line search along
  // each projected step (two more Jacobians per iteration).
  options.max_num_line_search_step_size_iterations = 0;
  ProgressForwarder progress(q, &res.cancelled);
  options.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!std::isfinite(summary.initial_cost) || summary.termination_type == ceres::FAILURE) {
    throw IdentifyError(r.origin + ": the fit failed: " + summary.message +
                        " (the simulation diverges from the starting values?)");
  }
  res.initial_cost = summary.initial_cost;
  res.final_cost = summary.final_cost;
  res.iterations = static_cast<int>(summary.iterations.size()) - 1;
  res.segments = segments.size();

  // The covariance of the ratios: the sandwich H⁻¹·B·H⁻¹ over the segments (docs/model.md,
  // "Standard errors"). A segment's residuals are not independent (its start is a measured,
  // noisy state that every row after it carries; quantisation and the starting friction state
  // are alike row to row), so σ²·H⁻¹ of independent rows is too small; the segments are nearly
  // independent of each other. H⁻¹ is Ceres' covariance block of the ratios (the segments'
  // starting states eliminated); B sums the segments' gradients g_s = J_sᵀ·r_s (its part for the
  // segment's start is 0 at the solution) with neighbours' cross terms at the Bartlett weight ½
  // (Newey–West, lag 1: neighbours share their boundary row), times G/(G − 1)·(N − 1)/(N − P), the
  // cluster-robust small-sample factor (CR1).
  std::vector<double> cov(p * p, std::numeric_limits<double>::quiet_NaN());
  ceres::Covariance::Options copt;
  copt.algorithm_type = ceres::DENSE_SVD;
  copt.num_threads = q.options.threads;
  ceres::Covariance covariance(copt);
  const std::vector<std::pair<const double*, const double*>> ratio_block = {
      {ratio.data(), ratio.data()}};
  bool have_cov = covariance.Compute(ratio_block, &problem);
  std::vector<double> h_inv(p * p);
  if (have_cov) {
    have_cov = covariance.GetCovarianceBlock(ratio.data(), ratio.data(), h_inv.data());
  }
  if (have_cov) {
    std::vector<std::vector<double>> g(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
      ceres::Problem::EvaluateOptions eopt;
      eopt.residual_blocks = {blocks[i]};
      eopt.parameter_blocks = {ratio.data()};
      eopt.num_threads = q.options.threads;
      problem.Evaluate(eopt, nullptr, nullptr, &g[i], nullptr);
    }
    std::vector<double> b(p * p, 0.0);
    for (std::size_t i = 0; i < segments.size(); ++i) {
      for (std::size_t j = 0; j < p; ++j) {
        for (std::size_t k = 0; k < p; ++k) {
          b[j * p + k] += g[i][j] * g[i][k];
          if (i + 1 < segments.size()) {
            b[j * p + k] += 0.5 * (g[i][j] * g[i + 1][k] + g[i + 1][j] * g[i][k]);
          }
        }
      }
    }
    const double groups = static_cast<double>(segments.size());
    const double cr1 = groups / std::max(1.0, groups - 1.0) * static_cast<double>(n_residuals - 1) /
                       static_cast<double>(n_residuals - n_unknowns);
    std::vector<double> hb(p * p, 0.0);
    for (std::size_t j = 0; j < p; ++j) {
      for (std::size_t k = 0; k < p; ++k) {
        for (std::size_t l = 0; l < p; ++l) hb[j * p + k] += h_inv[j * p + l] * b[l * p + k];
      }
    }
    for (std::size_t j = 0; j < p; ++j) {
      for (std::size_t k = 0; k < p; ++k) {
        double v = 0.0;
        for (std::size_t l = 0; l < p; ++l) v += hb[j * p + l] * h_inv[l * p + k];
        cov[j * p + k] = cr1 * v;
      }
    }
  } else {
    std::string names;
    for (const std::string& k : q.keys) names += (names.empty() ? "" : ", ") + k;
    res.warnings.push_back("the record does not identify " + names +
                           " together (rank-deficient Jacobian: no covariance); fit fewer of "
                           "them or excite the rig more");
  }

  // The residuals per channel and row at the estimate, and the simulated θ̇ for the checks.
  res.t_s = r.t_s;
  std::vector<std::vector<double>> series(nc, std::vector<double>(r.size(), 0.0));
  std::vector<double> omega(r.size(), 0.0);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    std::vector<double> e(s.rows() * nc);
    c.simulate(s, ratio.data(), start[i].data(), e.data(), &omega);
    for (std::size_t row = s.begin; row <= s.end; ++row) {
      for (std::size_t ch = 0; ch < nc; ++ch) {
        series[ch][row] = e[(row - s.begin) * nc + ch] / c.weight[ch];
      }
    }
  }
  res.fitted = c.scenario_at(ratio.data());
  for (std::size_t i = 0; i < p; ++i) {
    FittedParameter f;
    f.key = q.keys[i];
    f.initial = c.scale[i];
    f.value = ratio[i] * c.scale[i];
    f.std_error = std::sqrt(cov[i * p + i]) * c.scale[i];
    const ValueRange& range = c.keys[i]->range;
    f.at_bound = f.value <= std::max(range.lo, 1e-3 * c.scale[i]) * (1 + 1e-9) ||
                 f.value >= std::min(range.hi, 1e3 * c.scale[i]) * (1 - 1e-9);
    if (f.at_bound) {
      res.warnings.push_back(f.key + " ended on its bound (" + std::to_string(f.value) +
                             "): the record pushes it out of its range");
    } else if (have_cov && f.std_error > kPoorRelativeError * std::abs(f.value)) {
      res.warnings.push_back(f.key + " is poorly determined by the record (std error " +
                             std::to_string(f.std_error) + " for " + std::to_string(f.value) + ")");
    }
    res.parameters.push_back(f);
  }
  res.correlation.assign(p, std::vector<double>(p, std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      res.correlation[i][j] = cov[i * p + j] / std::sqrt(cov[i * p + i] * cov[j * p + j]);
      if (j > i && std::abs(res.correlation[i][j]) > kCorrelationLimit) {
        res.warnings.push_back(q.keys[i] + " and " + q.keys[j] + " are correlated by " +
                               std::to_string(res.correlation[i][j]) +
                               ": the record does not tell them apart");
      }
    }
  }

  for (std::size_t ch = 0; ch < nc; ++ch) {
    double ss = 0.0;
    for (const double x : series[ch]) ss += x * x;
    ChannelFit f;
    f.channel = kChannelNames[c.channels[ch]];
    f.nrmse = std::sqrt(ss / static_cast<double>(r.size() - 1)) * c.weight[ch];
    f.residual = std::move(series[ch]);
    res.channels.push_back(std::move(f));
  }
  const bool friction_fitted = std::any_of(q.keys.begin(), q.keys.end(), [](const std::string& k) {
    return k.starts_with("friction.");
  });
  if (friction_fitted && !reverses(omega, res.fitted.friction.v_s)) {
    res.warnings.push_back(
        "friction is fitted but θ̇ never changes sign in the record: Coulomb and static "
        "friction are not identifiable from it (add slow reversals)");
  }
  try {
    validate(res.fitted, r.origin + " (fitted)");
  } catch (const ScenarioError& e) {
    res.warnings.push_back(std::string("the fitted scenario does not validate: ") + e.what());
  }
  return res;
}

}  // namespace vsa
