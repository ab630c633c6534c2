#pragma once
// Pseudo-terminal pair for the virtual rig and the tests: the rig owns the master side, the host
// opens slave_path() as if it were a USB serial adapter.
#include <string>

namespace vsa::hw {

class PtyPair {
 public:
  // Creates a pty in raw mode. The pair also holds the slave open so that the master neither
  // fails with EIO before the host connects nor after it disconnects. Throws TransportError.
  PtyPair();
  ~PtyPair();
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  int master_fd() const { return master_; }
  // Hands the master over (e.g. to make_fd_transport); the pair no longer closes it.
  int release_master();
  // Closes the master: the host's next read fails as if the USB adapter had been unplugged.
  void close_master();

 private:
  int master_ = -1;
  int slave_keepalive_ = -1;
  std::string slave_path_;
};

}  // namespace vsa::hw
