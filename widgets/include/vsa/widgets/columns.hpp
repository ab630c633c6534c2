#pragma once
// What the plots and the CSV export know about each sample column: its member in vsa::Sample, the
// paper's symbol and the unit.
#include <QString>
#include <span>
#include <string_view>

#include "vsa/core/sample.hpp"

namespace vsa::widgets {

struct ColumnInfo {
  std::string_view name;  // CSV / study name, e.g. "theta_pm"
  double Sample::*member;
  QString symbol;  // paper notation, e.g. "θ_pm"
  QString unit;    // SI unit, e.g. "rad"
};

// Every column of vsa::Sample, in CSV order.
std::span<const ColumnInfo> all_columns();
// The column called `name`, or nullptr.
const ColumnInfo* find_column(std::string_view name);

}  // namespace vsa::widgets
