#pragma once
// A parameter sweep (vsa/core/sweep.hpp) run in the background for the GUI's Sweep tab: the points
// on a pool of threads, progress, Cancel, and the finished points as typed results. The GUI polls
// (take_finished on a timer); nothing here blocks the caller except the destructor, which cancels
// and waits for the points in flight.
#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vsa/core/sweep.hpp"

namespace vsa::workbench {

enum class PointStatus { kOk, kInvalid, kDiverged };  // kDiverged: "diverged" or "failed: …"

// One finished point of a sweep.
struct SweepPoint {
  std::size_t index = 0;
  std::vector<double> values;  // the swept keys' values, in the order of SweepSpec::keys()
  PointStatus status = PointStatus::kOk;
  sweep::PointResult result;    // the engine's: status text ("invalid: <reason>") and metric texts
  std::vector<double> metrics;  // the metrics as numbers (a flag is 1 or 0); empty unless ok
};

// The point as numbers: its values, its status, its metrics parsed from their texts.
SweepPoint sweep_point(const sweep::Sweep& sweep, std::size_t i, sweep::PointResult result);

class SweepJob {
 public:
  // Starts the sweep at once on `threads` threads (≥ 1).
  SweepJob(sweep::Sweep sweep, unsigned threads);
  SweepJob(const SweepJob&) = delete;
  SweepJob& operator=(const SweepJob&) = delete;
  ~SweepJob();  // cancels and joins

  const sweep::Sweep& sweep() const { return sweep_; }
  // No further point starts; the points running finish (within one point's run) and are kept.
  void cancel() { cancel_ = true; }
  bool cancelled() const { return cancel_; }
  // Every point that will run has run (all of them, or those before Cancel).
  bool finished() const { return finished_; }
  sweep::Progress progress() const;
  // The points finished since the last call, in the order they finished.
  std::vector<SweepPoint> take_finished();
  // The finished points as the CLI writes them (header_text, then row_text in point order).
  std::string csv_text() const;

 private:
  sweep::Sweep sweep_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;
  std::vector<std::optional<sweep::PointResult>> results_;  // by point index
  std::vector<SweepPoint> fresh_;                           // not yet taken
  sweep::Progress progress_;
  std::jthread thread_;  // last: started when the rest exists, joined first
};

}  // namespace vsa::workbench
