#include "vsa/workbench/csv_export.hpp"

#include <algorithm>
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
    const auto first = std::lower_bound(r.samples.begin(), r.samples.end(), t0,
                                        [](const Sample& s, double t) { return s.t < t; });
    const auto last = std::upper_bound(first, r.samples.end(), t1,
                                       [](double t, const Sample& s) { return t < s.t; });
    write_csv_rows(out, std::span<const Sample>(first, last), closed_loop,
                   with_variant ? r.label : std::string{});
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace vsa::workbench
