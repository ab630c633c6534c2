// Issue 9 ("hostile input"): scenario and study text that used to crash, hang, leak library
// messages or be accepted silently is refused with a message naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../scratch.hpp"
#include "test_util.hpp"
#include "vsa/core/lmi.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

using nlohmann::json;

// The message of the ScenarioError that parsing the study text throws ("" when it parses).
std::string text_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_study_text(text, "bad.json", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

using test::error_of;

bool has(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

// --- item 8: nesting depth ---------------------------------------------------------------------

TEST(HostileInput, DeepNestingIsRefusedBeforeAnythingRecurses) {
  // 300 000 levels used to overflow the stack (the scenario reader copies the JSON recursively).
  const std::size_t levels = 300000;
  const std::string deep =
      "{\"plant\": " + std::string(levels, '[') + std::string(levels, ']') + "}";
  const std::string msg = text_error(deep);
  EXPECT_TRUE(has(msg, "bad.json: key 'plant[0]")) << msg.substr(0, 300);
  EXPECT_TRUE(has(msg, "nested deeper than 64 levels")) << msg.substr(0, 300);

  // The same through a file, and through a --set value.
  const auto path = vsa::test::unique_temp("vsa_deep", ".json");
  { std::ofstream(path) << deep; }
  try {
    load_study(path);
    ADD_FAILURE() << "a deeply nested file loaded";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(has(e.what(), "nested deeper than 64 levels")) << e.what();
  }
  std::filesystem::remove(path);
  const std::string set_msg =
      text_error("{}", {"plant.J=" + std::string(levels, '[') + std::string(levels, ']')});
  EXPECT_TRUE(has(set_msg, "nested deeper than 64 levels")) << set_msg.substr(0, 300);
}

TEST(HostileInput, DeepJsonBuiltElsewhereIsRefusedToo) {
  // A session file or a bench log's sidecar is parsed by other code and handed over as JSON.
  json deep = json::array();
  for (int i = 0; i < 300000; ++i) deep = json::array({std::move(deep)});
  json j = json::object();
  j["plant"] = std::move(deep);
  try {
    parse_scenario(j, "session.json");
    ADD_FAILURE() << "a deeply nested scenario parsed";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(has(e.what(), "session.json: objects and arrays are nested deeper than 64"))
        << e.what();
  }
  json study = {{"base", json::object()}, {"variants", json::array({{{"set", json::object()}}})}};
  study["variants"][0]["set"]["plant.J"] = std::move(j["plant"]);
  try {
    parse_study(study, "study.json");
    ADD_FAILURE() << "a deeply nested study parsed";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(has(e.what(), "study.json: objects and arrays are nested deeper than 64"))
        << e.what();
  }
}

TEST(HostileInput, NestingUpToTheLimitIsReadAsUsual) {
  // 64 levels in all (the top object is level 1) parse, and fail only as an unknown key.
  const std::string ok = "{\"x\": " + std::string(63, '[') + std::string(63, ']') + "}";
  EXPECT_TRUE(has(text_error(ok), "key 'x': unknown key")) << text_error(ok);
  const std::string deeper = "{\"x\": " + std::string(64, '[') + std::string(64, ']') + "}";
  EXPECT_TRUE(has(text_error(deeper), "nested deeper than 64 levels")) << text_error(deeper);
}

TEST(HostileInput, NumbersBeyondADoubleAreInvalidJsonNotALibraryException) {
  // nlohmann throws out_of_range.406 for 1e316 (found by the scenario fuzzer).
  const std::string msg = text_error(R"({"plant": {"J": 1e316}})");
  EXPECT_TRUE(has(msg, "bad.json: not valid JSON (a number beyond the range of a double)")) << msg;
  EXPECT_TRUE(
      has(error_of(json::object(), {"plant.J=-1e316"}), "key 'plant.J': expected a number"));
}

// --- item 12: plausible physical ranges --------------------------------------------------------

TEST(HostileInput, HugeFiniteValuesAreRefusedWithKeyValueAndRange) {
  const std::string J = error_of({{"plant", {{"J", 1e308}}}});
  EXPECT_TRUE(has(J, "key 'plant.J': must be <= 100; the range is (0, 100] kg·m² (got 1e+308)"))
      << J;
  EXPECT_TRUE(has(error_of({{"stiffness", {{"K0", 1e308}}}}), "key 'stiffness.K0'"));
  EXPECT_TRUE(
      has(error_of({{"controller", {{"type", "smc"}, {"kp1", 1e308}}}}), "key 'controller.kp1'"));
  EXPECT_TRUE(has(error_of({{"input", {{"amplitude_Nm", 1e308}}}}), "key 'input.amplitude_Nm'"));
  EXPECT_TRUE(
      has(error_of({{"disturbance", {{"offset_Nm", -1e308}}}}), "key 'disturbance.offset_Nm'"));
  EXPECT_TRUE(has(
      error_of({{"stiffness", {{"mode", "table"}, {"table", {{"points", {{0, 1}, {1, 1e308}}}}}}}}),
      "key 'stiffness.table.points': must be <= 1e+06"));
  const std::string f =
      error_of({{"controller", {{"type", "dob_smc"}}}, {"reference", {{"frequency_hz", 1e12}}}});
  EXPECT_TRUE(has(f,
                  "key 'reference.frequency_hz': must be <= 100; the range is [0, 100] Hz "
                  "(got 1e+12)"))
      << f;
  const std::string geo = error_of(
      {{"stiffness",
        {{"mode", "mechanism"}, {"geometry", {{"E", 1e13}, {"width", 1}, {"thickness", 0.05}}}}}});
  EXPECT_TRUE(has(geo, "key 'stiffness.geometry': the geometry's peak stiffness")) << geo;
  // A range's ends are accepted.
  EXPECT_EQ(error_of({{"plant", {{"J", 100}}}}), "");
  EXPECT_EQ(error_of({{"plant", {{"m", 0}}}}), "");
}

TEST(HostileInput, CodeBuiltScenariosMeetTheSameRanges) {
  Scenario s;
  s.initial[kOmega] = 1e300;
  try {
    validate(s, "gui");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(has(e.what(), "key 'initial.omega': must be <= 1000")) << e.what();
  }
}

// --- item 11: bounded work ---------------------------------------------------------------------

TEST(HostileInput, WorkBeyondTheLimitsIsRefusedBeforeRunning) {
  const std::string dt = error_of({{"sim", {{"dt", 1e-20}, {"output_dt", 1e-3}}}});
  EXPECT_TRUE(has(dt,
                  "key 'sim.dt': sim.dt = 1e-20 s over sim.duration = 4 s is 4e+20 steps; "
                  "the limit is 1e+10"))
      << dt;
  const std::string max_dt = error_of({{"sim", {{"integrator", "dopri5"}, {"max_dt", 1e-300}}}});
  EXPECT_TRUE(has(max_dt,
                  "key 'sim.max_dt': sim.max_dt = 1e-300 s over sim.duration = 4 s is "
                  "4e+300 steps at least; the limit is 1e+10"))
      << max_dt;
  const std::string duration = error_of({{"sim", {{"duration", 1e9}}}});
  EXPECT_TRUE(has(duration, "key 'sim.duration': must be <= 1e+05")) << duration;
  // Within the duration range, but 2e7 rows of output.
  const std::string rows =
      error_of({{"sim", {{"dt", 1e-5}, {"duration", 2e4}, {"output_dt", 1e-3}}}});
  EXPECT_TRUE(has(rows,
                  "key 'sim.output_dt': sim.output_dt = 0.001 s over sim.duration = "
                  "20000 s is 2e+07 output samples; the limit is 1e+07"))
      << rows;
  // dopri5 in closed loop: one step per controller period at least.
  const std::string period =
      error_of({{"controller", {{"type", "pd"}}},
                {"loop", {{"sample_period", 1e-9}}},
                {"sim", {{"integrator", "dopri5"}, {"dt", 1e-9}, {"duration", 100}}}});
  EXPECT_TRUE(has(period,
                  "key 'loop.sample_period': loop.sample_period = 1e-09 s over "
                  "sim.duration = 100 s is 1e+11 controller periods"))
      << period;
  // At the limit: 1e10 steps and 1e7 samples are allowed.
  EXPECT_EQ(error_of({{"sim", {{"dt", 1e-5}, {"duration", 1e5}, {"output_dt", 1e-2}}}}), "");
}

// --- item 13: small leaks and silent acceptance ------------------------------------------------

TEST(HostileInput, ATableWithoutPointsNamesTheKey) {
  const std::string msg =
      error_of({{"stiffness", {{"mode", "table"}, {"table", {{"over", "time"}}}}}});
  EXPECT_TRUE(has(msg, "key 'stiffness.table.points': is required")) << msg;
  EXPECT_FALSE(has(msg, "json.exception")) << msg;
  const std::string y = text_error(R"({"base": {}, "plots": [{"title": "no columns"}]})");
  EXPECT_TRUE(has(y, "key 'plots[0].y': is required")) << y;
}

TEST(HostileInput, MalformedOverrideKeysNameTheKeyNotAJsonPointer) {
  for (const std::string key : {".plant.J", "plant..J", "plant.J.", "."}) {
    const std::string msg = error_of(json::object(), {key + "=1"});
    EXPECT_TRUE(has(msg, "key '" + key + "': cannot override: a dotted key has an empty part"))
        << msg;
    EXPECT_FALSE(has(msg, "json.exception") || has(msg, "pointer")) << msg;
  }
  const std::string through = error_of({{"plant", {{"J", 0.1}}}}, {"plant.J.x=1"});
  EXPECT_TRUE(has(through, "key 'plant.J.x': cannot override: 'plant.J' is number, not an object"))
      << through;
  EXPECT_FALSE(has(through, "json.exception")) << through;
  // A bare word that is not UTF-8 could not be written back to JSON (summary, session).
  EXPECT_TRUE(
      has(error_of(json::object(), {"name=\xff\xfe"}), "key 'name': the value is not valid UTF-8"));
  EXPECT_EQ(error_of(json::object(), {"name=caf\xc3\xa9"}), "");
  // Pointer syntax in a name is just a (wrong) name.
  EXPECT_TRUE(has(error_of(json::object(), {"plant/J=1"}), "key 'plant/J': unknown key"));
  EXPECT_TRUE(has(error_of(json::object(), {"plant.~0=1"}), "key 'plant.~0': unknown key"));
}

TEST(HostileInput, IntegersBeyondIntAreRefusedNotWrapped) {
  const std::string bits = error_of({{"loop", {{"encoder_bits", 4294967336LL}}}});
  EXPECT_TRUE(has(bits, "key 'loop.encoder_bits': must be an integer in [0, 40] (got 4294967336)"))
      << bits;
  EXPECT_TRUE(has(error_of({{"loop", {{"seed", -4294967296LL}}}}), "key 'loop.seed'"));
  EXPECT_TRUE(has(text_error(R"({"loop": {"encoder_bits": 18446744073709551615}})"),
                  "key 'loop.encoder_bits': must be an integer in [0, 40]"));
  EXPECT_EQ(error_of({{"loop", {{"encoder_bits", 40}}}}), "");
}

TEST(HostileInput, DuplicateKeysAreRefusedWithTheirPath) {
  EXPECT_TRUE(has(text_error(R"({"plant": {"J": 0.1, "J": 0.2}})"),
                  "bad.json: key 'plant.J': duplicate key"))
      << text_error(R"({"plant": {"J": 0.1, "J": 0.2}})");
  EXPECT_TRUE(has(text_error(R"({"plant": {}, "plant": {}})"), "key 'plant': duplicate key"));
  const std::string in_array = text_error(
      R"({"base": {}, "variants": [{"label": "a"}, {"label": "b", "set": {}, "set": {}}]})");
  EXPECT_TRUE(has(in_array, "key 'variants[1].set': duplicate key")) << in_array;
  // The same name in different objects is fine.
  EXPECT_EQ(text_error(R"({"input": {"t0": 0}, "disturbance": {"t0": 0}})"), "");
}

TEST(HostileInput, UnknownPlotColumnsAreRefusedListingTheValidOnes) {
  const std::string msg = text_error(R"({"base": {}, "plots": [{"y": ["theta", "thetta"]}]})");
  EXPECT_TRUE(has(msg, "key 'plots[0].y': unknown column 'thetta' (valid: t, theta, omega,"))
      << msg;
  EXPECT_TRUE(has(msg, "T_a_star, theta1)")) << msg;
  EXPECT_TRUE(has(text_error(R"({"base": {}, "plots": [{"y": ["theta"], "x": "time"}]})"),
                  "key 'plots[0].x': unknown column 'time'"));
  EXPECT_EQ(text_error(R"({"base": {}, "plots": [{"y": ["theta", "e1", "theta1"], "x": "T_vs"}]})"),
            "");
}

// The bounds in the message, read back as numbers.
std::pair<double, double> printed_bounds(const std::string& msg) {
  const auto needs = msg.find("needs ");
  const auto le = msg.find(" <= X <= ", needs);
  if (needs == std::string::npos || le == std::string::npos) return {NAN, NAN};
  const std::string lo = msg.substr(needs + 6, le - needs - 6);
  const std::string hi = msg.substr(le + 9);
  return {std::stod(lo), std::stod(hi)};
}

TEST(HostileInput, LmiBoundsArePrintedSoThatThePrintedValuesAreAccepted) {
  const auto dob = [](double X) {
    return json{{"controller", {{"type", "dob_smc"}, {"X", X}, {"xi", 0.5}, {"Omega", 0.1}}}};
  };
  const std::string msg = error_of(dob(4.0));
  EXPECT_TRUE(has(msg, "key 'controller.X': controller.X = 4 is LMI-infeasible")) << msg;
  const auto [lo, hi] = printed_bounds(msg);
  ASSERT_TRUE(std::isfinite(lo) && std::isfinite(hi)) << msg;
  const LmiRange r = lmi_feasible_range(0.5, 0.1);
  EXPECT_EQ(lo, r.lo);  // the printed text reads back as the bound itself
  EXPECT_EQ(hi, r.hi);
  // "needs lo <= X <= hi": both printed bounds are accepted, the next doubles outside are not.
  EXPECT_EQ(error_of(dob(lo)), "");
  EXPECT_EQ(error_of(dob(hi)), "");
  EXPECT_TRUE(has(error_of(dob(std::nextafter(lo, 0.0))), "LMI-infeasible"));
  EXPECT_TRUE(has(error_of(dob(std::nextafter(hi, 10.0))), "LMI-infeasible"));
  // The same through the text a user would type, via --set.
  const std::string lo_text =
      msg.substr(msg.find("needs ") + 6, msg.find(" <= X") - msg.find("needs ") - 6);
  EXPECT_EQ(error_of(dob(3.9), {"controller.X=" + lo_text}), "") << lo_text;
}

TEST(HostileInput, EveryShippedStudyIsStillValid) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(resource_dir() / "studies")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_study(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 10u);
}

}  // namespace
}  // namespace vsa

// Issue 9, item 9, end to end (the sanitizer build runs it): RK4 at h = 1 ms is unstable on the
// 2.6 kHz transmission mode, so the state runs away to inf and NaN while K(θ) is read from an
// angle table. The run ends with a DivergenceError, and the table is never read past its end.
TEST(HostileInput, ADivergingRunOnAnAngleTableEndsInADivergenceErrorNotAnOverread) {
  vsa::StiffnessTable t;
  t.over_time = false;
  t.x = {-1.0, 0.0, 1.0};
  t.K = {50.0, 100.0, 150.0};
  vsa::Scenario s;
  s.stiffness = vsa::StiffnessProfile::table(t, vsa::StiffnessDrive::kLoadAngle);
  s.sim.dt = 1e-3;
  s.sim.output_dt = 1e-3;
  s.sim.duration = 1.0;
  try {
    vsa::run(s);
    ADD_FAILURE() << "the run did not diverge";
  } catch (const vsa::DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
}
