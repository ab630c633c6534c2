#pragma once
// A rig core on a byte stream: the main loop's poll() hands the core every valid frame the port
// received, then runs the periods that are due. Freestanding like the core.
#include "vsa/hardware/protocol.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/rig_port.hpp"

namespace vsa::rig {

class SerialLink {
 public:
  SerialLink(RigCore& core, SerialRigPort& port) : core_(core), port_(port) {}

  // Call as often as the main loop can (at least a few times per telemetry period).
  void poll();
  // Received frames: ok and every rejection by cause (docs/protocol.md).
  const proto::DecodeCounters& rx_counters() const { return decoder_.counters(); }

 private:
  RigCore& core_;
  SerialRigPort& port_;
  proto::StreamDecoder<> decoder_;
};

}  // namespace vsa::rig
