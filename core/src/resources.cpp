#include "vsa/core/resources.hpp"

#include <cstdlib>

namespace vsa {

std::filesystem::path resource_dir() {
  if (const char* env = std::getenv("VSA_RESOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return VSA_RESOURCE_DIR;
}

}  // namespace vsa
