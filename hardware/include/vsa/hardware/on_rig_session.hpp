#pragma once
// The host's side of the on-rig loop (protocol version 2, docs/protocol.md "The host's on-rig
// session"): the handshake that negotiates version 2, the uploads and their Acks, arming, the
// heartbeats, the Samples (checked, then out through a SampleSink and an SPSC ring in the bench
// log's columns), live gain uploads and the disarm. It runs on its own thread; every call below is
// safe from any one other thread (the GUI's or the CLI's). The host believes nothing: a sample out
// of the host's limits, a rig clock that freezes or is inconsistent with the frame sequence, a
// silent rig, a rig fault or a rig that disarms or arms on its own each disarm the rig and latch
// kFailed with the reason.
//
//   vsa::hw::OnRigSession s(vsa::hw::make_serial_transport(port, 3'000'000), scenario, {});
//   s.set_sink(&csv_logger);
//   s.start();                                         // Hello v2, Mode, Gains, Reference,
//   Stiffness s.wait_for({OnRigState::kReady, OnRigState::kFailed}, 5.0); s.arm(); // → kArmed when
//   the rig's Samples say so auto a = s.upload_gains(g);                        // a.accepted,
//   a.text: the rig's Ack s.stop();                                          // disarm, close
#include <atomic>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <thread>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/on_rig.hpp"
#include "vsa/hardware/transport.hpp"

namespace vsa::hw {

enum class OnRigState : std::uint8_t {
  kStopped,     // not started, or stopped
  kConnecting,  // Hello sent, waiting for RigInfo
  kUploading,   // Mode, Gains, Reference, Stiffness sent one by one, each waiting for its Ack
  kReady,       // everything accepted, the rig's loop disarmed (zero torque): arm() may run
  kArmed,       // the rig's Samples say its loop drives
  kFailed,      // latched: why in status().reason; the rig was sent a disarm. stop() and start anew
};
std::string to_string(OnRigState s);

struct OnRigConfig {
  OnRigSettings settings{};  // control rate, decimation, the rig's heartbeat timeout
  // The host's limits, tightened by the rig's RigInfo: the Gains' torque limit is never above the
  // host's, and a sample beyond any of them disarms.
  BenchLimits limits{};
  double handshake_timeout_s = 2.0;  // Hello v2 unanswered for half of it → Hello v1
  double ack_timeout_s = 2.0;        // each upload's Ack, the arming, a live gain upload
  // No believed Samples for this long of host time while the host itself ran → the rig is frozen.
  double silence_timeout_s = 0.25;
  // Off only to test the rig's own refusal: gains then go to the rig without the host's check.
  bool host_gain_check = true;
  std::size_t sample_ring = 1 << 16;  // capacity of the SPSC ring to the GUI
  // SCHED_FIFO priority of the session's thread (0 = off; needs the right to it, e.g. root or
  // rtprio in limits.conf): at 10 kHz the rig sends 2 500 frames a second, and a reader starved
  // for tens of ms by a busy machine loses frames once the port's buffer is full.
  int realtime_priority = 0;
};

// The rig's answer to one upload, or why it never reached the rig.
struct OnRigAck {
  bool accepted = false;
  std::string text;  // ack_text(), or "refused by the host: …", or "no Ack within 2 s"
};

struct OnRigStats {
  std::uint64_t frames = 0;        // Samples frames believed
  std::uint64_t samples = 0;       // samples handed out (two per frame)
  std::uint64_t gaps = 0;          // frames missing from the sequence (dropped on the link)
  std::uint64_t out_of_order = 0;  // repeated or old sequence numbers (ignored)
  std::uint64_t heartbeats = 0;    // sent
  std::uint64_t host_stalls = 0;   // the host's own timer was late (the process did not run)
  std::uint64_t sink_dropped = 0;  // the sink or the ring was full
  double rig_time_s = 0.0;         // the newest sample's rig time (unwrapped)
  double loop_time_s = 0.0;        // the newest armed sample's t
};

struct OnRigStatus {
  OnRigState state = OnRigState::kStopped;
  std::string reason;    // why kFailed (or the last disarm), with its numbers
  std::string last_ack;  // the text of the newest Ack (or upload refusal)
  proto::RigInfo rig{};
  BenchLimits limits{};     // in force: the host's, tightened by the rig's
  ControllerGains gains{};  // the gains the rig runs (the last accepted upload)
  double heartbeat_period_s = 0.0;
  OnRigStats stats{};
  LinkCounters link{};
};

class OnRigSession {
 public:
  // Computes the uploads (on_rig_uploads: throws std::invalid_argument for gains, a reference or
  // a stiffness that cannot travel, or settings out of range).
  OnRigSession(std::unique_ptr<Transport> transport, const Scenario& scenario, OnRigConfig config);
  ~OnRigSession();  // stop()
  OnRigSession(const OnRigSession&) = delete;
  OnRigSession& operator=(const OnRigSession&) = delete;

  void set_sink(SampleSink* sink);  // before start(); called on the session's thread
  // Opens the transport (throws TransportError), starts the thread, the handshake and the uploads.
  // Once: a second start() throws std::logic_error.
  void start();
  // A disarm to the rig if its loop ran, then closes the port and joins. Idempotent.
  void stop();

  // kReady → arms the rig's loop (false in any other state). kArmed follows when the rig's
  // Samples say so, kFailed when they do not within ack_timeout_s.
  bool arm();
  // The rig's loop to zero torque; kArmed → kReady.
  void disarm();
  // Checks `gains` as the host does (validate_gains; the torque limit capped at the host's),
  // sends them and waits (at most ack_timeout_s) for the rig's Ack. Rejected: the gains in force
  // stay. Blocks the caller; kReady or kArmed only.
  OnRigAck upload_gains(const ControllerGains& gains);

  // Single consumer (the GUI or a test): the next sample, if any.
  bool pop_sample(BenchSample& out);
  OnRigStatus status() const;
  OnRigState state() const { return state_.load(); }
  // Blocks until state() is one of `wanted` or `timeout_s` passes; returns the state.
  OnRigState wait_for(std::initializer_list<OnRigState> wanted, double timeout_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<OnRigState> state_{OnRigState::kStopped};
  std::thread thread_;
  bool started_ = false;
};

}  // namespace vsa::hw
