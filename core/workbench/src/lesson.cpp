#include "vsa/workbench/lesson.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "vsa/core/scenario.hpp"

namespace vsa::workbench {

Lesson load_lesson(const std::filesystem::path& file) {
  const std::string origin = file.string();
  std::ifstream in(file);
  if (!in) throw ScenarioError(origin + ": cannot open the file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError(origin + ": not valid JSON (" + e.what() + ")");
  }
  Lesson l;
  l.file = origin;
  auto text = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) {
      throw ScenarioError(origin + ": key \"" + key + "\" must be a string");
    }
    return j[key].get<std::string>();
  };
  l.title = text("title");
  l.study = text("study");
  l.intro = text("intro");
  l.predict = text("predict");
  l.explain = text("explain");
  if (j.contains("variant")) {
    if (!j["variant"].is_number_integer() || j["variant"].get<int>() < 0) {
      throw ScenarioError(origin + ": key \"variant\" must be an integer ≥ 0");
    }
    l.variant = j["variant"].get<int>();
  }
  return l;
}

std::vector<Lesson> load_lessons(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<Lesson> lessons;
  for (const auto& f : files) lessons.push_back(load_lesson(f));
  return lessons;
}

}  // namespace vsa::workbench
