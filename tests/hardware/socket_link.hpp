#pragma once
// Both ends of a link between a virtual rig and its host in one test process, over an AF_UNIX
// stream socket pair: the codec and the transport are a serial port's, without the tty layer.
// Under load a pty's kernel worker was traced starting a frame's delivery 1.17 s after the write
// (docs/architecture.md, "A pty can hold a frame back"); the tests that are about the host's or
// the rig's logic use this, the tests about a tty keep a pty.
#include <sys/socket.h>

#include <csignal>
#include <memory>
#include <stdexcept>
#include <utility>

#include "vsa/hardware/transport.hpp"

namespace vsa::test {

struct SocketLink {
  std::unique_ptr<vsa::hw::Transport> rig, host;
};

inline SocketLink socket_link() {
  // A write to a socket whose peer has closed (the teardown) raises SIGPIPE, which would end the
  // test process; on a pty, like a serial port, it fails with EIO.
  ::signal(SIGPIPE, SIG_IGN);
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) throw std::runtime_error("socketpair");
  return {vsa::hw::make_fd_transport(sv[0], "virtual-rig"),
          vsa::hw::make_fd_transport(sv[1], "host")};
}

}  // namespace vsa::test
