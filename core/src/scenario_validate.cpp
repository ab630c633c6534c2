// Rejects impossible scenarios before anything runs, naming the key.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "vsa/core/lmi.hpp"

#include "json_reader.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// The plausible physical range of every numeric key: the one place these numbers live
// (docs/scenarios.md lists them). A value outside is refused with the key, the value and the
// range; further rules between keys (T_s >= T_c, |A| <= K0, …) are checked in validate().
constexpr detail::KeyRange kRanges[] = {
    // plant
    {"plant.J", 0, 100, true, "kg·m²"},
    {"plant.C", 0, 1e3, false, "N·m·s/rad"},
    {"plant.m", 0, 1e3, false, "kg"},
    {"plant.g", 0, 100, false, "m/s²"},
    {"plant.L1", 0, 10, false, "m"},
    {"plant.J_pm", 0, 100, true, "kg·m²"},
    {"plant.C_pm", 0, 1e3, false, "N·m·s/rad"},
    {"plant.K_a", 0, 1e7, true, "N·m/rad"},
    {"plant.C_a", 0, 1e3, false, "N·m·s/rad"},
    {"plant.J_sm", 0, 100, true, "kg·m²"},
    {"plant.C_sm", 0, 1e3, false, "N·m·s/rad"},
    {"plant.K_a1", 0, 1e7, true, "N·m/rad"},
    {"plant.C_a1", 0, 1e3, false, "N·m·s/rad"},
    {"plant.J_1", 0, 100, true, "kg·m²"},
    {"plant.C_1", 0, 1e3, false, "N·m·s/rad"},
    // friction
    {"friction.delta0", 0, 1e7, true, "N·m/rad"},
    {"friction.delta1", 0, 1e4, false, "N·m·s/rad"},
    {"friction.delta2", 0, 1e3, false, "N·m·s/rad"},
    {"friction.T_c", 0, 1e3, true, "N·m"},
    {"friction.T_s", 0, 1e3, true, "N·m"},
    {"friction.v_s", 0, 1e3, true, "rad/s"},
    // stiffness
    {"stiffness.K0", 0, 1e6, false, "N·m/rad"},
    {"stiffness.amplitude", -1e6, 1e6, false, "N·m/rad"},
    {"stiffness.frequency_hz", 0, 1e4, false, "Hz"},
    {"stiffness.phase_rad", -1e3, 1e3, false, "rad"},
    {"stiffness.geometry.E", 0, 1e13, true, "Pa"},
    {"stiffness.geometry.width", 0, 1, true, "m"},
    {"stiffness.geometry.thickness", 0, 1, true, "m"},
    {"stiffness.geometry.l", 0, 1, true, "m"},
    {"stiffness.geometry.e", 0, 1, true, "m"},
    {"stiffness.geometry.r_t", 0, 1, true, "m"},
    {"stiffness.geometry.r", 0, 1, true, "m"},
    {"stiffness.geometry.h", 0, 1, true, "m"},
    {"stiffness.geometry.theta0", 0, kTwoPi, true, "rad"},
    {"stiffness.table.points.x", -1e6, 1e6, false, "s or rad"},
    {"stiffness.table.points.K", 0, 1e6, false, "N·m/rad"},
    {"stiffness_chain.T_r", -1e3, 1e3, false, "N·m"},
    // input, stiffness_input, disturbance (the same ranges for the three)
    {"signal.amplitude_Nm", -1e3, 1e3, false, "N·m"},
    {"signal.offset_Nm", -1e3, 1e3, false, "N·m"},
    {"signal.frequency_hz", 0, 1e4, false, "Hz"},
    {"signal.phase_rad", -1e3, 1e3, false, "rad"},
    {"signal.t0", -1e5, 1e5, false, "s"},
    {"signal.f1_hz", 0, 1e4, false, "Hz"},
    {"signal.sweep_s", 0, 1e5, true, "s"},
    // controller
    {"controller.kp1", 0, 1e6, true, "1/s"},
    {"controller.kp2", 0, 1e6, true, "N·m·s/rad"},
    {"controller.eta1", 0, 1e3, false, "N·m"},
    {"controller.X", 0, 1e6, true, ""},
    {"controller.xi", 0, 1e6, false, ""},
    {"controller.Omega", 0, 1e6, true, ""},
    {"controller.boundary_layer", 0, 1e3, true, "rad/s"},
    {"controller.Kp", 0, 1e7, true, "N·m/rad"},
    {"controller.Kd", 0, 1e5, false, "N·m·s/rad"},
    {"controller.torque_limit_Nm", 0, 1e4, false, "N·m"},
    // reference
    {"reference.amplitude", -100, 100, false, "rad"},
    {"reference.offset", -100, 100, false, "rad"},
    {"reference.frequency_hz", 0, 100, false, "Hz"},
    {"reference.phase_rad", -1e3, 1e3, false, "rad"},
    {"reference.t0", -1e5, 1e5, false, "s"},
    // loop
    {"loop.sample_period", 0, 1, false, "s"},
    {"loop.encoder_bits", 0, 40, false, ""},
    {"loop.noise_rad", 0, 1, false, "rad"},
    {"loop.noise_rad_s", 0, 100, false, "rad/s"},
    {"loop.seed", 0, 2147483647, false, ""},
    // sim
    {"sim.dt", 0, 1e-2, true, "s"},
    {"sim.duration", 0, 1e5, true, "s"},
    {"sim.output_dt", 0, 1e5, true, "s"},
    {"sim.rtol", 1e-13, 0.5, false, ""},
    {"sim.atol", 1e-20, 1, false, ""},
    {"sim.max_dt", 0, 1, true, "s"},
    // initial (angles in rad, velocities in rad/s)
    {"initial", -1e3, 1e3, false, "rad or rad/s"},
};

// Work a run may ask for (docs/scenarios.md), refused before it starts.
constexpr double kMaxSteps = 1e10;         // integration steps (rk4: duration/dt)
constexpr double kMaxOutputSamples = 1e7;  // rows of output: duration/output_dt
constexpr double kMaxTorqueSamples = 1e6;  // points of the torque-limit check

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
  // `value` must lie in the range of `table_key` (the key itself unless the range is shared).
  void range(const std::string& key, double value, const char* table_key = nullptr) const {
    const detail::KeyRange* r = detail::key_range(table_key ? table_key : key);
    if (!r) throw std::logic_error("no range for scenario key " + key);
    std::string rule;
    if (!std::isfinite(value)) {
      rule = "must be finite";
    } else if (r->lo_open ? !(value > r->lo) : !(value >= r->lo)) {
      rule = (r->lo_open ? "must be > " : "must be >= ") + detail::number_text(r->lo);
    } else if (!(value <= r->hi)) {
      rule = "must be <= " + detail::number_text(r->hi);
    } else {
      return;
    }
    fail(key, rule + "; the range is " + detail::range_text(*r) + " (got " +
                  detail::number_text(value) + ")");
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

void validate_signal(const Checker& c, const std::string& key, const Signal& s) {
  c.range(key + ".amplitude_Nm", s.amplitude, "signal.amplitude_Nm");
  c.range(key + ".offset_Nm", s.offset, "signal.offset_Nm");
  c.range(key + ".frequency_hz", s.frequency_hz, "signal.frequency_hz");
  c.range(key + ".phase_rad", s.phase_rad, "signal.phase_rad");
  c.range(key + ".t0", s.t0, "signal.t0");
  if (s.type == Signal::Type::kChirp) {
    c.range(key + ".f1_hz", s.f1_hz, "signal.f1_hz");
    c.range(key + ".sweep_s", s.sweep_s, "signal.sweep_s");
  }
}

void validate_stiffness(const Checker& c, const StiffnessProfile& k) {
  switch (k.mode()) {
    case StiffnessMode::kConstant:
      c.range("stiffness.K0", k.K0());
      return;
    case StiffnessMode::kSine:
      c.range("stiffness.K0", k.K0());
      c.range("stiffness.amplitude", k.amplitude());
      c.require(std::abs(k.amplitude()) <= k.K0(), "stiffness.amplitude", k.amplitude(),
                "|amplitude| must not exceed K0 (the stiffness would turn negative)");
      c.range("stiffness.frequency_hz", k.frequency_hz());
      c.range("stiffness.phase_rad", k.phase_rad());
      return;
    case StiffnessMode::kMechanism: {
      const MechanismGeometry& g = k.geometry();
      c.range("stiffness.geometry.E", g.E);
      c.range("stiffness.geometry.width", g.width);
      c.range("stiffness.geometry.thickness", g.thick);
      c.range("stiffness.geometry.l", g.l);
      c.range("stiffness.geometry.e", g.e);
      c.range("stiffness.geometry.r_t", g.r_t);
      c.range("stiffness.geometry.r", g.r);
      c.require(g.r > g.r_t, "stiffness.geometry.r", g.r,
                "must be larger than r_t (the roller centre lies outside the roller)");
      c.range("stiffness.geometry.h", g.h);
      c.range("stiffness.geometry.theta0", g.theta0);
      // The peak K of Eq. 2 must lie in the range of a stiffness (that of stiffness.K0).
      const detail::KeyRange* K = detail::key_range("stiffness.K0");
      c.require(g.peak_stiffness() <= K->hi, "stiffness.geometry", g.peak_stiffness(),
                "the geometry's peak stiffness (Eq. 2) must be in " + detail::range_text(*K));
      return;
    }
    case StiffnessMode::kTable:
      for (double K : k.table_data().K) {
        c.range("stiffness.table.points", K, "stiffness.table.points.K");
      }
      for (double x : k.table_data().x) {
        c.range("stiffness.table.points", x, "stiffness.table.points.x");
      }
      return;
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
  c.range("sim.dt", m.dt);
  c.range("sim.duration", m.duration);
  c.range("sim.output_dt", m.output_dt);
  c.require(m.output_dt >= m.dt, "sim.output_dt", m.output_dt, "must be >= sim.dt");
  check_work(c, "sim.output_dt", m.output_dt, m.duration, std::floor(m.duration / m.output_dt),
             kMaxOutputSamples, "output samples");
  if (m.integrator == IntegratorType::kRk4) {
    check_work(c, "sim.dt", m.dt, m.duration, std::ceil(m.duration / m.dt), kMaxSteps, "steps");
    c.require(multiple_of(m.output_dt, m.dt), "sim.output_dt", m.output_dt,
              "must be a whole multiple of sim.dt for the fixed-step integrator");
  } else {
    c.range("sim.rtol", m.rtol);
    c.range("sim.atol", m.atol);
    c.range("sim.max_dt", m.max_dt);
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

void validate_controller(const Checker& c, const Scenario& s) {
  const ControllerGains& g = s.controller;
  c.range("controller.torque_limit_Nm", g.torque_limit_Nm);
  if (g.type == ControllerType::kPd) {
    c.range("controller.Kp", g.Kp);
    c.range("controller.Kd", g.Kd);
    return;
  }
  c.range("controller.kp1", g.kp1);
  c.range("controller.kp2", g.kp2);
  c.range("controller.eta1", g.eta1);
  if (g.switching != SwitchingFunction::kSign) {
    c.range("controller.boundary_layer", g.boundary_layer);
  }
  if (g.type != ControllerType::kDobSmc) return;
  c.range("controller.xi", g.xi);
  c.range("controller.Omega", g.Omega);
  c.range("controller.X", g.X);
  validate_lmi(c, g);
}

}  // namespace

namespace detail {
const KeyRange* key_range(std::string_view key) {
  for (const KeyRange& r : kRanges) {
    if (key == r.key) return &r;
  }
  return nullptr;
}
}  // namespace detail

void validate(const Scenario& s, const std::string& origin) {
  const Checker c(origin);
  const PlantParams& p = s.plant;
  for (auto [key, value] : {std::pair{"plant.J", p.J},
                            {"plant.C", p.C},
                            {"plant.m", p.m},
                            {"plant.g", p.g},
                            {"plant.L1", p.L1},
                            {"plant.J_pm", p.J_pm},
                            {"plant.C_pm", p.C_pm},
                            {"plant.K_a", p.K_a},
                            {"plant.C_a", p.C_a}}) {
    c.range(key, value);
  }
  if (s.chain.enabled) {
    for (auto [key, value] : {std::pair{"plant.J_sm", p.J_sm},
                              {"plant.C_sm", p.C_sm},
                              {"plant.K_a1", p.K_a1},
                              {"plant.C_a1", p.C_a1},
                              {"plant.J_1", p.J_1},
                              {"plant.C_1", p.C_1},
                              {"stiffness_chain.T_r", s.chain.T_r}}) {
      c.range(key, value);
    }
  }
  const FrictionParams& f = s.friction;
  if (f.enabled) {
    c.range("friction.delta0", f.delta0);
    c.range("friction.delta1", f.delta1);
    c.range("friction.delta2", f.delta2);
    c.range("friction.T_c", f.T_c);
    c.range("friction.T_s", f.T_s);
    c.require(f.T_s >= f.T_c, "friction.T_s", f.T_s,
              "must be >= friction.T_c (static friction below Coulomb friction)");
    c.range("friction.v_s", f.v_s);
  }
  validate_stiffness(c, s.stiffness);
  if (s.stiffness.needs_chain() && !s.chain.enabled) {
    throw ScenarioError(detail::scenario_message(
        origin, "stiffness.drive",
        "\"chain\" needs stiffness_chain.enabled = true (the chain angle drives K)"));
  }
  validate_signal(c, "input", s.input);
  validate_signal(c, "stiffness_input", s.stiffness_input);
  validate_signal(c, "disturbance", s.disturbance);
  for (auto [key, index] : {std::pair{"initial.theta", kTheta},
                            {"initial.omega", kOmega},
                            {"initial.theta_pm", kThetaPm},
                            {"initial.omega_pm", kOmegaPm},
                            {"initial.z", kZ},
                            {"initial.theta_sm", kThetaSm},
                            {"initial.omega_sm", kOmegaSm},
                            {"initial.theta_1", kTheta1},
                            {"initial.omega_1", kOmega1}}) {
    c.range(key, s.initial[index], "initial");
  }

  validate_sim(c, s);
  const SimSettings& m = s.sim;
  const LoopSettings& l = s.loop;
  c.range("loop.sample_period", l.sample_period);
  if (l.sample_period > 0.0) {
    c.require(l.sample_period >= m.dt &&
                  (m.integrator != IntegratorType::kRk4 || multiple_of(l.sample_period, m.dt)),
              "loop.sample_period", l.sample_period,
              "must be >= sim.dt and, with rk4, a whole multiple of it");
  } else if (s.closed_loop() && m.integrator == IntegratorType::kDopri5) {
    c.require(false, "loop.sample_period", l.sample_period,
              "must be > 0 with the error-controlled integrator (the controller needs a period)");
  }
  c.range("loop.encoder_bits", l.encoder_bits);
  c.range("loop.noise_rad", l.noise_rad);
  c.range("loop.noise_rad_s", l.noise_rad_s);
  c.range("loop.seed", l.seed);

  if (!s.closed_loop()) return;
  validate_controller(c, s);
  try {
    validate_gains(s.controller);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(detail::scenario_message(origin, "", e.what()));
  }
  const Reference& r = s.reference;
  c.range("reference.amplitude", r.amplitude);
  c.range("reference.offset", r.offset);
  c.range("reference.frequency_hz", r.frequency_hz);
  c.range("reference.phase_rad", r.phase_rad);
  c.range("reference.t0", r.t0);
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
  m.J = s.plant.J;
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
