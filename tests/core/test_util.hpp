#pragma once
// Helpers shared by the core test suites.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsa/core/resources.hpp"
#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa::test {

// The message of the ScenarioError that parsing `j` throws ("" when it parses).
inline std::string error_of(const nlohmann::json& j, const std::vector<std::string>& sets = {}) {
  try {
    parse_scenario(j, "bad.json", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

inline std::string study_path(const std::string& name) {
  return (resource_dir() / "studies" / name).string();
}

// A frictionless, gravity-free, undamped plant with constant K and no input.
inline Scenario conservative_scenario() {
  Scenario s;
  s.friction.enabled = false;
  s.gravity = false;
  s.plant.C = s.plant.C_pm = s.plant.C_a = 0.0;
  s.stiffness = StiffnessProfile::constant(100.0);
  s.input = Signal{};
  s.sim.dt = 1e-6;
  s.sim.output_dt = 1e-3;
  return s;
}

template <class Pred>
double max_abs(const std::vector<Sample>& v, double Sample::*f, Pred keep) {
  double m = 0.0;
  for (const Sample& s : v) {
    if (keep(s)) m = std::max(m, std::abs(s.*f));
  }
  return m;
}

}  // namespace vsa::test
