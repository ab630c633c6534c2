#pragma once
// The hardware behind the rig core (issue 12): the few functions a board's port implements. The
// core calls them; it never touches a register, a timer or an interrupt itself.
//
// An abstract class rather than a struct of function pointers or a template parameter: one
// compiled core (the object files CI checks for heap and exception symbols) serves the virtual
// rig, the unit tests' fake port and firmware; virtual calls need no RTTI, and the protected,
// non-virtual destructor keeps operator delete out of the vtables.
#include <cstddef>
#include <cstdint>

#include "vsa/hardware/protocol.hpp"

namespace vsa::rig {

// One sample of both encoders, taken at the moment read_encoders() is called.
struct EncoderSample {
  std::int64_t theta_counts = 0;     // load angle θ, counts from the zero set at power-up
  std::int64_t theta_pm_counts = 0;  // position-motor angle θ_pm, counts (multi-turn)
  bool ok = true;                    // false: the encoder reported an error → encoder fault
  // A drive that measures θ̇ itself (a tachometer, a servo drive's velocity output, the virtual
  // rig's ideal plant velocity) sets has_velocity; otherwise the core estimates θ̇ from counts.
  bool has_velocity = false;
  double omega_rad_s = 0.0;     // θ̇, rad/s, read only with has_velocity
  double omega_pm_rad_s = 0.0;  // θ̇_pm, rad/s, read only with has_velocity
};

class RigPort {
 public:
  // Both encoders now; a few µs at most (it runs once per telemetry period).
  virtual EncoderSample read_encoders() = 0;
  // Torque setpoints for the drives, N·m, already clamped by the core: T_pm for the position
  // motor, T_sm for the stiffness motor. Called whenever either changes (a command, a disable, a
  // fault); zero means zero current. Must take effect within a period and must not block.
  virtual void apply_torque(double T_pm_Nm, double T_sm_Nm) = 0;
  // A free-running microsecond clock (wraps at 2^32 µs ≈ 71.6 min; the core handles the wrap).
  // Every time stamp, the telemetry schedule and the watchdog's periods come from it.
  virtual std::uint32_t now_us() = 0;
  // The link layer: one message for the host, sent without blocking (a full buffer drops it).
  virtual void send(const proto::Message& m) = 0;

 protected:
  RigPort() = default;
  RigPort(const RigPort&) = default;
  RigPort& operator=(const RigPort&) = default;
  ~RigPort() = default;
};

// A port on a byte stream (UART, USB CDC): messages become COBS frames (docs/protocol.md,
// "Serial framing"); the port implements only the two byte functions. SerialLink reads.
class SerialRigPort : public RigPort {
 public:
  // Queues all n bytes (one whole frame) for transmission without blocking, or none of them and
  // returns false when the transmit buffer cannot take them whole: a torn frame would cost the
  // host the next frame too.
  virtual bool write_bytes(const std::uint8_t* data, std::size_t n) = 0;
  // Copies up to cap received bytes into out without blocking; returns how many.
  virtual std::size_t read_bytes(std::uint8_t* out, std::size_t cap) = 0;

  // Frames m and writes it; a frame write_bytes refused is counted, not retried. Inline, so
  // that the class has no key function: its vtable and (for a port built with RTTI, as on the
  // host) its typeinfo are emitted where a port is defined, not in the core built without RTTI.
  void send(const proto::Message& m) final {
    std::uint8_t frame[proto::kMaxWireFrame];
    const std::size_t n = proto::encode_frame(m, frame, sizeof frame);
    if (n == 0 || !write_bytes(frame, n)) ++frames_dropped_;
  }
  std::uint32_t frames_dropped() const { return frames_dropped_; }

 protected:
  SerialRigPort() = default;
  SerialRigPort(const SerialRigPort&) = default;
  SerialRigPort& operator=(const SerialRigPort&) = default;
  ~SerialRigPort() = default;

 private:
  std::uint32_t frames_dropped_ = 0;
};

}  // namespace vsa::rig
