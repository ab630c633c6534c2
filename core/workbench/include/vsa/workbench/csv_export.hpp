#pragma once
// CSV export of runs, in the columns of `vsa-sim run --out` (a variant column when several runs).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "vsa/workbench/run_result.hpp"

namespace vsa::workbench {

// Samples with t in [t0, t1] of every run; throws std::runtime_error when the file can't be
// written.
void write_csv(const std::filesystem::path& file, const std::vector<RunResult>& runs,
               bool closed_loop, double t0 = -std::numeric_limits<double>::infinity(),
               double t1 = std::numeric_limits<double>::infinity());

}  // namespace vsa::workbench
