// Scenario and study files: strict parsing, clear messages, round trips, and the shipped studies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "../scratch.hpp"
#include "test_util.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

using nlohmann::json;

using test::error_of;

TEST(Scenario, DefaultsAreThePapersTable1) {
  const Scenario s = parse_scenario(json::object(), "empty.json");
  EXPECT_DOUBLE_EQ(s.plant.J_pm, 5.2736e-5);
  EXPECT_DOUBLE_EQ(s.plant.C_pm, 4.5e-2);
  EXPECT_DOUBLE_EQ(s.plant.K_a, 1.3752e4);
  EXPECT_DOUBLE_EQ(s.plant.C_a, 0.3);
  EXPECT_DOUBLE_EQ(s.plant.m, 0.2212);
  EXPECT_DOUBLE_EQ(s.friction.delta0, 2600);
  EXPECT_DOUBLE_EQ(s.friction.delta1, 0.6);
  EXPECT_DOUBLE_EQ(s.friction.delta2, 0.0176);
  EXPECT_DOUBLE_EQ(s.friction.v_s, 0.001);
  EXPECT_DOUBLE_EQ(s.friction.T_s, 0.34);
  EXPECT_DOUBLE_EQ(s.friction.T_c, 0.28);
  EXPECT_DOUBLE_EQ(s.input.amplitude, 25.0);
  EXPECT_DOUBLE_EQ(s.sim.dt, 1e-6);
}

TEST(Scenario, UnknownKeysAreRejectedWithTheirPath) {
  EXPECT_NE(error_of({{"plant", {{"Jx", 1.0}}}}).find("bad.json: key 'plant.Jx': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of({{"frobnicate", 1}}).find("'frobnicate'"), std::string::npos);
}

TEST(Scenario, WrongTypesAndImpossibleValuesNameTheKey) {
  EXPECT_NE(error_of({{"plant", {{"J", "heavy"}}}}).find("'plant.J': expected a number"),
            std::string::npos);
  EXPECT_NE(error_of({{"plant", {{"J", -1.0}}}}).find("'plant.J': must be > 0"), std::string::npos);
  EXPECT_NE(error_of({{"friction", {{"T_s", 0.1}}}}).find("'friction.T_s'"), std::string::npos);
  EXPECT_NE(error_of({{"stiffness", {{"mode", "sine"}, {"K0", 10}, {"amplitude", 20}}}})
                .find("'stiffness.amplitude'"),
            std::string::npos);
  EXPECT_NE(error_of({{"stiffness", {{"mode", "wobbly"}}}}).find("expected one of"),
            std::string::npos);
  EXPECT_NE(error_of({{"sim", {{"output_dt", 1.5e-6}}}}).find("'sim.output_dt'"),
            std::string::npos);
  EXPECT_NE(error_of({{"gravity", {{"enabled", 1}}}}).find("expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({{"stiffness", {{"mode", "mechanism"}, {"drive", "chain"}}}})
                .find("stiffness_chain.enabled"),
            std::string::npos);
}

TEST(Scenario, NonFiniteValuesAreRejected) {
  json j = {{"plant", {{"C", std::numeric_limits<double>::quiet_NaN()}}}};
  EXPECT_NE(error_of(j).find("'plant.C': must be finite"), std::string::npos);
  // Constructed in code (as the GUI does): validate() catches it too.
  Scenario s;
  s.controller.type = ControllerType::kDobSmc;
  s.controller.kp2 = std::numeric_limits<double>::quiet_NaN();
  try {
    validate(s, "gui");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.kp2"), std::string::npos) << e.what();
  }
}

TEST(Scenario, OverridesApplyDottedKeysBeforeValidation) {
  const Scenario s = parse_scenario(json::object(), "x.json",
                                    {"friction.enabled=false", "stiffness.mode=sine",
                                     "stiffness.K0=120", "stiffness.amplitude=30", "name=hello"});
  EXPECT_FALSE(s.friction.enabled);
  EXPECT_EQ(s.stiffness.mode(), StiffnessMode::kSine);
  EXPECT_DOUBLE_EQ(s.stiffness.K0(), 120.0);
  EXPECT_EQ(s.name, "hello");
  EXPECT_NE(error_of(json::object(), {"plant.J"}).find("key=value"), std::string::npos);
  EXPECT_NE(error_of(json::object(), {"plant.J=-3"}).find("'plant.J'"), std::string::npos);
}

TEST(Scenario, JsonRoundTrips) {
  Scenario s;
  s.name = "round trip";
  s.plant.J = 0.01;
  s.friction.enabled = false;
  s.stiffness = StiffnessProfile::sine(90, 40, 0.5, 0.2);
  s.disturbance = Signal{Signal::Type::kStep, 0.3, 0.0, 1.0, 0.0, 1.5};
  s.controller.type = ControllerType::kDobSmc;
  s.controller.switching = SwitchingFunction::kTanh;
  s.reference.type = Reference::Type::kStep;
  s.loop.sample_period = 1e-3;
  s.sim.duration = 2.0;
  s.initial[kTheta] = 0.05;
  const json j = to_json(s);
  const Scenario back = parse_scenario(j, "round.json");
  EXPECT_EQ(to_json(back), j);
  EXPECT_DOUBLE_EQ(back.initial[kTheta], 0.05);
  EXPECT_EQ(back.controller.switching, SwitchingFunction::kTanh);
}

TEST(Scenario, TableStiffnessIsRead) {
  const json j = {{"stiffness",
                   {{"mode", "table"},
                    {"table", {{"over", "angle"}, {"points", {{0.0, 50.0}, {1.0, 150.0}}}}}}}};
  const Scenario s = parse_scenario(j, "t.json");
  EXPECT_DOUBLE_EQ(s.stiffness.stiffness(0, 0.5, 0), 100.0);
  const json bad = {{"stiffness", {{"mode", "table"}, {"table", {{"points", {{1.0, 5.0}}}}}}}};
  EXPECT_NE(error_of(bad).find("'stiffness.table'"), std::string::npos);
}

TEST(Study, VariantsApplyTheirSetsAndTheCallersOverridesWin) {
  const json j = {{"study", {{"name", "s"}}},
                  {"base", {{"sim", {{"duration", 0.01}, {"output_dt", 1e-3}}}}},
                  {"variants",
                   {{{"label", "a"}, {"set", {{"friction.enabled", false}}}},
                    {{"label", "b"}, {"set", {{"gravity.enabled", false}}}}}},
                  {"plots", {{{"title", "angles"}, {"y", {"theta", "theta_pm"}}}}}};
  const Study st = parse_study(j, "s.json", {"sim.duration=0.02"});
  ASSERT_EQ(st.variants.size(), 2u);
  EXPECT_EQ(st.variants[0].label, "a");
  EXPECT_FALSE(st.variants[0].scenario.friction.enabled);
  EXPECT_TRUE(st.variants[1].scenario.friction.enabled);
  EXPECT_FALSE(st.variants[1].scenario.gravity);
  EXPECT_DOUBLE_EQ(st.variants[1].scenario.sim.duration, 0.02);
  ASSERT_EQ(st.plots.size(), 1u);
  EXPECT_EQ(st.plots[0].y[1], "theta_pm");
}

TEST(Study, APlotsSecondUnitGoesOnItsRightAxisAndRoundTrips) {
  const json panel = {
      {"title", "angles and speed"}, {"y", {"theta"}}, {"y2", {"omega", "omega_pm"}}, {"x", "t"}};
  const Study st = parse_study({{"base", json::object()}, {"plots", {panel}}}, "s.json");
  ASSERT_EQ(st.plots.size(), 1u);
  EXPECT_EQ(st.plots[0].y2, (std::vector<std::string>{"omega", "omega_pm"}));
  EXPECT_EQ(parse_plot_spec(to_json(st.plots[0]), "p", "s.json"), st.plots[0]);
  EXPECT_FALSE(to_json(PlotSpec{"a", {"theta"}, "t"}).contains("y2"));  // absent when empty
  json bad = panel;
  bad["y2"] = {"omega", "speed"};
  try {
    parse_study({{"base", json::object()}, {"plots", {bad}}}, "s.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("plots[0].y2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown column 'speed'"), std::string::npos) << e.what();
  }
}

TEST(Study, BadVariantNamesTheVariant) {
  const json j = {{"base", json::object()},
                  {"variants", {{{"label", "broken"}, {"set", {{"plant.J", 0}}}}}}};
  try {
    parse_study(j, "s.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json (broken): key 'plant.J'"), std::string::npos)
        << e.what();
  }
}

TEST(Study, MissingAndMalformedFilesGiveClearMessages) {
  EXPECT_THROW(load_study("/nonexistent/x.json"), ScenarioError);
  const auto path = vsa::test::unique_temp("vsa_malformed", ".json");
  { std::ofstream(path) << "{ \"plant\": "; }
  try {
    load_study(path);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(Study, EveryShippedStudyLoadsAndStartsRunning) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(resource_dir() / "studies")) {
    if (entry.path().extension() != ".json") continue;
    const Study st = load_study(entry.path());
    EXPECT_FALSE(st.variants.empty()) << entry.path();
    EXPECT_FALSE(st.plots.empty()) << entry.path();
    for (const Variant& v : st.variants) {
      Simulation sim(v.scenario);
      const Sample s = sim.advance();
      EXPECT_GT(s.t, 0.0) << entry.path() << " " << v.label;
      for (const PlotSpec& p : st.plots) {
        for (const std::string& c : p.y) EXPECT_NO_THROW(column(s, c)) << c;
      }
    }
    ++count;
  }
  EXPECT_GE(count, 4u);
}

}  // namespace
}  // namespace vsa
