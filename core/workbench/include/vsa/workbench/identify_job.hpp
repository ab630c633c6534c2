#pragma once
// The GUI's "Identify…" without its widgets: the record from a finished run or from a file (a
// bench log or a `vsa-sim run` CSV), and `vsa::identify` on a background thread with its progress
// and Cancel. The dialog polls status() on a timer and takes the result when done; nothing here
// blocks the caller except the destructor, which cancels and waits for the solver's iteration in
// flight.
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>

#include "vsa/core/identify.hpp"
#include "vsa/core/sample.hpp"
#include "vsa/workbench/trace_store.hpp"

namespace vsa::workbench {

// A record and how its T_pm acts between rows.
struct IdentifySource {
  IdentRecord record;
  InputHold hold = InputHold::kZeroOrder;
  bool bench_log = false;  // read from a bench log (the rig's applied torque)
};

// How T_pm of a run of `s` acts between output rows: an open-loop input is a continuous signal
// sampled by the output (a smooth curve through the rows), a closed loop holds each command.
InputHold hold_for(const Scenario& s);

// The record of a finished run: t, θ, θ_pm, T_pm, θ̇, θ̇_pm of every sample, the hold of `s`.
// Throws IdentifyError (validate_record's message: too short, a NaN with its row and column).
// A stored run is read piece by piece (a run recorded at every step is not copied whole); one
// whose raw samples are gone is refused with the store's reason.
IdentifySource record_from_samples(const TraceStore& samples, const Scenario& s,
                                   const std::string& origin);
IdentifySource record_from_samples(std::span<const Sample> samples, const Scenario& s,
                                   const std::string& origin);

// A record from CSV text, told apart by its header. A bench log (hardware/log.hpp: columns
// rig_time, theta, theta_pm and T_meas, the torque the rig applied, else T_cmd) is read over the
// rig's clock, every row, with a zero-order hold and without the logged velocities (filtered
// estimates that lag); anything else is read as a
// `vsa-sim run` CSV (parse_run_csv: t, theta, theta_pm, T_pm, …, of `variant`) with `run_hold`.
// Throws IdentifyError naming the file and the missing column or bad row.
IdentifySource parse_identify_csv(std::string_view text, const std::string& origin,
                                  InputHold run_hold, const std::string& variant = {});
IdentifySource read_identify_csv(const std::filesystem::path& csv, InputHold run_hold,
                                 const std::string& variant = {});

enum class IdentifyJobState { kRunning, kFinished, kFailed };

struct IdentifyJobStatus {
  IdentifyJobState state = IdentifyJobState::kRunning;
  IdentifyProgress progress;  // the last completed iteration (iteration 0: none yet)
  std::string error;          // kFailed: the engine's message
};

class IdentifyJob {
 public:
  // Checks the record first (throws IdentifyError with the engine's message, and no thread is
  // started), then fits on a background thread. The request's own progress callback, if any, is
  // called from that thread.
  explicit IdentifyJob(IdentifyRequest request);
  IdentifyJob(const IdentifyJob&) = delete;
  IdentifyJob& operator=(const IdentifyJob&) = delete;
  ~IdentifyJob();  // cancels and joins

  // The solver stops after its current iteration; the result then says cancelled.
  void cancel() { cancel_ = true; }
  IdentifyJobStatus status() const;
  bool done() const { return status().state != IdentifyJobState::kRunning; }
  // The result once finished (a cancelled fit too, with cancelled set); empty before or failed.
  std::optional<IdentifyResult> result() const;
  const IdentifyRequest& request() const { return request_; }

 private:
  void fit();

  IdentifyRequest request_;
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  IdentifyJobStatus status_;
  std::optional<IdentifyResult> result_;
  std::jthread thread_;  // last: started when the rest exists, joined first
};

}  // namespace vsa::workbench
