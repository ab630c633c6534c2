// Rejects impossible scenarios before anything runs, naming the key: each key's own range from
// the registry (vsa/core/keys.hpp), then the rules between keys, written here.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "vsa/core/keys.hpp"
#include "vsa/core/lmi.hpp"

#include "json_reader.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

namespace {

// Work a run may ask for (docs/scenarios.md), refused before it starts.
constexpr double kMaxSteps = 1e10;         // integration steps (rk4: duration/dt)
constexpr double kMaxOutputSamples = 1e7;  // rows of output: duration/output_dt
constexpr double kMaxTorqueSamples = 1e6;  // points of the torque-limit check

std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) {
    text += ' ';
    text += unit;
  }
  return text;
}

class Checker {
 public:
  explicit Checker(const std::string& origin) : origin_(origin) {}
  void require(bool ok, const std::string& key, double value, const std::string& rule) const {
    if (ok) return;
    fail(key, rule + " (got " + detail::number_text(value) + ")");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(detail::scenario_message(origin_, key, what));
  }
  // `value` of `key` must lie in `r`; `range_text` says the whole rule ("(0, 100] kg·m²").
  void range(std::string_view key, const ValueRange& r, const std::string& range_text,
             double value) const {
    std::string rule;
    if (!std::isfinite(value)) {
      rule = "must be finite";
    } else if (r.lo_open ? !(value > r.lo) : !(value >= r.lo)) {
      rule = (r.lo_open ? "must be > " : "must be >= ") + detail::number_text(r.lo);
    } else if (!(value <= r.hi)) {
      rule = "must be <= " + detail::number_text(r.hi);
    } else {
      return;
    }
    fail(std::string(key),
         rule + "; the range is " + range_text + " (got " + detail::number_text(value) + ")");
  }
  // The key's own rule from the registry.
  void range(const ScenarioKey& k, double value) const {
    range(k.path, k.range, with_unit(key_range_text(k), k.unit), value);
  }
  void finite(const std::string& key, double v) const {
    require(std::isfinite(v), key, v, "must be finite");
  }

 private:
  const std::string& origin_;
};

bool multiple_of(double a, double b) {
  const double n = a / b;
  return std::abs(n - std::round(n)) < 1e-6 * std::max(1.0, n);
}

// The rules between the stiffness keys; their ranges are checked from the registry.
void validate_stiffness(const Checker& c, const StiffnessProfile& k) {
  switch (k.mode()) {
    case StiffnessMode::kConstant:
      return;
    case StiffnessMode::kSine:
      c.require(std::abs(k.amplitude()) <= k.K0(), "stiffness.amplitude", k.amplitude(),
                "|amplitude| must not exceed K0 (the stiffness would turn negative)");
      return;
    case StiffnessMode::kMechanism: {
      const MechanismGeometry& g = k.geometry();
      c.require(g.r > g.r_t, "stiffness.geometry.r", g.r,
                "must be larger than r_t (the roller centre lies outside the roller)");
      // The peak K of Eq. 2 must lie in the range of a stiffness (that of stiffness.K0).
      const ScenarioKey& K = scenario_key("stiffness.K0");
      c.require(g.peak_stiffness() <= K.range.hi, "stiffness.geometry", g.peak_stiffness(),
                "the geometry's peak stiffness (Eq. 2) must be in " +
                    with_unit(key_range_text(K), K.unit));
      return;
    }
    case StiffnessMode::kTable: {
      if (k.table_data().x.empty()) {
        c.fail("stiffness.table.points",
               "is required with stiffness.mode = table (at least two points [x, K])");
      }
      if (const char* problem = k.table_problem()) c.fail("stiffness.table", problem);
      const ScenarioKey& points = scenario_key("stiffness.table.points");
      const std::string K_text = with_unit(range_text(points.range), "N·m/rad");
      const std::string x_text = with_unit(range_text(kTablePointXRange), "s or rad");
      for (double K : k.table_data().K) c.range(points.path, points.range, K_text, K);
      for (double x : k.table_data().x) c.range(points.path, kTablePointXRange, x_text, x);
      return;
    }
  }
}

// Largest |T_pm| the reference needs in steady state, from the nominal load-side model:
// J·θ̈d + C·θ̇d + m·g·L1·sin θd + T_vs(θd) + T_c, sampled over the run (every 1 ms, at least 1000
// and at most kMaxTorqueSamples points).
double required_torque(const Scenario& s) {
  const ControllerModel m = controller_model(s);
  double peak = 0.0;
  const double dt =
      std::max(std::min(1e-3, s.sim.duration / 1000.0), s.sim.duration / kMaxTorqueSamples);
  for (double t = 0.0; t <= s.sim.duration; t += dt) {
    const ReferenceSample r = s.reference.sample(t);
    const double T = m.J * r.ddtheta_d + m.C * r.dtheta_d +
                     s.plant.m * s.plant.g * s.plant.L1 * (s.gravity ? std::sin(r.theta_d) : 0.0) +
                     m.stiffness.elastic_torque(t, r.theta_d, 0.0);
    peak = std::max(peak, std::abs(T) + (s.friction.enabled ? s.friction.T_c : 0.0));
  }
  return peak;
}

// "sim.dt = 1e-20 s over sim.duration = 4 s is 4e+20 steps; the limit is 1e+10"
void check_work(const Checker& c, const std::string& key, double step, double duration,
                double count, double limit, const char* what) {
  if (count <= limit) return;
  std::ostringstream msg;  // counts to 6 digits: "4e+20 steps", not "3.9999999999999996e+20"
  msg << key << " = " << detail::number_text(step)
      << " s over sim.duration = " << detail::number_text(duration) << " s is " << count << " "
      << what << "; the limit is " << limit;
  c.fail(key, msg.str());
}

void validate_sim(const Checker& c, const Scenario& s) {
  const SimSettings& m = s.sim;
  c.require(m.output_dt >= m.dt, "sim.output_dt", m.output_dt, "must be >= sim.dt");
  check_work(c, "sim.output_dt", m.output_dt, m.duration, std::floor(m.duration / m.output_dt),
             kMaxOutputSamples, "output samples");
  if (m.integrator == IntegratorType::kRk4) {
    check_work(c, "sim.dt", m.dt, m.duration, std::ceil(m.duration / m.dt), kMaxSteps, "steps");
    c.require(multiple_of(m.output_dt, m.dt), "sim.output_dt", m.output_dt,
              "must be a whole multiple of sim.dt for the fixed-step integrator");
  } else {
    // The fewest steps dopri5 can take: one per max_dt, and one per controller period.
    check_work(c, "sim.max_dt", m.max_dt, m.duration, std::ceil(m.duration / m.max_dt), kMaxSteps,
               "steps at least");
    if (s.closed_loop() && s.loop.sample_period > 0.0) {
      check_work(c, "loop.sample_period", s.loop.sample_period, m.duration,
                 std::ceil(m.duration / s.loop.sample_period), kMaxSteps, "controller periods");
    }
  }
}

// Eq. 18 with bounds that read back exactly: a value equal to a printed bound is accepted.
void validate_lmi(const Checker& c, const ControllerGains& g) {
  const LmiRange range = lmi_feasible_range(g.xi, g.Omega);
  if (!range.feasible) {
    c.fail("controller.Omega", "controller.Omega = " + detail::number_text(g.Omega) +
                                   " with controller.xi = " + detail::number_text(g.xi) +
                                   ": the LMI of Eq. 18 has no solution (needs xi*Omega <= 1)");
  }
  if (!lmi_feasible(g.X, g.xi, g.Omega)) {
    c.fail("controller.X", "controller.X = " + detail::number_text(g.X) +
                               " is LMI-infeasible for xi = " + detail::number_text(g.xi) +
                               ", Omega = " + detail::number_text(g.Omega) + ": Eq. 18 needs " +
                               lmi_bounds_text(range));
  }
}

}  // namespace

void validate(const Scenario& s, const std::string& origin) {
  const Checker c(origin);
  // Every key's own range, while the model uses it (the registry, vsa/core/keys.hpp).
  for (const ScenarioKey& k : scenario_keys()) {
    if ((k.type == KeyType::kNumber || k.type == KeyType::kInteger) && k.in_use(s)) {
      c.range(k, k.get(s));
    }
  }

  // The rules between keys.
  const FrictionParams& f = s.friction;
  if (f.enabled) {
    c.require(f.T_s >= f.T_c, "friction.T_s", f.T_s,
              "must be >= friction.T_c (static friction below Coulomb friction)");
  }
  validate_stiffness(c, s.stiffness);
  if (s.stiffness.needs_chain() && !s.chain.enabled) {
    throw ScenarioError(detail::scenario_message(
        origin, "stiffness.drive",
        "\"chain\" needs stiffness_chain.enabled = true (the chain angle drives K)"));
  }
  validate_sim(c, s);
  const SimSettings& m = s.sim;
  const LoopSettings& l = s.loop;
  if (l.sample_period > 0.0) {
    c.require(l.sample_period >= m.dt &&
                  (m.integrator != IntegratorType::kRk4 || multiple_of(l.sample_period, m.dt)),
              "loop.sample_period", l.sample_period,
              "must be >= sim.dt and, with rk4, a whole multiple of it");
  } else if (s.closed_loop() && m.integrator == IntegratorType::kDopri5) {
    c.require(false, "loop.sample_period", l.sample_period,
              "must be > 0 with the error-controlled integrator (the controller needs a period)");
  }

  if (!s.closed_loop()) return;
  if (l.velocity_source == VelocitySource::kEncoder) {
    // The estimator differences the counts between control instants on the rig's µs clock.
    c.require(l.sample_period >= 1e-6, "loop.sample_period", l.sample_period,
              "must be >= 1e-06 s with loop.velocity_source = encoder (the estimator "
              "differences the encoder counts between control instants on a µs clock, as the "
              "rig does; a continuous loop has no such instants)");
  }
  if (s.controller.type == ControllerType::kDobSmc) validate_lmi(c, s.controller);
  try {
    validate_gains(s.controller);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(detail::scenario_message(origin, "", e.what()));
  }
  if (s.controller.torque_limit_Nm > 0.0) {
    const double need = required_torque(s);
    std::ostringstream rule;
    rule << "the reference needs about " << need << " N·m in steady state, more than "
         << "controller.torque_limit_Nm";
    c.require(need <= s.controller.torque_limit_Nm, "controller.torque_limit_Nm",
              s.controller.torque_limit_Nm, rule.str());
  }
}

PlantModel plant_model(const Scenario& s) {
  return PlantModel::make(s.plant, s.friction, s.gravity, s.stiffness, s.chain);
}

ControllerModel controller_model(const Scenario& s) {
  ControllerModel m;
  m.J = s.plant.J * s.model_J_ratio;
  m.C = s.plant.C;
  m.mgL = s.gravity_compensation ? s.plant.m * s.plant.g * s.plant.L1 : 0.0;
  m.K_a = s.plant.K_a;
  m.C_a = s.plant.C_a;
  m.J_pm = s.plant.J_pm;
  m.C_pm = s.plant.C_pm;
  m.stiffness = s.stiffness;
  return m;
}

}  // namespace vsa
