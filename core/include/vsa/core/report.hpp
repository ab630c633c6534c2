#pragma once
// CSV rows and JSON summaries of runs (used by vsa-sim and the GUI's export).
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>
#include <string>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

// Header row: [variant,] the open-loop columns, and the closed-loop ones when closed_loop.
void write_csv_header(std::ostream& out, bool closed_loop, bool with_variant);
void write_csv_rows(std::ostream& out, std::span<const Sample> samples, bool closed_loop,
                    const std::string& variant = {});

// Peaks, timing and (closed loop) the tracking and step metrics of one run.
nlohmann::json summarize(const Scenario& scenario, std::span<const Sample> samples);

// Start-up transient skipped by the tracking metrics: 0.5 s, or a tenth of a shorter run.
double transient_skip_s(const Scenario& scenario);

}  // namespace vsa
