#pragma once
// A log or a run read from a file to lay beside the runs (issue 16): a bench log (the CSV the
// bench writes: the rig's clock is its time, the torque the rig reports applying is T_pm, and its
// first armed row is the arm), its .mat export (one double vector per column, read with libmatio)
// or a `vsa-sim run` CSV (one log per variant in it). Columns are matched to vsa::Sample by name
// (kSampleColumns); the others are left out. A CSV's rows go into a TraceStore as they are read,
// so an hours-long bench log is never held whole (a .mat file is read whole, as matio reads it).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsa/workbench/trace_store.hpp"

namespace vsa::workbench {

struct ImportedLog {
  std::string label;                 // the file's name, with the variant's for a run CSV
  TraceStore samples;                // t on the file's own clock
  std::vector<std::string> columns;  // the Sample columns the file gave, in Sample's order
  std::optional<double> arm_t_s;     // a bench log's first armed row, on its clock
  bool bench_log = false;
};

// A log laid beside the study's runs, drawn at its own time + offset_s (s).
struct LogOverlay {
  ImportedLog log;
  double offset_s = 0.0;
  std::string file;      // the file it was read from, absolute (a session reads it again)
  std::size_t part = 0;  // its index among read_logs(file)
};

// The offset that puts the log's arm, or its first sample when it has none, at t = 0, where the
// runs start (their controller engages at t = 0).
double aligning_offset_s(const ImportedLog& log);

// Throws std::runtime_error naming the file and, for a bad row, its line (its row in a .mat
// file): not a MATLAB file, variables of other lengths or types, no header, no time
// column, no column of vsa::Sample besides the time, a field that is not a number, a row of
// another length than the header, a time that is not finite or goes back, no rows.
std::vector<ImportedLog> read_logs(const std::filesystem::path& file);

}  // namespace vsa::workbench
