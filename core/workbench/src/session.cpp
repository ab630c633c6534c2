#include "vsa/workbench/session.hpp"

#include <fstream>

namespace vsa::workbench {

namespace {
constexpr const char* kFormat = "vsa-workbench-session";
constexpr int kVersion = 1;
}  // namespace

nlohmann::json to_json(const Session& s) {
  return {{"format", kFormat},
          {"version", kVersion},
          {"study", s.study},
          {"variant", s.variant},
          {"speed", s.speed},
          {"view", {{"tab", s.tab}}},
          {"scenario", vsa::to_json(s.scenario)}};
}

Session parse_session(const nlohmann::json& j, const std::string& origin) {
  auto fail = [&](const std::string& what) { throw ScenarioError(origin + ": " + what); };
  if (!j.is_object()) fail("a session is a JSON object");
  if (j.value("format", std::string{}) != kFormat)
    fail("\"format\" must be \"" + std::string(kFormat) + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kVersion) {
    fail("\"version\" must be " + std::to_string(kVersion));
  }
  if (!j.contains("scenario")) fail("missing key \"scenario\"");
  Session s;
  try {
    s.study = j.value("study", std::string{});
    s.variant = j.value("variant", 0);
    s.speed = j.value("speed", 1.0);
    if (j.contains("view")) s.tab = j["view"].value("tab", 0);
  } catch (const nlohmann::json::exception& e) {
    fail(e.what());
  }
  if (s.variant < 0) fail("\"variant\" must be ≥ 0");
  if (!(s.speed >= 0.0)) fail("\"speed\" must be ≥ 0");
  s.scenario = parse_scenario(j["scenario"], origin + " (scenario)");
  return s;
}

Session load_session(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": cannot open the file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  return parse_session(j, file.string());
}

void save_session(const std::filesystem::path& file, const Session& s) {
  std::ofstream out(file);
  if (!out) throw ScenarioError(file.string() + ": cannot write the file");
  out << to_json(s).dump(2) << '\n';
  if (!out) throw ScenarioError(file.string() + ": write failed");
}

}  // namespace vsa::workbench
