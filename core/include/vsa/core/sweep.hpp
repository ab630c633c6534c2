#pragma once
// The sweep engine (docs/sweeps.md): every point of a SweepSpec run as its own scenario (the base
// with the point's values set through the key registry), validated per point, on a pool of
// threads, the CSV rows handed over in point order whatever order the threads finish in.
#include <atomic>
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/core/sweep_spec.hpp"

namespace vsa::sweep {

// Part K of N (1 ≤ K ≤ N): the points whose index i has i % N == K − 1 (strided, so that a part of
// a grid gets cheap and expensive corners alike).
struct Shard {
  std::size_t k = 1;
  std::size_t n = 1;
  bool has(std::size_t i) const { return i % n == k - 1; }
  std::size_t count(std::size_t points) const;  // how many of `points` are in this part
};
// "K/N"; throws SpecError (0/3, 4/3, 1/0, not two integers).
Shard parse_shard(std::string_view text);

struct Sweep {
  Scenario base;
  SweepSpec spec;
  std::vector<std::string> metrics;  // names from metric_names(), checked by check_metrics
  // What the sweep is (its file, variant, overrides…, set by the caller; make_sweep adds the spec,
  // the metrics and the point count): the first line of every output, so that sweep-merge can
  // tell whether parts belong together.
  nlohmann::json description;
};
// Checks the metrics against the base and completes the description. Throws SpecError.
Sweep make_sweep(Scenario base, SweepSpec spec, std::vector<std::string> metrics,
                 nlohmann::json source);

// What one point gave: status "ok", "invalid: <reason naming the key>", "diverged" or
// "failed: <reason>"; the metrics' texts when ok, empty otherwise.
struct PointResult {
  std::string status;
  std::vector<std::string> metrics;
};
PointResult run_point(const Sweep& sweep, std::size_t i);

// The output's first lines: "# vsa-sim sweep {description}", for a part "# shard K/N", then the
// column header "point,<keys>,<metrics>,status".
std::string header_text(const Sweep& sweep, const std::optional<Shard>& part);
// One row: the point index, its values, the metrics and the status (quoted when it must be).
std::string row_text(const Sweep& sweep, std::size_t i, const PointResult& result);

struct Progress {
  std::size_t done = 0;
  std::size_t total = 0;
  std::size_t invalid = 0;
  std::size_t diverged = 0;  // "failed" points count here too
};
using RowSink = std::function<void(std::string_view row)>;
using ProgressSink = std::function<void(const Progress&)>;

// Runs the points of `part` (all of them without one) on `threads` threads (≥ 1), handing every
// row to `sink` in point order, from the calling thread. What the sink throws stops the workers and
// propagates. `progress` (optional) is called from the calling thread as rows come in.
void run_sweep(const Sweep& sweep, const std::optional<Shard>& part, unsigned threads,
               const RowSink& sink, const ProgressSink& progress = {});

// A finished point, handed over from the worker thread that ran it.
using PointSink = std::function<void(std::size_t i, PointResult result)>;

// Runs every point on `threads` threads (≥ 1) and hands each to `done` from its worker thread as it
// finishes, in any order (`done` must be thread-safe and not throw). Once `cancel` is true no
// further point starts; the points running then finish and are handed over. Returns when all
// workers are done.
void run_points(const Sweep& sweep, unsigned threads, const std::atomic<bool>& cancel,
                const PointSink& done);

}  // namespace vsa::sweep
