#pragma once
// The paper's Table 2 (Section 4.3): step response of LMIDOB+SMC and SMC at constant and at
// variable stiffness, in the order of the variants of resources/studies/table2_step_response.json.
#include <array>

namespace vsa {

struct PaperStepRow {
  const char* condition;        // as the study's variant label
  double response_time_s;       // s, 2 % band
  double stationary_error_pct;  // % of the step
  double overshoot_pct;         // % of the step
};

inline constexpr std::array<PaperStepRow, 4> kPaperTable2 = {{
    {"constant stiffness, LMIDOB+SMC", 0.00415, 0.06, 1.55},
    {"constant stiffness, SMC", 0.00415, 0.07, 1.6},
    {"variable stiffness, LMIDOB+SMC", 0.00415, 0.065, 1.55},
    {"variable stiffness, SMC", 0.00415, 0.08, 1.6},
}};

}  // namespace vsa
