#include "vsa/hardware/pty.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "vsa/hardware/transport.hpp"

namespace vsa::hw {

PtyPair::PtyPair() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0) throw TransportError(std::string("posix_openpt: ") + std::strerror(errno));
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    const int e = errno;
    ::close(master_);
    throw TransportError(std::string("grantpt/unlockpt: ") + std::strerror(e));
  }
  char name[128];
  if (::ptsname_r(master_, name, sizeof name) != 0) {
    const int e = errno;
    ::close(master_);
    throw TransportError(std::string("ptsname: ") + std::strerror(e));
  }
  slave_path_ = name;
  slave_keepalive_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave_keepalive_ < 0) {
    const int e = errno;
    ::close(master_);
    throw TransportError("open " + slave_path_ + ": " + std::strerror(e));
  }
  make_raw(slave_keepalive_);
  make_raw(master_);
}

PtyPair::~PtyPair() {
  if (master_ >= 0) ::close(master_);
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
}

int PtyPair::release_master() {
  const int fd = master_;
  master_ = -1;
  return fd;
}

void PtyPair::close_master() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
  // Without the keep-alive the slave side sees a hang-up (EIO) on its next read.
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
  slave_keepalive_ = -1;
}

}  // namespace vsa::hw
