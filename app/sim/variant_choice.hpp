#pragma once
// The one variant a subcommand works on (sweep, bode): the study's only one, or --variant.
#include <cstddef>
#include <optional>
#include <string>

#include "vsa/core/scenario.hpp"

namespace vsa::cli {

// Throws std::runtime_error for a --variant out of range, or for a study of several variants
// without --variant (listing them). `file` names the study in the message.
std::size_t choose_variant(const Study& study, const std::optional<std::size_t>& variant,
                           const std::string& file);

}  // namespace vsa::cli
