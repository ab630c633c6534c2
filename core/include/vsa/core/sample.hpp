#pragma once
// One output row of a run: the CSV columns and what the plots draw. Each column is declared once,
// in kSampleColumns: its name, member, the paper's symbol, unit and doc. The CSV header and rows,
// the plots' axis labels, study validation and the column table of docs/scenarios.md come from it.
#include <span>
#include <string>
#include <string_view>

namespace vsa {

struct Sample {
  double t = 0.0;         // s
  double theta = 0.0;     // rad
  double omega = 0.0;     // rad/s
  double theta_pm = 0.0;  // rad
  double omega_pm = 0.0;  // rad/s
  double K = 0.0;         // N·m/rad
  double T_pm = 0.0;      // N·m
  double T_a = 0.0;       // N·m
  double T_vs = 0.0;      // N·m
  double T_f = 0.0;       // N·m
  double T_g = 0.0;       // N·m
  double T_d = 0.0;       // N·m
  // Closed loop only (zero in open loop).
  double theta_d = 0.0;   // rad
  double e1 = 0.0;        // rad
  double s1 = 0.0;        // rad/s
  double T_d_hat = 0.0;   // N·m
  double T_a_star = 0.0;  // N·m
  double theta1 = 0.0;    // rad, stiffness-chain angle
};

// Which rows of the CSV carry a column.
enum class ColumnUse {
  kAlways,      // every run
  kClosedLoop,  // when any variant is closed loop
  kPlotOnly,    // plots and studies, not the CSV
};

struct SampleColumn {
  std::string_view name;  // CSV and study name, e.g. "theta_pm"
  double Sample::*member;
  std::string_view symbol;  // the paper's notation, UTF-8, e.g. "θ_pm"
  std::string_view unit;    // SI unit
  std::string_view doc;     // one line
  ColumnUse use;
};

// Every column of Sample, in CSV order.
inline constexpr SampleColumn kSampleColumns[] = {
    {"t", &Sample::t, "t", "s", "time", ColumnUse::kAlways},
    {"theta", &Sample::theta, "θ", "rad", "load angle", ColumnUse::kAlways},
    {"omega", &Sample::omega, "dθ/dt", "rad/s", "load velocity", ColumnUse::kAlways},
    {"theta_pm", &Sample::theta_pm, "θ_pm", "rad", "position-motor angle", ColumnUse::kAlways},
    {"omega_pm", &Sample::omega_pm, "dθ_pm/dt", "rad/s", "position-motor velocity",
     ColumnUse::kAlways},
    {"K", &Sample::K, "K", "N·m/rad", "stiffness of the mechanism", ColumnUse::kAlways},
    {"T_pm", &Sample::T_pm, "T_pm", "N·m", "position-motor torque", ColumnUse::kAlways},
    {"T_a", &Sample::T_a, "T_a", "N·m", "transmission torque K_a(θ_pm − θ) + C_a(θ̇_pm − θ̇) (Eq. 1)",
     ColumnUse::kAlways},
    {"T_vs", &Sample::T_vs, "T_vs", "N·m", "elastic torque of the mechanism ∫K dθ (Eq. 1)",
     ColumnUse::kAlways},
    {"T_f", &Sample::T_f, "T_f", "N·m", "LuGre friction torque T_f1 (Eq. 3)", ColumnUse::kAlways},
    {"T_g", &Sample::T_g, "T_g", "N·m", "gravity torque m·g·L1·sin θ", ColumnUse::kAlways},
    {"T_d", &Sample::T_d, "T_d", "N·m", "load disturbance T_dd + T_f1", ColumnUse::kAlways},
    {"theta_d", &Sample::theta_d, "θd", "rad", "reference angle", ColumnUse::kClosedLoop},
    {"e1", &Sample::e1, "e1", "rad", "tracking error θ − θd (Eq. 21)", ColumnUse::kClosedLoop},
    {"s1", &Sample::s1, "s1", "rad/s", "sliding variable ė1 + k_p1·e1 (Eq. 21)",
     ColumnUse::kClosedLoop},
    {"T_d_hat", &Sample::T_d_hat, "T_d est.", "N·m", "observer's disturbance estimate (Eq. 10)",
     ColumnUse::kClosedLoop},
    {"T_a_star", &Sample::T_a_star, "T_a*", "N·m", "desired transmission torque (Eq. 24)",
     ColumnUse::kClosedLoop},
    {"theta1", &Sample::theta1, "θ_1", "rad", "stiffness-chain angle", ColumnUse::kPlotOnly},
};

// The column called `name`, or nullptr.
const SampleColumn* find_sample_column(std::string_view name);
// The value of a named column; throws std::invalid_argument on an unknown name.
double column(const Sample& s, std::string_view name);
// The column table of docs/scenarios.md (a test checks the docs against it).
std::string columns_markdown();

}  // namespace vsa
