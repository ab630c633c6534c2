#pragma once
// The workbench model: the study document, the live run on its simulation thread, the study's
// re-runs on background threads, sessions and lessons. Qt-free; a view observes it and forwards
// the user's edits. Every call and every notification happens on the owner's thread.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsa/core/report.hpp"
#include "vsa/workbench/imported_log.hpp"
#include "vsa/workbench/lesson.hpp"
#include "vsa/workbench/plot_layout.hpp"
#include "vsa/workbench/sim_worker.hpp"
#include "vsa/workbench/study_document.hpp"
#include "vsa/workbench/study_run.hpp"
#include "vsa/workbench/trace_store.hpp"

namespace vsa::workbench {

// What the model tells its view, after the change (defaults: not interested).
class WorkbenchObserver {
 public:
  virtual ~WorkbenchObserver() = default;
  virtual void study_loaded() {}     // another study: its variants, path and title
  virtual void scenario_loaded() {}  // the live scenario was replaced as a whole
  virtual void scenario_edited() {}  // an edit was accepted into the live scenario
  // The live run is back at t = 0 with no samples; open ↔ closed loop changes the live panels.
  virtual void live_restarted(bool layout_changed) { (void)layout_changed; }
  virtual void live_finished() {}    // the live run reached its duration
  virtual void results_changed() {}  // the study's re-run is in (the previous one is the ghost)
  virtual void reference_pinned() {}
  virtual void logs_changed() {}  // a log imported, moved in time or removed
  // The panels of the Live or Study plot were edited, reset or restored from a session.
  virtual void layout_changed(PlotArea area) { (void)area; }
  virtual void speed_changed() {}
  virtual void session_opened() {}  // tab() is the session's shown tab
  virtual void file_used(const std::string& path) { (void)path; }  // opened or saved
  virtual void message(const std::string& text, bool error) { (void)text, (void)error; }
};

// The state the run button shows: Run, Pause or Resume.
enum class RunState { kReady, kRunning, kPaused };

// Why an edit was refused; empty when it was applied.
struct EditResult {
  bool applied = false;
  std::string why;
};

class Workbench {
 public:
  // Runs a function on the owner's thread later (the study's results arrive on a study thread).
  using Post = std::function<void(std::function<void()>)>;
  // `observer` may be null. `study_threads` = 0: one fewer than the cores.
  Workbench(WorkbenchObserver* observer, Post post, unsigned study_threads = 0);

  // Files. False (with a message, nothing changed) when a file can't be read or written.
  void open_default();  // the Figure 7 study, or the built-in default when the file is missing
  bool open_study(const std::filesystem::path& path);
  bool open_session(const std::filesystem::path& path);
  bool save_session(const std::filesystem::path& path);
  const std::string& session_path() const { return session_path_; }
  bool start_lesson(const Lesson& lesson);  // opens its study and variant and runs it

  // Validates once, then applies to the live run (tuned, or restarted) and every variant, and
  // re-runs the study. Refused: nothing changes and the result says why.
  EditResult apply_edit(const Edit& edit);
  void select_variant(int index);

  // The live run.
  void run_pause();  // a finished run starts again from t = 0
  void run();
  void reset();
  void step();
  void set_speed(double realtime_factor);
  bool pin_reference();  // false (with a message) before the first sample
  // Takes the samples the simulation thread produced since the last call, and returns them.
  std::span<const Sample> drain();
  RunState run_state() const;

  // Logs beside the study's runs (issue 16): bench logs and run CSVs (read_logs), each drawn at
  // its time + offset, at first the one that puts its arm (or first row) at t = 0. False, with
  // the reason in a message, when refused (nothing changes).
  bool import_log(const std::filesystem::path& file);
  bool set_log_offset(std::size_t index, double offset_s);
  void align_log(std::size_t index);  // its arm (or first sample) at t = 0
  void remove_log(std::size_t index);
  const std::vector<LogOverlay>& logs() const { return logs_; }

  // The panels of the Live or Study plot (issue 16): the user's layout once edited (it stays
  // across studies for Live; a study opened brings its own), else the default (live_panels of
  // the live scenario, study_panels of the study). A refused edit changes nothing and says why.
  PanelLayout layout(PlotArea area) const;
  bool layout_edited(PlotArea area) const;
  EditResult edit_layout(PlotArea area, const LayoutEdit& edit);
  void reset_layout(PlotArea area);

  // The plot tab shown, kept in sessions.
  void set_tab(int tab) { tab_ = tab; }
  int tab() const { return tab_; }

  const StudyDocument& document() const { return doc_; }
  const Scenario& scenario() const { return doc_.scenario(); }
  // The live run's samples: the envelope and, past the first 64 k samples, the raw samples in a
  // temporary file, so that a run recorded at every step does not grow the process (issue 13).
  // A new store at each restart; the view shares it.
  const TraceStore& live_samples() const { return live_samples_; }
  const SimWorker& worker() const { return worker_; }
  // The study's runs, then the live run when it has samples.
  std::vector<MetricsColumn> metrics() const;
  // CSV of the study's runs or of the live run, t in [t0, t1]; throws when it can't be written.
  void write_csv(const std::filesystem::path& file, bool study, double t0, double t1) const;

 private:
  void load(Study study, const std::string& path, int variant);
  void load_live(bool layout_changed);
  void restart_live(bool layout_changed);
  void rerun_study();
  void take_results();
  void say(const std::string& text, bool error = true);
  void layout_changed(PlotArea area);
  std::optional<PanelLayout>& user_layout(PlotArea area) {
    return area == PlotArea::kLive ? live_layout_ : study_layout_;
  }

  WorkbenchObserver* observer_;
  Post post_;
  StudyDocument doc_;
  TraceStore live_samples_;
  // The live run's metrics, summed as it is drained; stale after a tuning edit (the summary reads
  // the scenario), when metrics() sums the stored run again with the scenario as it is now.
  std::optional<RunSummary> live_summary_;
  bool live_summary_stale_ = false;
  std::vector<LogOverlay> logs_;
  std::optional<PanelLayout> live_layout_, study_layout_;  // the user's, once edited
  std::vector<Sample> batch_;  // the last drain's samples (its capacity is kept)
  std::string session_path_;
  int tab_ = 0;
  bool was_finished_ = false;
  SimWorker worker_;
  StudyRun runs_;  // last: its threads call post_ until it is gone
};

}  // namespace vsa::workbench
