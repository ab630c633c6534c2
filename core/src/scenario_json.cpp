// Scenario <-> JSON in the public vocabulary of docs/scenarios.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

using detail::JsonReader;
using nlohmann::json;

namespace {

Signal read_signal(JsonReader r, Signal s, const char* unit) {
  s.type = r.choice<Signal::Type>("type", s.type,
                                  {{"none", Signal::Type::kNone},
                                   {"constant", Signal::Type::kConstant},
                                   {"step", Signal::Type::kStep},
                                   {"sine", Signal::Type::kSine},
                                   {"chirp", Signal::Type::kChirp}});
  const std::string amp = std::string("amplitude") + unit, off = std::string("offset") + unit;
  s.amplitude = r.number(amp.c_str(), s.amplitude);
  s.offset = r.number(off.c_str(), s.offset);
  s.frequency_hz = r.number("frequency_hz", s.frequency_hz);
  s.phase_rad = r.number("phase_rad", s.phase_rad);
  s.t0 = r.number("t0", s.t0);
  s.f1_hz = r.number("f1_hz", s.f1_hz);
  s.sweep_s = r.number("sweep_s", s.sweep_s);
  r.finish();
  return s;
}

json signal_json(const Signal& s, const char* unit) {
  static constexpr const char* kTypes[] = {"none", "constant", "step", "sine", "chirp"};
  return {{"type", kTypes[static_cast<int>(s.type)]},
          {std::string("amplitude") + unit, s.amplitude},
          {std::string("offset") + unit, s.offset},
          {"frequency_hz", s.frequency_hz},
          {"phase_rad", s.phase_rad},
          {"t0", s.t0},
          {"f1_hz", s.f1_hz},
          {"sweep_s", s.sweep_s}};
}

StiffnessProfile read_stiffness(JsonReader r, const StiffnessProfile& current) {
  const StiffnessMode mode = r.choice<StiffnessMode>("mode", current.mode(),
                                                     {{"constant", StiffnessMode::kConstant},
                                                      {"sine", StiffnessMode::kSine},
                                                      {"mechanism", StiffnessMode::kMechanism},
                                                      {"table", StiffnessMode::kTable}});
  const double K0 = r.number("K0", current.K0());
  const double amplitude = r.number("amplitude", current.amplitude());
  const double frequency = r.number("frequency_hz", current.frequency_hz());
  const double phase = r.number("phase_rad", current.phase_rad());
  const StiffnessDrive drive = r.choice<StiffnessDrive>(
      "drive", current.drive(),
      {{"load", StiffnessDrive::kLoadAngle}, {"chain", StiffnessDrive::kChainAngle}});
  MechanismGeometry g = current.geometry();
  {
    JsonReader gr = r.object("geometry");
    g.E = gr.number("E", g.E);
    g.width = gr.number("width", g.width);
    g.thick = gr.number("thickness", g.thick);
    g.l = gr.number("l", g.l);
    g.e = gr.number("e", g.e);
    g.r_t = gr.number("r_t", g.r_t);
    g.r = gr.number("r", g.r);
    g.h = gr.number("h", g.h);
    g.theta0 = gr.number("theta0", g.theta0);
    gr.finish();
  }
  StiffnessTable table = current.table_data();
  if (r.has("table")) {
    JsonReader tr = r.object("table");
    const std::string over = tr.choice<std::string>("over", table.over_time ? "time" : "angle",
                                                    {{"time", "time"}, {"angle", "angle"}});
    table.over_time = over == "time";
    table.x.clear();
    table.K.clear();
    const json& points = tr.raw("points");
    if (!points.is_array()) tr.fail("points", "expected an array of [x, K] pairs");
    for (const json& p : points) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
        tr.fail("points", "every point must be a pair of numbers [x, K]");
      }
      table.x.push_back(p[0].get<double>());
      table.K.push_back(p[1].get<double>());
    }
    tr.finish();
  }
  r.finish();
  switch (mode) {
    case StiffnessMode::kConstant:
      return StiffnessProfile::constant(K0);
    case StiffnessMode::kSine:
      return StiffnessProfile::sine(K0, amplitude, frequency, phase);
    case StiffnessMode::kMechanism:
      return StiffnessProfile::mechanism(g, drive);
    case StiffnessMode::kTable:
      try {
        return StiffnessProfile::table(table, drive);
      } catch (const std::invalid_argument& e) {
        r.fail("table", e.what());
      }
  }
  return current;
}

json stiffness_json(const StiffnessProfile& p) {
  static constexpr const char* kModes[] = {"constant", "sine", "mechanism", "table"};
  const MechanismGeometry& g = p.geometry();
  json j = {{"mode", kModes[static_cast<int>(p.mode())]},
            {"K0", p.K0()},
            {"amplitude", p.amplitude()},
            {"frequency_hz", p.frequency_hz()},
            {"phase_rad", p.phase_rad()},
            {"drive", p.drive() == StiffnessDrive::kLoadAngle ? "load" : "chain"},
            {"geometry",
             {{"E", g.E},
              {"width", g.width},
              {"thickness", g.thick},
              {"l", g.l},
              {"e", g.e},
              {"r_t", g.r_t},
              {"r", g.r},
              {"h", g.h},
              {"theta0", g.theta0}}}};
  const StiffnessTable& t = p.table_data();
  if (!t.x.empty()) {
    json points = json::array();
    for (std::size_t i = 0; i < t.x.size(); ++i) points.push_back({t.x[i], t.K[i]});
    j["table"] = {{"over", t.over_time ? "time" : "angle"}, {"points", points}};
  }
  return j;
}

void read_controller(JsonReader r, Scenario& s) {
  ControllerGains& g = s.controller;
  g.type = r.choice<ControllerType>("type", g.type,
                                    {{"none", ControllerType::kNone},
                                     {"pd", ControllerType::kPd},
                                     {"smc", ControllerType::kSmc},
                                     {"dob_smc", ControllerType::kDobSmc}});
  g.kp1 = r.number("kp1", g.kp1);
  g.kp2 = r.number("kp2", g.kp2);
  g.eta1 = r.number("eta1", g.eta1);
  g.X = r.number("X", g.X);
  g.xi = r.number("xi", g.xi);
  g.Omega = r.number("Omega", g.Omega);
  g.switching = r.choice<SwitchingFunction>("switching", g.switching,
                                            {{"sign", SwitchingFunction::kSign},
                                             {"sat", SwitchingFunction::kSat},
                                             {"tanh", SwitchingFunction::kTanh}});
  g.boundary_layer = r.number("boundary_layer", g.boundary_layer);
  g.Kp = r.number("Kp", g.Kp);
  g.Kd = r.number("Kd", g.Kd);
  g.torque_limit_Nm = r.number("torque_limit_Nm", g.torque_limit_Nm);
  s.gravity_compensation = r.boolean("gravity_compensation", s.gravity_compensation);
  r.finish();
}

json controller_json(const Scenario& s) {
  static constexpr const char* kSwitch[] = {"sign", "sat", "tanh"};
  const ControllerGains& g = s.controller;
  return {{"type", to_string(g.type)},
          {"kp1", g.kp1},
          {"kp2", g.kp2},
          {"eta1", g.eta1},
          {"X", g.X},
          {"xi", g.xi},
          {"Omega", g.Omega},
          {"switching", kSwitch[static_cast<int>(g.switching)]},
          {"boundary_layer", g.boundary_layer},
          {"Kp", g.Kp},
          {"Kd", g.Kd},
          {"torque_limit_Nm", g.torque_limit_Nm},
          {"gravity_compensation", s.gravity_compensation}};
}

Reference read_reference(JsonReader r, Reference ref) {
  ref.type = r.choice<Reference::Type>("type", ref.type,
                                       {{"none", Reference::Type::kNone},
                                        {"constant", Reference::Type::kConstant},
                                        {"step", Reference::Type::kStep},
                                        {"sine", Reference::Type::kSine}});
  ref.amplitude = r.number("amplitude", ref.amplitude);
  ref.offset = r.number("offset", ref.offset);
  ref.frequency_hz = r.number("frequency_hz", ref.frequency_hz);
  ref.phase_rad = r.number("phase_rad", ref.phase_rad);
  ref.t0 = r.number("t0", ref.t0);
  r.finish();
  return ref;
}

// The names of the state entries under "initial".
constexpr std::pair<const char*, StateIndex> kInitialKeys[] = {
    {"theta", kTheta},   {"omega", kOmega},      {"theta_pm", kThetaPm}, {"omega_pm", kOmegaPm},
    {"z", kZ},           {"theta_sm", kThetaSm}, {"omega_sm", kOmegaSm}, {"theta_1", kTheta1},
    {"omega_1", kOmega1}};

}  // namespace

namespace {

// Sets the dotted `key` ("plant.J") of `j` to `value`, creating objects on the way. Every part
// must be non-empty, and every object on the way an object (or absent).
void apply_override(json& j, const std::string& key, json value, const std::string& origin) {
  const auto fail = [&](const std::string& what) {
    throw ScenarioError(detail::scenario_message(origin, key, "cannot override: " + what));
  };
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty())
      fail("a dotted key has an empty part (a leading, trailing or double dot)");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  json* cur = &j;
  std::string path;
  for (const std::string& part : parts) {
    if (cur->is_null()) *cur = json::object();
    if (!cur->is_object()) {
      fail((path.empty() ? std::string("the scenario") : "'" + path + "'") + " is " +
           cur->type_name() + ", not an object");
    }
    cur = &(*cur)[part];
    path += (path.empty() ? "" : ".") + part;
  }
  *cur = std::move(value);
}

}  // namespace

Scenario parse_scenario(const json& input, const std::string& origin,
                        const std::vector<std::string>& overrides) {
  detail::check_json_depth(input, origin);  // before the copy, which recurses once per level
  json j = input;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ScenarioError(detail::scenario_message(
          origin, "", "override '" + o + "' is not of the form key=value"));
    }
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    json value;
    if (!detail::parse_json_value(text, origin + " (--set " + key + ")", value)) {
      value = text;  // a bare word is a string
      try {
        (void)value.dump();  // what is not UTF-8 could not be written back (summary, session)
      } catch (const json::type_error&) {
        throw ScenarioError(detail::scenario_message(origin, key, "the value is not valid UTF-8"));
      }
    }
    apply_override(j, key, std::move(value), origin);
  }

  Scenario s;
  JsonReader r(j, "", origin);
  s.name = r.string("name", origin);
  (void)r.string("description", "");
  {
    JsonReader p = r.object("plant");
    PlantParams& q = s.plant;
    for (auto [key, field] : {std::pair{"J", &PlantParams::J},
                              {"C", &PlantParams::C},
                              {"m", &PlantParams::m},
                              {"g", &PlantParams::g},
                              {"L1", &PlantParams::L1},
                              {"J_pm", &PlantParams::J_pm},
                              {"C_pm", &PlantParams::C_pm},
                              {"K_a", &PlantParams::K_a},
                              {"C_a", &PlantParams::C_a},
                              {"J_sm", &PlantParams::J_sm},
                              {"C_sm", &PlantParams::C_sm},
                              {"K_a1", &PlantParams::K_a1},
                              {"C_a1", &PlantParams::C_a1},
                              {"J_1", &PlantParams::J_1},
                              {"C_1", &PlantParams::C_1}}) {
      q.*field = p.number(key, q.*field);
    }
    p.finish();
  }
  {
    JsonReader f = r.object("friction");
    FrictionParams& q = s.friction;
    q.enabled = f.boolean("enabled", q.enabled);
    for (auto [key, field] : {std::pair{"delta0", &FrictionParams::delta0},
                              {"delta1", &FrictionParams::delta1},
                              {"delta2", &FrictionParams::delta2},
                              {"T_c", &FrictionParams::T_c},
                              {"T_s", &FrictionParams::T_s},
                              {"v_s", &FrictionParams::v_s}}) {
      q.*field = f.number(key, q.*field);
    }
    f.finish();
  }
  {
    JsonReader g = r.object("gravity");
    s.gravity = g.boolean("enabled", s.gravity);
    g.finish();
  }
  s.stiffness = read_stiffness(r.object("stiffness"), s.stiffness);
  {
    JsonReader c = r.object("stiffness_chain");
    s.chain.enabled = c.boolean("enabled", s.chain.enabled);
    s.chain.T_r = c.number("T_r", s.chain.T_r);
    c.finish();
  }
  s.input = read_signal(r.object("input"), s.input, "_Nm");
  s.stiffness_input = read_signal(r.object("stiffness_input"), s.stiffness_input, "_Nm");
  s.disturbance = read_signal(r.object("disturbance"), s.disturbance, "_Nm");
  read_controller(r.object("controller"), s);
  s.reference = read_reference(r.object("reference"), s.reference);
  {
    JsonReader l = r.object("loop");
    s.loop.sample_period = l.number("sample_period", s.loop.sample_period);
    s.loop.encoder_bits = l.integer("encoder_bits", s.loop.encoder_bits);
    s.loop.noise_rad = l.number("noise_rad", s.loop.noise_rad);
    s.loop.noise_rad_s = l.number("noise_rad_s", s.loop.noise_rad_s);
    const int seed = l.integer("seed", static_cast<int>(s.loop.seed));
    if (seed < 0) l.fail("seed", "must be >= 0");
    s.loop.seed = static_cast<unsigned>(seed);
    l.finish();
  }
  {
    JsonReader m = r.object("sim");
    SimSettings& q = s.sim;
    q.integrator = m.choice<IntegratorType>(
        "integrator", q.integrator,
        {{"rk4", IntegratorType::kRk4}, {"dopri5", IntegratorType::kDopri5}});
    q.dt = m.number("dt", q.dt);
    q.duration = m.number("duration", q.duration);
    q.output_dt = m.number("output_dt", q.output_dt);
    q.rtol = m.number("rtol", q.rtol);
    q.atol = m.number("atol", q.atol);
    q.max_dt = m.number("max_dt", q.max_dt);
    m.finish();
  }
  {
    JsonReader i = r.object("initial");
    for (auto [key, index] : kInitialKeys) s.initial[index] = i.number(key, s.initial[index]);
    i.finish();
  }
  r.finish();
  validate(s, origin);
  return s;
}

json to_json(const Scenario& s) {
  const PlantParams& p = s.plant;
  const FrictionParams& f = s.friction;
  json initial = json::object();
  for (auto [key, index] : kInitialKeys) initial[key] = s.initial[index];
  static constexpr const char* kRefTypes[] = {"none", "constant", "step", "sine"};
  return {{"name", s.name},
          {"plant",
           {{"J", p.J},
            {"C", p.C},
            {"m", p.m},
            {"g", p.g},
            {"L1", p.L1},
            {"J_pm", p.J_pm},
            {"C_pm", p.C_pm},
            {"K_a", p.K_a},
            {"C_a", p.C_a},
            {"J_sm", p.J_sm},
            {"C_sm", p.C_sm},
            {"K_a1", p.K_a1},
            {"C_a1", p.C_a1},
            {"J_1", p.J_1},
            {"C_1", p.C_1}}},
          {"friction",
           {{"enabled", f.enabled},
            {"delta0", f.delta0},
            {"delta1", f.delta1},
            {"delta2", f.delta2},
            {"T_c", f.T_c},
            {"T_s", f.T_s},
            {"v_s", f.v_s}}},
          {"gravity", {{"enabled", s.gravity}}},
          {"stiffness", stiffness_json(s.stiffness)},
          {"stiffness_chain", {{"enabled", s.chain.enabled}, {"T_r", s.chain.T_r}}},
          {"input", signal_json(s.input, "_Nm")},
          {"stiffness_input", signal_json(s.stiffness_input, "_Nm")},
          {"disturbance", signal_json(s.disturbance, "_Nm")},
          {"controller", controller_json(s)},
          {"reference",
           {{"type", kRefTypes[static_cast<int>(s.reference.type)]},
            {"amplitude", s.reference.amplitude},
            {"offset", s.reference.offset},
            {"frequency_hz", s.reference.frequency_hz},
            {"phase_rad", s.reference.phase_rad},
            {"t0", s.reference.t0}}},
          {"loop",
           {{"sample_period", s.loop.sample_period},
            {"encoder_bits", s.loop.encoder_bits},
            {"noise_rad", s.loop.noise_rad},
            {"noise_rad_s", s.loop.noise_rad_s},
            {"seed", s.loop.seed}}},
          {"sim",
           {{"integrator", s.sim.integrator == IntegratorType::kRk4 ? "rk4" : "dopri5"},
            {"dt", s.sim.dt},
            {"duration", s.sim.duration},
            {"output_dt", s.sim.output_dt},
            {"rtol", s.sim.rtol},
            {"atol", s.sim.atol},
            {"max_dt", s.sim.max_dt}}},
          {"initial", initial}};
}

}  // namespace vsa
