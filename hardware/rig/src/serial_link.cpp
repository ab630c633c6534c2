#include "vsa/rig/serial_link.hpp"

namespace vsa::rig {

void SerialLink::poll() {
  // A bounded drain: a flood of bytes must not starve the telemetry schedule below.
  constexpr int kMaxChunks = 8;
  std::uint8_t buf[64];
  for (int i = 0; i < kMaxChunks; ++i) {
    const std::size_t n = port_.read_bytes(buf, sizeof buf);
    if (n == 0) break;
    decoder_.feed(buf, n, [this](const proto::Message& m) { core_.handle(m); });
    if (n < sizeof buf) break;
  }
  core_.service();
}

}  // namespace vsa::rig
