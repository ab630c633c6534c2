#pragma once
// Scratch file names for the tests: unique to this process and this moment. A name from the pid
// alone collides with a file left in /tmp by an earlier run (as root, say) of a process that got
// the same pid; in the sticky /tmp, with protected_regular, a user may not even open it (EPERM).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>

namespace vsa::test {

// temp_directory_path()/"<stem>_<pid>_<ns>_<n><ext>"; nothing is created.
inline std::filesystem::path unique_temp(const std::string& stem, const std::string& ext = "") {
  static std::atomic<unsigned> counter{0};
  const auto ns = std::chrono::system_clock::now().time_since_epoch().count();
  return std::filesystem::temp_directory_path() /
         (stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(ns) + "_" +
          std::to_string(counter++) + ext);
}

}  // namespace vsa::test
