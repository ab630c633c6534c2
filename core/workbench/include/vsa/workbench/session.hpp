#pragma once
// A workbench session as JSON: the open study, the live variant, the edited scenario, the
// imported logs and the view (the shown tab and the user's layouts of the Live and Study plots).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/plot_layout.hpp"

namespace vsa::workbench {

// An imported log as the session remembers it: read again from its file when the session opens.
struct SessionLog {
  std::string file;
  std::size_t part = 0;  // which log of the file: a run CSV has one per variant
  double offset_s = 0.0;
};

struct Session {
  std::string study;   // path of the open study file; empty for a plain scenario
  int variant = 0;     // the study variant that runs live
  Scenario scenario;   // the live scenario with every edit made in the panels
  double speed = 1.0;  // real-time factor of the live run (0 = as fast as possible)
  int tab = 0;         // shown plot tab
  std::optional<PanelLayout> live_layout, study_layout;  // set when the user edited the panels
  std::vector<SessionLog> logs;
};

nlohmann::json to_json(const Session& s);
// Throws ScenarioError naming `origin` and the bad key; nothing is half-applied by the caller.
Session parse_session(const nlohmann::json& j, const std::string& origin);
Session load_session(const std::filesystem::path& file);
void save_session(const std::filesystem::path& file, const Session& s);

}  // namespace vsa::workbench
