// Rejects impossible scenarios before anything runs, naming the key.
#include <cmath>
#include <sstream>

#include "json_reader.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

namespace {

class Checker {
 public:
  explicit Checker(const std::string& origin) : origin_(origin) {}
  void require(bool ok, const std::string& key, double value, const std::string& rule) const {
    if (ok) return;
    std::ostringstream what;
    what << rule << " (got " << value << ")";
    throw ScenarioError(detail::scenario_message(origin_, key, what.str()));
  }
  void positive(const std::string& key, double v) const {
    require(std::isfinite(v) && v > 0.0, key, v, "must be > 0");
  }
  void non_negative(const std::string& key, double v) const {
    require(std::isfinite(v) && v >= 0.0, key, v, "must be >= 0");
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
  c.finite(key + ".amplitude_Nm", s.amplitude);
  c.finite(key + ".offset_Nm", s.offset);
  c.non_negative(key + ".frequency_hz", s.frequency_hz);
  c.finite(key + ".phase_rad", s.phase_rad);
  c.finite(key + ".t0", s.t0);
  if (s.type == Signal::Type::kChirp) {
    c.non_negative(key + ".f1_hz", s.f1_hz);
    c.positive(key + ".sweep_s", s.sweep_s);
  }
}

void validate_stiffness(const Checker& c, const StiffnessProfile& k) {
  switch (k.mode()) {
    case StiffnessMode::kConstant:
      c.non_negative("stiffness.K0", k.K0());
      return;
    case StiffnessMode::kSine:
      c.non_negative("stiffness.K0", k.K0());
      c.require(std::abs(k.amplitude()) <= k.K0(), "stiffness.amplitude", k.amplitude(),
                "|amplitude| must not exceed K0 (the stiffness would turn negative)");
      c.non_negative("stiffness.frequency_hz", k.frequency_hz());
      c.finite("stiffness.phase_rad", k.phase_rad());
      return;
    case StiffnessMode::kMechanism: {
      const MechanismGeometry& g = k.geometry();
      c.positive("stiffness.geometry.E", g.E);
      c.positive("stiffness.geometry.width", g.width);
      c.positive("stiffness.geometry.thickness", g.thick);
      c.positive("stiffness.geometry.l", g.l);
      c.positive("stiffness.geometry.e", g.e);
      c.positive("stiffness.geometry.r_t", g.r_t);
      c.require(g.r > g.r_t, "stiffness.geometry.r", g.r,
                "must be larger than r_t (the roller centre lies outside the roller)");
      c.positive("stiffness.geometry.h", g.h);
      c.positive("stiffness.geometry.theta0", g.theta0);
      return;
    }
    case StiffnessMode::kTable:
      for (double K : k.table_data().K) c.non_negative("stiffness.table.points", K);
      for (double x : k.table_data().x) c.finite("stiffness.table.points", x);
      return;
  }
}

// Largest |T_pm| the reference needs in steady state, from the nominal load-side model:
// J·θ̈d + C·θ̇d + m·g·L1·sin θd + T_vs(θd) + T_c, sampled over the run.
double required_torque(const Scenario& s) {
  const ControllerModel m = controller_model(s);
  double peak = 0.0;
  const double dt = std::min(1e-3, s.sim.duration / 1000.0);
  for (double t = 0.0; t <= s.sim.duration; t += dt) {
    const ReferenceSample r = s.reference.sample(t);
    const double T = m.J * r.ddtheta_d + m.C * r.dtheta_d +
                     s.plant.m * s.plant.g * s.plant.L1 * (s.gravity ? std::sin(r.theta_d) : 0.0) +
                     m.stiffness.elastic_torque(t, r.theta_d, 0.0);
    peak = std::max(peak, std::abs(T) + (s.friction.enabled ? s.friction.T_c : 0.0));
  }
  return peak;
}

}  // namespace

void validate(const Scenario& s, const std::string& origin) {
  const Checker c(origin);
  const PlantParams& p = s.plant;
  c.positive("plant.J", p.J);
  c.non_negative("plant.C", p.C);
  c.non_negative("plant.m", p.m);
  c.non_negative("plant.g", p.g);
  c.non_negative("plant.L1", p.L1);
  c.positive("plant.J_pm", p.J_pm);
  c.non_negative("plant.C_pm", p.C_pm);
  c.positive("plant.K_a", p.K_a);
  c.non_negative("plant.C_a", p.C_a);
  if (s.chain.enabled) {
    c.positive("plant.J_sm", p.J_sm);
    c.non_negative("plant.C_sm", p.C_sm);
    c.positive("plant.K_a1", p.K_a1);
    c.non_negative("plant.C_a1", p.C_a1);
    c.positive("plant.J_1", p.J_1);
    c.non_negative("plant.C_1", p.C_1);
    c.finite("stiffness_chain.T_r", s.chain.T_r);
  }
  const FrictionParams& f = s.friction;
  if (f.enabled) {
    c.positive("friction.delta0", f.delta0);
    c.non_negative("friction.delta1", f.delta1);
    c.non_negative("friction.delta2", f.delta2);
    c.positive("friction.T_c", f.T_c);
    c.require(std::isfinite(f.T_s) && f.T_s >= f.T_c, "friction.T_s", f.T_s,
              "must be >= friction.T_c (static friction below Coulomb friction)");
    c.positive("friction.v_s", f.v_s);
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
  for (std::size_t i = 0; i < kStateSize; ++i) c.finite("initial", s.initial[i]);

  const SimSettings& m = s.sim;
  c.require(std::isfinite(m.dt) && m.dt > 0.0 && m.dt <= 1e-2, "sim.dt", m.dt,
            "must be in (0, 0.01] s");
  c.positive("sim.duration", m.duration);
  c.require(std::isfinite(m.output_dt) && m.output_dt >= m.dt, "sim.output_dt", m.output_dt,
            "must be >= sim.dt");
  if (m.integrator == IntegratorType::kRk4) {
    c.require(multiple_of(m.output_dt, m.dt), "sim.output_dt", m.output_dt,
              "must be a whole multiple of sim.dt for the fixed-step integrator");
  } else {
    c.require(std::isfinite(m.rtol) && m.rtol > 0.0 && m.rtol < 1.0, "sim.rtol", m.rtol,
              "must be in (0, 1)");
    c.positive("sim.atol", m.atol);
    c.positive("sim.max_dt", m.max_dt);
  }

  const LoopSettings& l = s.loop;
  c.non_negative("loop.sample_period", l.sample_period);
  if (l.sample_period > 0.0) {
    c.require(l.sample_period >= m.dt &&
                  (m.integrator != IntegratorType::kRk4 || multiple_of(l.sample_period, m.dt)),
              "loop.sample_period", l.sample_period,
              "must be >= sim.dt and, with rk4, a whole multiple of it");
  } else if (s.closed_loop() && m.integrator == IntegratorType::kDopri5) {
    c.require(false, "loop.sample_period", l.sample_period,
              "must be > 0 with the error-controlled integrator (the controller needs a period)");
  }
  c.require(l.encoder_bits >= 0 && l.encoder_bits <= 40, "loop.encoder_bits", l.encoder_bits,
            "must be 0 (ideal) to 40");
  c.non_negative("loop.noise_rad", l.noise_rad);
  c.non_negative("loop.noise_rad_s", l.noise_rad_s);

  if (!s.closed_loop()) return;
  try {
    validate_gains(s.controller);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(detail::scenario_message(origin, "", e.what()));
  }
  const Reference& r = s.reference;
  c.finite("reference.amplitude", r.amplitude);
  c.finite("reference.offset", r.offset);
  c.non_negative("reference.frequency_hz", r.frequency_hz);
  c.finite("reference.phase_rad", r.phase_rad);
  c.finite("reference.t0", r.t0);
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
