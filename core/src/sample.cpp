#include "vsa/core/sample.hpp"

#include <stdexcept>
#include <string>

namespace vsa {

double column(const Sample& s, std::string_view name) {
  struct Entry {
    std::string_view name;
    double Sample::*field;
  };
  static constexpr Entry kColumns[] = {{"t", &Sample::t},
                                       {"theta", &Sample::theta},
                                       {"omega", &Sample::omega},
                                       {"theta_pm", &Sample::theta_pm},
                                       {"omega_pm", &Sample::omega_pm},
                                       {"K", &Sample::K},
                                       {"T_pm", &Sample::T_pm},
                                       {"T_a", &Sample::T_a},
                                       {"T_vs", &Sample::T_vs},
                                       {"T_f", &Sample::T_f},
                                       {"T_g", &Sample::T_g},
                                       {"T_d", &Sample::T_d},
                                       {"theta_d", &Sample::theta_d},
                                       {"e1", &Sample::e1},
                                       {"s1", &Sample::s1},
                                       {"T_d_hat", &Sample::T_d_hat},
                                       {"T_a_star", &Sample::T_a_star},
                                       {"theta1", &Sample::theta1}};
  for (const Entry& e : kColumns) {
    if (e.name == name) return s.*(e.field);
  }
  throw std::invalid_argument("unknown column '" + std::string(name) + "'");
}

}  // namespace vsa
