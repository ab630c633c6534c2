#include "vsa/widgets/columns.hpp"

#include <array>

namespace vsa::widgets {

namespace {
const std::array<ColumnInfo, 18>& table() {
  static const std::array<ColumnInfo, 18> columns = {{
      {"t", &Sample::t, QStringLiteral("t"), QStringLiteral("s")},
      {"theta", &Sample::theta, QStringLiteral("θ"), QStringLiteral("rad")},
      {"omega", &Sample::omega, QStringLiteral("dθ/dt"), QStringLiteral("rad/s")},
      {"theta_pm", &Sample::theta_pm, QStringLiteral("θ_pm"), QStringLiteral("rad")},
      {"omega_pm", &Sample::omega_pm, QStringLiteral("dθ_pm/dt"), QStringLiteral("rad/s")},
      {"K", &Sample::K, QStringLiteral("K"), QStringLiteral("N·m/rad")},
      {"T_pm", &Sample::T_pm, QStringLiteral("T_pm"), QStringLiteral("N·m")},
      {"T_a", &Sample::T_a, QStringLiteral("T_a"), QStringLiteral("N·m")},
      {"T_vs", &Sample::T_vs, QStringLiteral("T_vs"), QStringLiteral("N·m")},
      {"T_f", &Sample::T_f, QStringLiteral("T_f"), QStringLiteral("N·m")},
      {"T_g", &Sample::T_g, QStringLiteral("T_g"), QStringLiteral("N·m")},
      {"T_d", &Sample::T_d, QStringLiteral("T_d"), QStringLiteral("N·m")},
      {"theta_d", &Sample::theta_d, QStringLiteral("θd"), QStringLiteral("rad")},
      {"e1", &Sample::e1, QStringLiteral("e1"), QStringLiteral("rad")},
      {"s1", &Sample::s1, QStringLiteral("s1"), QStringLiteral("rad/s")},
      {"T_d_hat", &Sample::T_d_hat, QStringLiteral("T_d est."), QStringLiteral("N·m")},
      {"T_a_star", &Sample::T_a_star, QStringLiteral("T_a*"), QStringLiteral("N·m")},
      {"theta1", &Sample::theta1, QStringLiteral("θ_1"), QStringLiteral("rad")},
  }};
  return columns;
}
}  // namespace

std::span<const ColumnInfo> all_columns() {
  return table();
}

const ColumnInfo* find_column(std::string_view name) {
  for (const ColumnInfo& c : table()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace vsa::widgets
