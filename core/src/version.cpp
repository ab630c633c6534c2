#include "vsa/core/version.hpp"

#include "build_info.hpp"

namespace vsa {

std::string_view version() {
  return build_info::version();
}

std::string version_text(std::string_view program) {
  std::string text(program);
  text += ' ';
  text += version();
  text += "\nImplements: ";
  text += paper_citation();
  return text;
}

std::string_view paper_citation() {
  return "Z. Yang, X. Li, J. Xu, R. Chen and H. Yang, \"Study of Dynamic Performance and "
         "Control Strategy of Variable Stiffness Actuator System Based on Two-Inertial-System\", "
         "Mathematics, 2023.";
}

}  // namespace vsa
