#include "vsa/workbench/study_document.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <utility>

namespace vsa::workbench {

namespace {
constexpr const char* kOrigin = "GUI";
}  // namespace

Study default_study() {
  Study st;
  st.name = "default";
  st.title = "Observer-based sliding-mode tracking (built-in default)";
  Scenario s;
  s.name = "default";
  s.controller.type = ControllerType::kDobSmc;
  st.variants.push_back({"DOB-SMC", s});
  return st;
}

bool natural_less(const std::string& a, const std::string& b) {
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      // Compare the two numbers: without leading zeros, the longer is larger, else digit by digit.
      const std::size_t a0 = i, b0 = j;
      while (i < a.size() && digit(a[i])) ++i;
      while (j < b.size() && digit(b[j])) ++j;
      std::string_view x(a.data() + a0, i - a0), y(b.data() + b0, j - b0);
      x.remove_prefix(std::min(x.find_first_not_of('0'), x.size()));
      y.remove_prefix(std::min(y.find_first_not_of('0'), y.size()));
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::filesystem::path> list_studies(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const auto& x, const auto& y) {
    return natural_less(x.filename().string(), y.filename().string());
  });
  return files;
}

StudyDocument::StudyDocument()
    : study_(default_study()),
      live_(ValidatedScenario::check(study_.variants.front().scenario, kOrigin)) {}

void StudyDocument::load(Study study, std::string path, int variant) {
  if (study.variants.empty()) throw ScenarioError(path + ": the study has no variants");
  variant = std::clamp(variant, 0, static_cast<int>(study.variants.size()) - 1);
  ValidatedScenario live = ValidatedScenario::check(
      study.variants[static_cast<std::size_t>(variant)].scenario, path.empty() ? kOrigin : path);
  study_ = std::move(study);
  path_ = std::move(path);
  variant_ = variant;
  live_ = std::move(live);
  results_.clear();
  ghost_.clear();
  reference_.reset();
  edits_ = 0;
}

EditEffect StudyDocument::apply_edit(const Edit& edit) {
  Scenario next = live_.get();
  edit.apply(next);
  // validate() checks the gains too (validate_gains, the LMI included): this is the only check.
  ValidatedScenario checked = ValidatedScenario::check(std::move(next), kOrigin);
  const EditEffect effect{edit.restart, checked.get().closed_loop() != live_.get().closed_loop()};
  live_ = std::move(checked);
  for (Variant& v : study_.variants) edit.apply(v.scenario);
  ++edits_;
  return effect;
}

void StudyDocument::replace_live(const Scenario& s) {
  ValidatedScenario live = ValidatedScenario::check(s, path_.empty() ? kOrigin : path_);
  study_.variants[static_cast<std::size_t>(variant_)].scenario = s;
  live_ = std::move(live);
}

bool StudyDocument::select_variant(int index) {
  if (index < 0 || index >= static_cast<int>(study_.variants.size())) return false;
  ValidatedScenario live =
      ValidatedScenario::check(study_.variants[static_cast<std::size_t>(index)].scenario, kOrigin);
  variant_ = index;
  live_ = std::move(live);
  return true;
}

void StudyDocument::set_results(std::vector<RunResult> results) {
  if (!results_.empty()) ghost_ = std::move(results_);
  // A spilled run keeps its raw samples in a temporary file (576 MB for Figure 7 at every step);
  // the ghost is drawn from its envelope, so its files go and the disk holds one study, not two.
  for (RunResult& g : ghost_) {
    if (g.samples.spilled() && g.samples.raw_available()) {
      g.samples.drop_raw("the previous run (the ghost) keeps its envelope only");
    }
  }
  results_ = std::move(results);
}

}  // namespace vsa::workbench
