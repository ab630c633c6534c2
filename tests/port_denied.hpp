// A path this process is refused (EACCES), and the group the product should tell the user to
// join for it: shared by the port tests of the hardware and the bench panel's user-path tests.
#pragma once

#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>

namespace vsa::test {

// A path that open(O_RDWR) refuses with EACCES for this process, or "" if there is none. Not
// root: a file of mode 000 in `scratch`. Root passes mode 000 (CAP_DAC_OVERRIDE), but the kernel
// refuses to open a read-only sysfs attribute for writing to anyone.
inline std::string path_denied(const std::filesystem::path& scratch) {
  std::string path = "/sys/class/tty/tty0/dev";
  if (::geteuid() != 0) {
    path = (scratch / "mode000").string();
    std::ofstream(path).put('x');
    std::filesystem::permissions(path, std::filesystem::perms::none);
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd >= 0) {
    ::close(fd);
    return {};
  }
  return errno == EACCES ? path : std::string();
}

// The group that owns `path`, or dialout for a root-owned one: as root the refused path is a
// sysfs file of group root; as a user, a mode-000 file of the user's own group. (Run as a
// non-root user on 2026-12-17, two tests expected dialout there and were wrong, not the code.)
inline std::string group_to_join(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "dialout";
  const group* g = ::getgrgid(st.st_gid);
  const std::string owner = g == nullptr ? std::string() : g->gr_name;
  return owner.empty() || owner == "root" ? "dialout" : owner;
}

}  // namespace vsa::test
