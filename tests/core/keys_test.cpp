// The scenario key registry (vsa/core/keys.hpp): every key is read, written, validated and
// documented, because one table drives all four.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "test_util.hpp"
#include "vsa/core/keys.hpp"

namespace vsa {
namespace {

using nlohmann::json;

// A valid scenario in which every key differs from its default (a new key must be added here,
// or EveryKeyIsInTheAllKeysScenario fails).
json all_keys_scenario() {
  return json::parse(R"({
    "name": "every key", "description": "every key away from its default",
    "plant": {"J": 0.02, "C": 0.006, "m": 0.3, "g": 9.8, "L1": 0.2, "J_pm": 6e-5, "C_pm": 0.05,
              "K_a": 14000, "C_a": 0.31, "J_sm": 6e-5, "C_sm": 0.05, "K_a1": 14000, "C_a1": 0.31,
              "J_1": 2e-5, "C_1": 0.02},
    "friction": {"enabled": false, "delta0": 2500, "delta1": 0.5, "delta2": 0.02, "T_c": 0.3,
                 "T_s": 0.4, "v_s": 0.002},
    "gravity": {"enabled": false},
    "stiffness": {"mode": "table", "K0": 120, "amplitude": 10, "frequency_hz": 0.5,
                  "phase_rad": 0.1, "drive": "chain",
                  "geometry": {"E": 2.1e11, "width": 0.021, "thickness": 0.0051, "l": 0.032,
                               "e": 0.011, "r_t": 0.0051, "r": 0.021, "h": 0.011, "theta0": 3.0},
                  "table": {"over": "angle", "points": [[0, 50], [1, 150]]}},
    "stiffness_chain": {"enabled": true, "T_r": 0.1},
    "input": {"type": "chirp", "amplitude_Nm": 20, "offset_Nm": 1, "frequency_hz": 2,
              "phase_rad": 0.1, "t0": 0.01, "f1_hz": 5, "sweep_s": 2,
              "period_s": 0.5, "prbs_order": 9, "bit_s": 2e-3},
    "stiffness_input": {"type": "constant", "amplitude_Nm": 0.5, "offset_Nm": 0.1,
                        "frequency_hz": 2, "phase_rad": 0.1, "t0": 0.01, "f1_hz": 5,
                        "sweep_s": 2, "period_s": 0.25, "prbs_order": 8, "bit_s": 3e-3},
    "disturbance": {"type": "step", "amplitude_Nm": 0.1, "offset_Nm": 0.01, "frequency_hz": 3,
                    "phase_rad": 0.2, "t0": 0.02, "f1_hz": 6, "sweep_s": 3, "period_s": 2,
                    "prbs_order": 12, "bit_s": 4e-3},
    "controller": {"type": "dob_smc", "kp1": 1400, "kp2": 45, "eta1": 0.2, "X": 3.0, "xi": 0.4,
                   "Omega": 0.2, "switching": "tanh", "boundary_layer": 0.02, "Kp": 300,
                   "Kd": 3, "torque_limit_Nm": 1000, "gravity_compensation": false,
                   "model_J_ratio": 1.5},
    "reference": {"type": "step", "amplitude": 0.3, "offset": 0.1, "frequency_hz": 2,
                  "phase_rad": 0.5, "t0": 0.05},
    "loop": {"sample_period": 1e-4, "encoder_bits": 16, "noise_rad": 1e-4, "noise_rad_s": 1e-3,
             "seed": 7, "delay_periods": 2, "velocity_source": "encoder",
             "velocity_cutoff_Hz": 250},
    "sim": {"integrator": "dopri5", "dt": 2e-6, "duration": 0.5, "output_dt": 2e-3,
            "rtol": 1e-8, "atol": 1e-9, "max_dt": 5e-4},
    "initial": {"theta": 0.01, "omega": 0.02, "theta_pm": 0.03, "omega_pm": 0.04, "z": 1e-5,
                "theta_sm": 0.05, "omega_sm": 0.06, "theta_1": 0.07, "omega_1": 0.08}
  })");
}

// The JSON value at a dotted path, or null.
json at_path(const json& j, std::string_view path) {
  const json* cur = &j;
  std::string_view rest = path;
  while (true) {
    const std::size_t dot = rest.find('.');
    const std::string part(rest.substr(0, dot));
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &cur->at(part);
    if (dot == std::string_view::npos) return *cur;
    rest.remove_prefix(dot + 1);
  }
}

bool same_value(const ScenarioKey& k, const Scenario& a, const Scenario& b) {
  if (k.type == KeyType::kString) return a.*(k.text) == b.*(k.text);
  if (k.type == KeyType::kPoints) {
    return a.stiffness.table_data().x == b.stiffness.table_data().x &&
           a.stiffness.table_data().K == b.stiffness.table_data().K;
  }
  return k.get(a) == k.get(b);
}

TEST(Keys, EveryKeyIsListedOnceWithADocAndASaneRange) {
  std::set<std::string_view> seen;
  const Scenario defaults;
  for (const ScenarioKey& k : scenario_keys()) {
    EXPECT_TRUE(seen.insert(k.path).second) << k.path << " is listed twice";
    EXPECT_FALSE(k.doc.empty()) << k.path;
    ASSERT_NE(k.in_use, nullptr) << k.path;
    if (k.type == KeyType::kString) {
      EXPECT_NE(k.text, nullptr) << k.path;
      continue;
    }
    if (k.type == KeyType::kPoints) continue;
    ASSERT_NE(k.get, nullptr) << k.path;
    ASSERT_NE(k.set, nullptr) << k.path;
    if (k.type == KeyType::kChoice) {
      EXPECT_FALSE(k.choices.empty()) << k.path;
    }
    if (k.type != KeyType::kNumber && k.type != KeyType::kInteger) continue;
    EXPECT_LT(k.range.lo, k.range.hi) << k.path;
    const double v = k.get(defaults);
    EXPECT_TRUE(k.range.lo_open ? v > k.range.lo : v >= k.range.lo) << k.path << " default " << v;
    EXPECT_LE(v, k.range.hi) << k.path << " default " << v;
    if (k.has_slider()) {
      EXPECT_GE(k.slider.lo, k.range.lo) << k.path;
      EXPECT_LE(k.slider.hi, k.range.hi) << k.path;
      if (k.slider.log) {
        EXPECT_GT(k.slider.lo, 0.0) << k.path;
      }
    }
  }
}

TEST(Keys, EveryKeyIsInTheAllKeysScenario) {
  const json j = all_keys_scenario();
  for (const ScenarioKey& k : scenario_keys()) {
    EXPECT_FALSE(at_path(j, k.path).is_null()) << k.path << " is missing from the test scenario";
  }
}

TEST(Keys, EveryKeyIsReadFromJson) {
  const Scenario defaults;
  const Scenario s = parse_scenario(all_keys_scenario(), "all.json");
  for (const ScenarioKey& k : scenario_keys()) {
    EXPECT_FALSE(same_value(k, s, defaults)) << k.path << " kept its default: it was not read";
  }
}

TEST(Keys, AScenarioWrittenAndReadBackIsEqualForEveryKey) {
  const Scenario s = parse_scenario(all_keys_scenario(), "all.json");
  const json written = to_json(s);
  const Scenario back = parse_scenario(written, "session.json");
  for (const ScenarioKey& k : scenario_keys()) {
    EXPECT_FALSE(at_path(written, k.path).is_null()) << k.path << " was not written";
    EXPECT_TRUE(same_value(k, s, back))
        << k.path << " changed on the way: " << at_path(written, k.path).dump();
  }
  EXPECT_EQ(to_json(back), written);
}

// Scenarios in which, between them, every key is in use.
std::vector<Scenario> activations() {
  Scenario a;
  a.chain.enabled = true;
  a.controller.type = ControllerType::kDobSmc;
  a.controller.switching = SwitchingFunction::kSat;
  a.stiffness = StiffnessProfile::sine(100.0, 10.0, 1.0, 0.0);
  for (Signal* sig : {&a.input, &a.stiffness_input, &a.disturbance}) {
    sig->type = Signal::Type::kChirp;
    sig->amplitude = 0.1;
  }
  a.sim.integrator = IntegratorType::kDopri5;
  a.loop.sample_period = 1e-4;
  Scenario pd = a;
  pd.controller.type = ControllerType::kPd;
  pd.loop.velocity_source = VelocitySource::kEncoder;
  Scenario mechanism = a;
  mechanism.stiffness =
      StiffnessProfile::mechanism(MechanismGeometry{}, StiffnessDrive::kLoadAngle);
  Scenario table = a;
  table.stiffness =
      StiffnessProfile::table({true, {0.0, 1.0}, {50.0, 150.0}, {}}, StiffnessDrive::kLoadAngle);
  Scenario multisine = a, prbs = a;  // the excitations' own keys (issue 14)
  for (Signal Scenario::*sig :
       {&Scenario::input, &Scenario::stiffness_input, &Scenario::disturbance}) {
    (multisine.*sig).type = Signal::Type::kMultisine;
    (prbs.*sig).type = Signal::Type::kPrbs;
  }
  return {a, pd, mechanism, table, multisine, prbs};
}

TEST(Keys, EveryRangeIsCheckedWhileItsKeyIsInUse) {
  const std::vector<Scenario> cases = activations();
  for (const Scenario& s : cases) ASSERT_NO_THROW(validate(s, "case")) << to_json(s).dump();
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.type != KeyType::kNumber && k.type != KeyType::kInteger && k.type != KeyType::kPoints) {
      continue;
    }
    const Scenario* use = nullptr;
    for (const Scenario& s : cases) {
      if (k.in_use(s)) use = &s;
    }
    ASSERT_NE(use, nullptr) << k.path << " is in use in none of the test scenarios";
    Scenario bad = *use;
    if (k.type == KeyType::kPoints) {
      StiffnessSettings t = bad.stiffness.settings();
      t.table.K[0] = -1.0;
      bad.stiffness = StiffnessProfile::from_settings(t);
    } else {
      k.set(bad, k.type == KeyType::kInteger ? k.range.hi + 1.0 : std::nan(""));
    }
    std::string message;
    try {
      validate(bad, "bad.json");
    } catch (const ScenarioError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find("key '" + std::string(k.path) + "'"), std::string::npos)
        << k.path << ": " << message;
  }
}

TEST(Keys, EveryListedKeyWithItsDefaultIsAccepted) {
  json j = json::object();
  for (const json& k : keys_json()) {
    json* cur = &j;
    std::string_view rest = k.at("key").get_ref<const std::string&>();
    for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      cur = &(*cur)[std::string(rest.substr(0, dot))];
      rest.remove_prefix(dot + 1);
    }
    (*cur)[std::string(rest)] = k.at("default");
  }
  const Scenario s = parse_scenario(j, "defaults.json");
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.type != KeyType::kString) {
      EXPECT_TRUE(same_value(k, s, Scenario{})) << k.path;
    }
  }
}

TEST(Keys, TheDocsKeyTableIsTheRegistry) {
  std::ifstream in(resource_dir() / ".." / "docs" / "scenarios.md");
  ASSERT_TRUE(in) << "docs/scenarios.md not found";
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_NE(docs.str().find(keys_markdown()), std::string::npos)
      << "docs/scenarios.md's key table differs from the registry; regenerate it with "
         "`vsa-sim keys --markdown`:\n"
      << keys_markdown();
}

}  // namespace
}  // namespace vsa
