#include "vsa/workbench/workbench.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "vsa/core/report.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/workbench/csv_export.hpp"
#include "vsa/workbench/session.hpp"

namespace vsa::workbench {

namespace {
constexpr const char* kDefaultStudy = "fig7_tracking_constant_k.json";

// The live run's store: its first 64 k samples in memory (the shipped studies' live runs at
// their own output step, 40 001 samples for Figure 7: 5.8 MB), reserved at once so that no drain
// copies the history; beyond that, the raw samples go to the temporary file (a 9.4 MB write once).
TraceStore live_store() {
  TraceStore::Options options;
  options.memory_samples = std::size_t{1} << 16;
  options.reserve = true;
  return TraceStore(options);
}

// A store with the samples of `run` as they are now (the pinned reference must not grow with a
// live run that goes on).
TraceStore copy_of(const TraceStore& run) {
  TraceStore copy;
  run.for_each_piece(0, run.size(), [&](std::span<const Sample> piece) { copy.append(piece); });
  return copy;
}

std::string with_count(const std::string& name, std::size_t variants) {
  std::ostringstream out;
  out << "Opened " << name << " (" << variants << " variants)";
  return out.str();
}
}  // namespace

Workbench::Workbench(WorkbenchObserver* observer, Post post, unsigned study_threads)
    : observer_(observer),
      post_(std::move(post)),
      runs_([this] { post_([this] { take_results(); }); }, study_threads) {}

void Workbench::say(const std::string& text, bool error) {
  if (observer_ != nullptr) observer_->message(text, error);
}

void Workbench::open_default() {
  const auto path = resource_dir() / "studies" / kDefaultStudy;
  if (std::filesystem::exists(path) && open_study(path)) return;
  load(default_study(), std::string(), 0);
}

bool Workbench::open_study(const std::filesystem::path& path) {
  try {
    load(load_study(path), path.string(), 0);
  } catch (const std::exception& e) {
    say(e.what());
    return false;
  }
  if (observer_ != nullptr) observer_->file_used(path.string());
  return true;
}

void Workbench::load(Study study, const std::string& path, int variant) {
  const bool closed_loop = scenario().closed_loop();
  study_layout_.reset();  // the layout edited was that study's: this one shows its own
  doc_.load(std::move(study), path, variant);
  if (observer_ != nullptr) observer_->study_loaded();
  load_live(scenario().closed_loop() != closed_loop);
  say(with_count(
          path.empty() ? "the built-in default" : std::filesystem::path(path).filename().string(),
          doc_.study().variants.size()),
      false);
}

void Workbench::load_live(bool layout_changed) {
  if (observer_ != nullptr) observer_->scenario_loaded();
  restart_live(layout_changed);
  rerun_study();
}

void Workbench::restart_live(bool layout_changed) {
  live_samples_ = live_store();
  live_summary_.emplace(scenario());
  live_summary_stale_ = false;
  was_finished_ = false;
  worker_.load(doc_.live());
  if (observer_ != nullptr) observer_->live_restarted(layout_changed);
}

void Workbench::rerun_study() {
  runs_.start(doc_.study().variants);  // cancels a run in flight: a drag costs one stale run
}

void Workbench::select_variant(int index) {
  const bool closed_loop = scenario().closed_loop();
  try {
    if (!doc_.select_variant(index)) return;
  } catch (const std::exception& e) {
    say(std::string("Variant not selected: ") + e.what());
    return;
  }
  if (observer_ != nullptr) observer_->scenario_loaded();
  restart_live(scenario().closed_loop() != closed_loop);
}

EditResult Workbench::apply_edit(const Edit& edit) {
  EditEffect effect;
  try {
    effect = doc_.apply_edit(edit);
  } catch (const std::exception& e) {
    say("Not applied (" + edit.what + "): " + e.what());
    return {false, e.what()};
  }
  if (effect.restart || effect.layout_changed) {
    const bool was_running = worker_.running();
    restart_live(effect.layout_changed);
    if (was_running) worker_.run();
  } else {
    worker_.tune(doc_.live());
    live_summary_stale_ = true;
  }
  if (observer_ != nullptr) observer_->scenario_edited();
  say(edit.what, false);
  rerun_study();
  return {true, std::string()};
}

void Workbench::take_results() {
  auto results = runs_.take();
  if (!results) return;
  doc_.set_results(std::move(*results));
  std::string errors;
  for (const RunResult& r : doc_.results()) {
    // A run whose spill file failed is complete but drawn from its envelope only.
    const std::string& why = r.error.empty() ? r.samples.error() : r.error;
    if (why.empty()) continue;
    errors += (errors.empty() ? "" : "; ") + r.label + ": " + why;
  }
  if (!errors.empty()) say(errors);
  if (observer_ != nullptr) observer_->results_changed();
}

void Workbench::run_pause() {
  if (worker_.running()) {
    worker_.pause();
    return;
  }
  run();
}

void Workbench::run() {
  if (worker_.finished()) restart_live(false);
  worker_.run();
}

void Workbench::reset() {
  restart_live(false);
}

void Workbench::step() {
  if (worker_.finished()) restart_live(false);
  worker_.step();
}

void Workbench::set_speed(double realtime_factor) {
  worker_.set_speed(realtime_factor);
  if (observer_ != nullptr) observer_->speed_changed();
}

bool Workbench::pin_reference() {
  if (live_samples_.size() < 2) {  // the t = 0 sample alone is no run to compare with
    say("Nothing to pin yet: run the simulation first");
    return false;
  }
  if (!live_samples_.raw_available()) {
    say("Cannot pin the run: " + live_samples_.error());
    return false;
  }
  doc_.pin_reference(RunResult{"reference", copy_of(live_samples_), std::string(), nullptr});
  if (observer_ != nullptr) observer_->reference_pinned();
  std::ostringstream msg;
  msg << "Pinned the run up to t = " << live_samples_.back().t << " s as the reference";
  say(msg.str(), false);
  return true;
}

std::span<const Sample> Workbench::drain() {
  batch_.clear();
  worker_.drain([this](const Sample& s) { batch_.push_back(s); });
  const bool had_raw = live_samples_.raw_available();
  live_samples_.append(batch_);
  if (had_raw && !live_samples_.raw_available()) say("Live run: " + live_samples_.error());
  if (live_summary_) {
    for (const Sample& s : batch_) live_summary_->add(s);
  }
  if (auto error = worker_.take_error()) say("Simulation stopped: " + *error);
  if (worker_.finished() && !was_finished_) {
    was_finished_ = true;
    if (observer_ != nullptr) observer_->live_finished();
  }
  return batch_;
}

RunState Workbench::run_state() const {
  if (worker_.running()) return RunState::kRunning;
  return live_samples_.size() > 1 && !worker_.finished() ? RunState::kPaused : RunState::kReady;
}

std::vector<MetricsColumn> Workbench::metrics() const {
  // The study's columns were summarised on the study threads, the live run's as it was drained.
  std::vector<MetricsColumn> columns;
  for (const RunResult& r : doc_.results()) columns.push_back({r.label, r.summary});
  if (live_samples_.size() < 2) return columns;
  // After a tuning edit the whole run is summed again with the scenario as it is now (as the
  // metrics always were), unless its raw samples are gone: then the summed one is what there is.
  if (live_summary_ && (!live_summary_stale_ || !live_samples_.raw_available())) {
    columns.push_back({"live", live_summary_->result()});
    return columns;
  }
  RunSummary live(scenario());  // equals summarize() of the samples, without copying them
  live_samples_.for_each_piece(0, live_samples_.size(), [&](std::span<const Sample> piece) {
    for (const Sample& s : piece) live.add(s);
  });
  columns.push_back({"live", live.result()});
  return columns;
}

void Workbench::write_csv(const std::filesystem::path& file, bool study, double t0,
                          double t1) const {
  const bool closed_loop = scenario().closed_loop();
  if (study) {
    workbench::write_csv(file, doc_.results(), closed_loop, t0, t1);
  } else {
    workbench::write_csv(file, {RunResult{"live", live_samples_, std::string(), nullptr}},
                         closed_loop, t0, t1);
  }
}

bool Workbench::import_log(const std::filesystem::path& file) {
  std::vector<ImportedLog> read;
  try {
    read = read_logs(file);
  } catch (const std::exception& e) {
    say(std::string("Log not imported: ") + e.what());
    return false;
  }
  std::ostringstream msg;
  msg << "Imported " << file.filename().string() << ": ";
  for (std::size_t i = 0; i < read.size(); ++i) {
    msg << (i > 0 ? "; " : "") << read[i].samples.size() << " rows, t " << read[i].samples.front().t
        << "–" << read[i].samples.back().t << " s";
    if (read[i].arm_t_s) msg << ", armed at " << *read[i].arm_t_s << " s";
    const double offset_s = aligning_offset_s(read[i]);  // aligned at once, as Align does
    logs_.push_back(
        LogOverlay{std::move(read[i]), offset_s, std::filesystem::absolute(file).string(), i});
  }
  msg << (read.size() > 1 ? "; each" : "; drawn") << " with its arm (or first row) at t = 0";
  if (observer_ != nullptr) observer_->logs_changed();
  say(msg.str(), false);
  return true;
}

bool Workbench::set_log_offset(std::size_t index, double offset_s) {
  if (index >= logs_.size()) return false;
  if (!std::isfinite(offset_s)) {
    say("Log offset not applied: it must be a finite number of seconds");
    return false;
  }
  logs_[index].offset_s = offset_s;
  if (observer_ != nullptr) observer_->logs_changed();
  return true;
}

void Workbench::align_log(std::size_t index) {
  if (index >= logs_.size()) return;
  LogOverlay& o = logs_[index];
  o.offset_s = aligning_offset_s(o.log);
  if (observer_ != nullptr) observer_->logs_changed();
  std::ostringstream msg;
  msg << o.log.label << ": " << (o.log.arm_t_s ? "its arm" : "its first row")
      << " at t = 0 (offset " << o.offset_s << " s)";
  say(msg.str(), false);
}

void Workbench::remove_log(std::size_t index) {
  if (index >= logs_.size()) return;
  logs_.erase(logs_.begin() + static_cast<std::ptrdiff_t>(index));
  if (observer_ != nullptr) observer_->logs_changed();
}

PanelLayout Workbench::layout(PlotArea area) const {
  if (area == PlotArea::kLive) return live_layout_ ? *live_layout_ : live_panels(scenario());
  return study_layout_ ? *study_layout_ : study_panels(doc_.study());
}

bool Workbench::layout_edited(PlotArea area) const {
  return area == PlotArea::kLive ? live_layout_.has_value() : study_layout_.has_value();
}

EditResult Workbench::edit_layout(PlotArea area, const LayoutEdit& edit) {
  PanelLayout edited = layout(area);
  if (std::string why = apply_layout_edit(edited, edit); !why.empty()) {
    say("Layout not changed: " + why);
    return {false, why};
  }
  user_layout(area) = std::move(edited);
  layout_changed(area);
  return {true, {}};
}

void Workbench::reset_layout(PlotArea area) {
  user_layout(area).reset();
  layout_changed(area);
  say(std::string("The ") + (area == PlotArea::kLive ? "Live" : "Study") +
          " plot has its default panels again",
      false);
}

void Workbench::layout_changed(PlotArea area) {
  if (observer_ != nullptr) observer_->layout_changed(area);
}

bool Workbench::start_lesson(const Lesson& lesson) {
  if (!open_study(resource_dir() / "studies" / lesson.study)) return false;
  select_variant(lesson.variant);
  worker_.run();
  return true;
}

bool Workbench::save_session(const std::filesystem::path& path) {
  Session s;
  s.study = doc_.path();
  s.variant = doc_.variant();
  s.scenario = scenario();
  s.speed = worker_.speed();
  s.tab = tab_;
  s.live_layout = live_layout_;
  s.study_layout = study_layout_;
  for (const LogOverlay& o : logs_) s.logs.push_back({o.file, o.part, o.offset_s});
  try {
    workbench::save_session(path, s);
  } catch (const std::exception& e) {
    say(e.what());
    return false;
  }
  session_path_ = path.string();
  if (observer_ != nullptr) observer_->file_used(session_path_);
  say("Saved the session to " + path.string(), false);
  return true;
}

bool Workbench::open_session(const std::filesystem::path& path) {
  // Everything is read and checked before anything changes: a bad file leaves the session intact.
  Session s;
  Study st;
  try {
    s = load_session(path);
    if (!s.study.empty()) {
      st = load_study(s.study);
      if (s.variant >= static_cast<int>(st.variants.size())) {
        throw ScenarioError(path.string() + ": \"variant\" " + std::to_string(s.variant) +
                            " does not exist in " + s.study);
      }
    } else {
      st.name = s.scenario.name;
      st.variants.push_back({s.scenario.name.empty() ? "session" : s.scenario.name, s.scenario});
    }
    ValidatedScenario::check(s.scenario, path.string());
  } catch (const std::exception& e) {
    say(std::string("Session not opened: ") + e.what());
    return false;
  }
  // Its logs read again from their files; one that is gone or changed is left out and named.
  std::vector<LogOverlay> logs;
  std::string left_out;
  for (const SessionLog& l : s.logs) {
    try {
      std::vector<ImportedLog> read = read_logs(l.file);
      if (l.part >= read.size()) {
        throw std::runtime_error(l.file + ": has " + std::to_string(read.size()) +
                                 " logs, the session's was number " + std::to_string(l.part + 1));
      }
      logs.push_back({std::move(read[l.part]), l.offset_s, l.file, l.part});
    } catch (const std::exception& e) {
      left_out += std::string("; log left out: ") + e.what();
    }
  }
  // The study first, as its file has it (its values are what a reset restores), then the
  // session's edited scenario as the live one.
  const bool closed_loop = scenario().closed_loop();
  live_layout_ = s.live_layout;
  study_layout_ = s.study_layout;
  logs_ = std::move(logs);
  doc_.load(std::move(st), s.study, s.variant);
  if (observer_ != nullptr) observer_->study_loaded();
  doc_.replace_live(s.scenario);
  set_speed(s.speed);
  load_live(scenario().closed_loop() != closed_loop);
  session_path_ = path.string();
  if (observer_ != nullptr) {
    observer_->logs_changed();
    observer_->layout_changed(PlotArea::kLive);
    observer_->layout_changed(PlotArea::kStudy);
  }
  tab_ = s.tab;  // after the views were told (a view may show the tab its change is drawn on)
  if (observer_ != nullptr) {
    observer_->session_opened();
    observer_->file_used(session_path_);
  }
  say("Opened the session " + path.string() + left_out, !left_out.empty());
  return true;
}

}  // namespace vsa::workbench
