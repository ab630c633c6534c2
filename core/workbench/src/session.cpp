#include "vsa/workbench/session.hpp"

#include <cmath>
#include <fstream>

namespace vsa::workbench {

namespace {
constexpr const char* kFormat = "vsa-workbench-session";
constexpr int kVersion = 1;

nlohmann::json layout_json(const PanelLayout& layout) {
  nlohmann::json panels = nlohmann::json::array();
  for (const PlotSpec& p : layout) panels.push_back(vsa::to_json(p));
  return panels;
}

PanelLayout parse_layout(const nlohmann::json& j, const std::string& key,
                         const std::string& origin) {
  if (!j.is_array()) throw ScenarioError(origin + ": \"" + key + "\" must be an array of panels");
  PanelLayout layout;
  for (std::size_t i = 0; i < j.size(); ++i) {
    layout.push_back(parse_plot_spec(j[i], key + "[" + std::to_string(i) + "]", origin));
  }
  if (const std::string why = check_layout(layout); !why.empty()) {
    throw ScenarioError(origin + ": \"" + key + "\": " + why);
  }
  return layout;
}

std::vector<SessionLog> parse_logs(const nlohmann::json& j, const std::string& origin) {
  const auto fail = [&](std::size_t i, const std::string& what) {
    throw ScenarioError(origin + ": \"logs\"[" + std::to_string(i) + "]: " + what);
  };
  if (!j.is_array()) throw ScenarioError(origin + ": \"logs\" must be an array");
  std::vector<SessionLog> logs;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& e = j[i];
    if (!e.is_object()) fail(i, "expected {\"file\", \"part\", \"offset_s\"}");
    for (const auto& [key, value] : e.items()) {
      if (key != "file" && key != "part" && key != "offset_s")
        fail(i, "unknown key \"" + key + "\"");
    }
    if (!e.contains("file") || !e["file"].is_string() || e["file"].get<std::string>().empty()) {
      fail(i, "\"file\" must name the log's file");
    }
    SessionLog log{e["file"].get<std::string>(), 0, 0.0};
    if (e.contains("part")) {
      if (!e["part"].is_number_unsigned()) fail(i, "\"part\" must be an integer ≥ 0");
      log.part = e["part"].get<std::size_t>();
    }
    if (e.contains("offset_s")) {
      if (!e["offset_s"].is_number() || !std::isfinite(e["offset_s"].get<double>())) {
        fail(i, "\"offset_s\" must be a finite number of seconds");
      }
      log.offset_s = e["offset_s"].get<double>();
    }
    logs.push_back(std::move(log));
  }
  return logs;
}

}  // namespace

nlohmann::json to_json(const Session& s) {
  nlohmann::json view{{"tab", s.tab}};
  if (s.live_layout) view["live_layout"] = layout_json(*s.live_layout);
  if (s.study_layout) view["study_layout"] = layout_json(*s.study_layout);
  nlohmann::json j{{"format", kFormat},
                   {"version", kVersion},
                   {"study", s.study},
                   {"variant", s.variant},
                   {"speed", s.speed},
                   {"view", view},
                   {"scenario", vsa::to_json(s.scenario)}};
  if (!s.logs.empty()) {
    nlohmann::json logs = nlohmann::json::array();
    for (const SessionLog& l : s.logs) {
      logs.push_back({{"file", l.file}, {"part", l.part}, {"offset_s", l.offset_s}});
    }
    j["logs"] = logs;
  }
  return j;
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
  if (j.contains("view") && j["view"].is_object()) {
    const nlohmann::json& view = j["view"];
    if (view.contains("live_layout")) {
      s.live_layout = parse_layout(view["live_layout"], "view.live_layout", origin);
    }
    if (view.contains("study_layout")) {
      s.study_layout = parse_layout(view["study_layout"], "view.study_layout", origin);
    }
  }
  if (j.contains("logs")) s.logs = parse_logs(j["logs"], origin);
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
  // Written beside the file and renamed over it: a failed write leaves the old session whole.
  std::filesystem::path part = file;
  part += ".part";
  {
    std::ofstream out(part);
    if (!out) throw ScenarioError(file.string() + ": cannot write the file");
    out << to_json(s).dump(2) << '\n';
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(part, ignored);
      throw ScenarioError(file.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(part, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw ScenarioError(file.string() + ": cannot replace the file (" + ec.message() + ")");
  }
}

}  // namespace vsa::workbench
