#pragma once
// One output row of a run: the CSV columns and what the plots draw.
#include <array>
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

inline constexpr std::array<std::string_view, 12> kOpenLoopColumns = {
    "t", "theta", "omega", "theta_pm", "omega_pm", "K", "T_pm", "T_a", "T_vs", "T_f", "T_g", "T_d"};
inline constexpr std::array<std::string_view, 5> kClosedLoopColumns = {"theta_d", "e1", "s1",
                                                                       "T_d_hat", "T_a_star"};

// The value of a named column (any of the names above, or "theta1"); throws on an unknown name.
double column(const Sample& s, std::string_view name);

}  // namespace vsa
