#pragma once
// The study document: the open study and its variants, the variant that runs live, the live
// scenario with every edit, the study's last results, the previous ones (the ghost) and the
// pinned reference. State and its rules only: Workbench runs it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::workbench {

// One change made in a control: a function on a scenario, applied to the live scenario and to
// every variant, so a study's variants keep their differences.
struct Edit {
  std::string what;                      // for messages, e.g. "k_p2 = 50"
  std::function<void(Scenario&)> apply;  // changes only what the control shows
  bool restart = false;                  // not live-tunable (integrator, step, duration)
};

// What an accepted edit means for the live run.
struct EditEffect {
  bool restart = false;         // the live run starts again at t = 0
  bool layout_changed = false;  // open ↔ closed loop: the live plots change their panels
};

// The study shown when no file is open: one DOB-SMC variant of the default scenario.
Study default_study();

// The study files (*.json) in `dir` in natural order, as a reader counts: fig2 … fig9, fig10,
// fig12, then the others (a run of digits compares as a number). Empty when `dir` is missing.
std::vector<std::filesystem::path> list_studies(const std::filesystem::path& dir);
// The natural order of list_studies: true when `a` comes before `b`.
bool natural_less(const std::string& a, const std::string& b);

class StudyDocument {
 public:
  StudyDocument();  // default_study()

  // Replaces the document; `variant` is clamped to the study's variants. Throws ScenarioError
  // (and changes nothing) for a study without variants or a variant that does not validate.
  void load(Study study, std::string path, int variant);
  // Validates the edited live scenario once; only then applies the edit to it and to every
  // variant. Throws ScenarioError or std::invalid_argument naming the key, changing nothing.
  EditEffect apply_edit(const Edit& edit);
  // The live scenario becomes `s`, as the selected variant (a session's edited scenario).
  void replace_live(const Scenario& s);
  // False (nothing changed) when there is no such variant.
  bool select_variant(int index);
  // The study's new results; the previous ones become the ghost (a spilled one keeps only its
  // envelope: TraceStore::drop_raw).
  void set_results(std::vector<RunResult> results);
  void pin_reference(RunResult reference) { reference_ = std::move(reference); }

  const Study& study() const { return study_; }
  const std::string& path() const { return path_; }  // empty for the built-in default
  int variant() const { return variant_; }
  const Scenario& scenario() const { return live_.get(); }
  const ValidatedScenario& live() const { return live_; }
  const std::vector<RunResult>& results() const { return results_; }
  const std::vector<RunResult>& ghost() const { return ghost_; }
  const std::optional<RunResult>& reference() const { return reference_; }
  // Accepted edits since the study was loaded: what opening another file would throw away (a
  // session's own edited scenario is what it loaded, not an edit). The view compares it with the
  // count at its last save.
  std::uint64_t edits() const { return edits_; }

 private:
  Study study_;
  std::string path_;
  int variant_ = 0;
  ValidatedScenario live_;
  std::vector<RunResult> results_, ghost_;
  std::optional<RunResult> reference_;
  std::uint64_t edits_ = 0;
};

}  // namespace vsa::workbench
