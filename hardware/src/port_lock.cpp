#include "vsa/hardware/port_lock.hpp"

#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vsa/hardware/transport.hpp"

namespace vsa::hw {

std::string port_holders(const std::string& device) {
  struct stat dev {};
  if (::stat(device.c_str(), &dev) != 0) return {};
  namespace fs = std::filesystem;
  std::string out;
  std::error_code ec;
  const std::string self = std::to_string(::getpid());
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    bool holds = false;
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      struct stat st {};
      if (::stat(fd.path().c_str(), &st) == 0 && st.st_rdev == dev.st_rdev &&
          st.st_ino == dev.st_ino) {
        holds = true;
        break;
      }
    }
    if (!holds) continue;
    std::string comm;
    std::ifstream(proc.path() / "comm") >> comm;
    if (!out.empty()) out += ", ";
    out += "pid " + pid + (pid == self ? " (this process" : " (" + comm) + ")";
  }
  return out;
}

void throw_port_in_use(const std::string& device) {
  const std::string who = port_holders(device);
  throw TransportError(device + " is in use by another host" +
                       (who.empty() ? std::string() : " (" + who + ")") +
                       ": one host per rig; close the other first");
}

namespace {

// A Unix 98 pseudo-terminal slave (/dev/pts/N): majors 136-143 (the kernel's devices.txt).
bool is_pty_slave(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) return false;
  const unsigned m = major(st.st_rdev);
  return m >= 136 && m <= 143;
}

}  // namespace

void lock_port_exclusively(int fd, const std::string& device) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err == EWOULDBLOCK) throw_port_in_use(device);
    throw TransportError("cannot lock " + device + ": " + std::strerror(err));
  }
  // Refuses later open(2)s of the tty by other (non-root) processes while we hold it. Not on a
  // pty: TIOCEXCL lasts until the tty's last close, and the virtual rig keeps its pty's slave open
  // (so that its master does not fail between hosts), so a host that died would lock every later
  // non-root host out of the rig (found running the tests as a user on 2026-12-17). The flock,
  // which the kernel drops with the dead host, still refuses a second host there.
  if (!is_pty_slave(fd)) ::ioctl(fd, TIOCEXCL);
}

}  // namespace vsa::hw
