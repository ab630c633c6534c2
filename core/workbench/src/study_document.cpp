#include "vsa/workbench/study_document.hpp"

#include <algorithm>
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
}

EditEffect StudyDocument::apply_edit(const Edit& edit) {
  Scenario next = live_.get();
  edit.apply(next);
  // validate() checks the gains too (validate_gains, the LMI included): this is the only check.
  ValidatedScenario checked = ValidatedScenario::check(std::move(next), kOrigin);
  const EditEffect effect{edit.restart, checked.get().closed_loop() != live_.get().closed_loop()};
  live_ = std::move(checked);
  for (Variant& v : study_.variants) edit.apply(v.scenario);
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
  results_ = std::move(results);
}

}  // namespace vsa::workbench
