#pragma once
// CSV rows and JSON summaries of runs (used by vsa-sim and the GUI's export).
#include <deque>
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>
#include <string>
#include <utility>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

// Header row: [variant,] the open-loop columns, and the closed-loop ones when closed_loop.
void write_csv_header(std::ostream& out, bool closed_loop, bool with_variant);
void write_csv_rows(std::ostream& out, std::span<const Sample> samples, bool closed_loop,
                    const std::string& variant = {});

// Peaks, timing and (closed loop) the tracking and step metrics of one run.
nlohmann::json summarize(const Scenario& scenario, std::span<const Sample> samples);

// The same summary built one sample at a time, so that a run need not be held in memory: O(1)
// state, except a step reference's stationary error, which keeps (t, θ) of the run's last tenth.
// result() equals summarize() of the samples added, bit for bit.
class RunSummary {
 public:
  explicit RunSummary(const Scenario& scenario);
  void add(const Sample& s);
  nlohmann::json result() const;  // throws std::invalid_argument where summarize() does
  std::size_t samples() const { return n_; }

 private:
  struct Extreme {
    double hi = 0.0, t_hi = 0.0, lo = 0.0, t_lo = 0.0;
  };
  std::string name_;
  bool closed_ = false, step_ = false;
  double t_step_ = 0.0, initial_ = 0.0, target_ = 0.0;
  double skip_ = 0.0;
  std::size_t n_ = 0;
  double t_end_ = 0.0;
  Extreme peaks_[4];
  // Tracking (after skip_).
  double sum_e_ = 0.0, sum_o_ = 0.0, max_ref_ = 0.0, max_abs_e1_ = 0.0;
  std::size_t n_track_ = 0;
  double tv_ = 0.0, t0_chatter_ = -1.0, prev_t_ = 0.0, prev_T_pm_ = 0.0;
  // Step (from the step on).
  std::size_t n_step_ = 0;
  bool ever_out_ = false, pending_ = false;
  double t_after_out_ = 0.0, peak_ = 0.0;
  std::deque<std::pair<double, double>> tail_;  // (t, θ) that may still be in the last tenth
};

// Start-up transient skipped by the tracking metrics: 0.5 s, or a tenth of a shorter run.
double transient_skip_s(const Scenario& scenario);

}  // namespace vsa
