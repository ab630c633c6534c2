#include "vsa/workbench/csv_export.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "vsa/core/report.hpp"

namespace vsa::workbench {

void write_csv(const std::filesystem::path& file, const std::vector<RunResult>& runs,
               bool closed_loop, double t0, double t1) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the file");
  const bool with_variant = runs.size() > 1;
  write_csv_header(out, closed_loop, with_variant);
  for (const RunResult& r : runs) {
    if (!r.samples.raw_available()) {
      throw std::runtime_error(file.string() + ": " + r.label + ": " + r.samples.error());
    }
    // Past t1: the first sample after it (t1 may be +inf).
    const std::size_t first = r.samples.lower_bound(t0);
    std::size_t last = r.samples.size();
    if (std::isfinite(t1)) last = r.samples.lower_bound(std::nextafter(t1, INFINITY));
    r.samples.for_each_piece(first, last, [&](std::span<const Sample> piece) {
      write_csv_rows(out, piece, closed_loop, with_variant ? r.label : std::string{});
    });
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace vsa::workbench
