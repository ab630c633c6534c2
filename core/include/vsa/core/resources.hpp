#pragma once
// Where the shipped studies, scenarios and lessons live.
#include <filesystem>

namespace vsa {

// $VSA_RESOURCE_DIR if set, else the source tree's resources/ (compiled in).
std::filesystem::path resource_dir();

}  // namespace vsa
