#pragma once
// A workbench session as JSON: the open study, the live variant, the edited scenario and the view.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "vsa/core/scenario.hpp"

namespace vsa::workbench {

struct Session {
  std::string study;   // path of the open study file; empty for a plain scenario
  int variant = 0;     // the study variant that runs live
  Scenario scenario;   // the live scenario with every edit made in the panels
  double speed = 1.0;  // real-time factor of the live run (0 = as fast as possible)
  int tab = 0;         // shown plot tab
};

nlohmann::json to_json(const Session& s);
// Throws ScenarioError naming `origin` and the bad key; nothing is half-applied by the caller.
Session parse_session(const nlohmann::json& j, const std::string& origin);
Session load_session(const std::filesystem::path& file);
void save_session(const std::filesystem::path& file, const Session& s);

}  // namespace vsa::workbench
