#include "vsa/core/resources.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "build_info.hpp"

namespace vsa {

namespace fs = std::filesystem;

namespace {

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool inside(const fs::path& file, const fs::path& dir) {
  std::error_code ea, eb;
  const fs::path f = fs::weakly_canonical(file, ea);
  const fs::path d = fs::weakly_canonical(dir, eb);
  if (ea || eb || d.empty()) return false;
  const fs::path rel = f.lexically_relative(d);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

fs::path find_resource_dir(const ResourcePlaces& places) {
  if (places.env) {
    if (is_dir(*places.env)) return *places.env;
    throw ResourceError("VSA_RESOURCE_DIR=" + places.env->string() +
                        " is not a folder (it should hold studies/ and lessons/)");
  }
  const fs::path installed =
      (places.executable.parent_path() / ".." / "share" / "vsa-workbench").lexically_normal();
  if (is_dir(installed)) return installed;
  std::string tried = installed.string() + " (next to " + places.executable.string() + ")";
  if (inside(places.executable, places.build)) {
    if (is_dir(places.source)) return places.source;
    tried += ", " + places.source.string() + " (the source tree)";
  }
  throw ResourceError("no resource folder (studies/, lessons/) found: tried " + tried +
                      "; reinstall VSA Workbench or set VSA_RESOURCE_DIR to that folder");
}

fs::path resource_dir() {
  ResourcePlaces places;
  if (const char* env = std::getenv("VSA_RESOURCE_DIR"); env != nullptr && *env != '\0') {
    places.env = env;
  }
  std::error_code ec;
  places.executable = fs::read_symlink("/proc/self/exe", ec);
  places.source = VSA_RESOURCE_DIR;
  places.build = build_info::build_dir();
  return find_resource_dir(places);
}

fs::path user_guide_path() {
  const fs::path res = resource_dir();
  const fs::path installed =
      (res / ".." / "doc" / "vsa-workbench" / "user-guide.md").lexically_normal();
  const fs::path source = (res / ".." / "docs" / "user-guide.md").lexically_normal();
  for (const fs::path& p : {installed, source}) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  throw ResourceError("user guide not found: tried " + installed.string() + ", " + source.string());
}

}  // namespace vsa
