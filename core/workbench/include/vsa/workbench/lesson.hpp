#pragma once
// Guided lessons, stored as data in resources/lessons/*.json so a teacher can add one without
// compiling: {"title", "study", "variant", "intro", "predict", "explain", "values"} (texts in
// Markdown).
//
// A lesson quotes no number of its own: every number is a value named in "values" and written
// {name} in the texts, taken from the study's scenario (a key) or from the run's metrics, so the
// text says what the workbench computes, also after the model or the study changes. Values:
//   {"key": "friction.T_s"}                         a scenario key of the lesson's variant
//   {"key": "controller.eta1", "run": "SMC, …"}     … of the variant with that label
//   {"metric": "omega.max", "run": "with friction"} a metric of that variant's run (vsa::summarize)
//   {"product": ["m", "g", "L1"]}                   also "sum", "difference", "ratio" of values
//   "scale": 100 (a percentage), "digits": 3 (significant digits shown)
// Metrics are known only after the run, so only "explain" may use values that need them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::workbench {

struct LessonValue {
  enum class Kind { kKey, kMetric, kSum, kDifference, kProduct, kRatio };
  std::string name;
  Kind kind = Kind::kKey;
  std::string path;                   // kKey: the scenario key; kMetric: the summary path
  std::string run;                    // kKey, kMetric: the variant's label ("" = the lesson's)
  std::vector<std::string> operands;  // the others: names of values
  double scale = 1.0;
  int digits = 3;
};

struct Lesson {
  std::string file;  // where it was read from
  std::string title;
  std::string study;    // study file, relative to resources/studies/
  int variant = 0;      // the variant that runs live
  std::string intro;    // what the lesson is about
  std::string predict;  // the question the student answers before running
  std::string explain;  // what the plots show, revealed after the run
  std::vector<LessonValue> values;
};

// Throws ScenarioError naming the file and the key at fault: a missing text, a {name} that no
// value declares, an unknown scenario key, an operand that does not exist or refers back to
// itself, a run metric in the intro or the question (shown before the run).
Lesson load_lesson(const std::filesystem::path& file);
// Every *.json in `dir`, sorted by file name (prefix them 01_, 02_ … to order them).
std::vector<Lesson> load_lessons(const std::filesystem::path& dir);

// The lesson's study, read from resources/studies/ (throws ScenarioError as load_study does).
Study lesson_study(const Lesson& lesson);

// True when `study_file` is the lesson's study (the same file, however the path is written).
bool lesson_uses_study(const Lesson& lesson, const std::filesystem::path& study_file);

// The value named `name`: from `study`'s variants and the runs' `metrics` (columns by label).
// nullopt while it is not known (no run yet, or no run of that label); throws ScenarioError when
// the study has no variant of a label the value names.
std::optional<double> lesson_value(const Lesson& lesson, const std::string& name,
                                   const Study& study, const std::vector<MetricsColumn>& metrics);

// `text` with each {name} replaced by its value, formatted to its digits; "…" while unknown.
std::string fill_lesson_text(const Lesson& lesson, const std::string& text, const Study& study,
                             const std::vector<MetricsColumn>& metrics);

// `v` to `digits` significant digits without trailing zeros, as %g: "2.931", "0.54", "150", "1";
// "1.5·10⁻⁶" outside 10⁻³ … 10⁵.
std::string format_lesson_number(double v, int digits);

}  // namespace vsa::workbench
