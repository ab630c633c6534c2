#pragma once
// Where the shipped studies, scenarios and lessons live, and the user guide.
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace vsa {

// No resource folder was found; what() names every place tried.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The places resource_dir() looks at, in its order.
struct ResourcePlaces {
  std::optional<std::filesystem::path> env;  // $VSA_RESOURCE_DIR (set and not empty)
  std::filesystem::path executable;          // the running program
  std::filesystem::path source;              // the source tree's resources/ (compiled in)
  std::filesystem::path build;               // the build tree the program was built in
};

// $VSA_RESOURCE_DIR when set (it must be a folder); else <executable>/../share/vsa-workbench, the
// installed layout; else, for a program that still lives in its build tree, the source tree's
// resources/. An installed program never falls back on the source tree, so a broken install
// shows at once. Throws ResourceError naming the places tried.
std::filesystem::path find_resource_dir(const ResourcePlaces& places);

// find_resource_dir() for this process (/proc/self/exe and the compiled-in trees).
std::filesystem::path resource_dir();

// docs/user-guide.md: share/doc/vsa-workbench/ next to an installed resource folder, else the
// source tree's docs/. Throws ResourceError naming both places.
std::filesystem::path user_guide_path();

}  // namespace vsa
