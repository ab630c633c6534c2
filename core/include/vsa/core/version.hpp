#pragma once
// The version of VSA Workbench (--version, Help → About, the man pages) and the paper it
// implements.
#include <string>
#include <string_view>

namespace vsa {

// "0.1.0", or "0.1.0 (git 4ab07c8-dirty)" when built from a checkout.
std::string_view version();

// "<program> <version>" and the paper: what every program's --version prints.
std::string version_text(std::string_view program);

// The paper the model and the controller come from.
std::string_view paper_citation();

}  // namespace vsa
