#pragma once
// Guided lessons, stored as data in resources/lessons/*.json so a teacher can add one without
// compiling: {"title", "study", "variant", "intro", "predict", "explain"} (texts in Markdown).
#include <filesystem>
#include <string>
#include <vector>

namespace vsa::workbench {

struct Lesson {
  std::string file;  // where it was read from
  std::string title;
  std::string study;    // study file, relative to resources/studies/
  int variant = 0;      // the variant that runs live
  std::string intro;    // what the lesson is about
  std::string predict;  // the question the student answers before running
  std::string explain;  // what the plots show, revealed after the run
};

// Throws ScenarioError naming the file and the missing key.
Lesson load_lesson(const std::filesystem::path& file);
// Every *.json in `dir`, sorted by file name (prefix them 01_, 02_ … to order them).
std::vector<Lesson> load_lessons(const std::filesystem::path& dir);

}  // namespace vsa::workbench
