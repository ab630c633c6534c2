#include "variant_choice.hpp"

#include <stdexcept>

namespace vsa::cli {

std::size_t choose_variant(const Study& study, const std::optional<std::size_t>& variant,
                           const std::string& file) {
  if (variant) {
    if (*variant >= study.variants.size()) {
      throw std::runtime_error("--variant " + std::to_string(*variant) + ": " + file + " has " +
                               std::to_string(study.variants.size()) +
                               " variant(s), numbered from 0");
    }
    return *variant;
  }
  if (study.variants.size() > 1) {
    std::string labels;
    for (std::size_t v = 0; v < study.variants.size(); ++v) {
      labels += "\n  " + std::to_string(v) + ": " + study.variants[v].label;
    }
    throw std::runtime_error(file + " is a study of " + std::to_string(study.variants.size()) +
                             " variants: choose one with --variant N" + labels);
  }
  return 0;
}

}  // namespace vsa::cli
