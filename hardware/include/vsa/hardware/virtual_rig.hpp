#pragma once
// The virtual rig: the rig core (hardware/rig: the firmware's handshake, telemetry, command
// watchdog, limits and faults, the on-rig control loop of protocol v2, the very code a rig runs)
// on the core plant (Eq. 1, RK4 at h = 1 µs) in real time, with optional injected latency, noise,
// dropped and corrupted frames. This wrapper adds only what is host-specific: the plant behind a
// virtual port, the transport, real-time pacing and lockstep. vsa-rig-sim wraps it; the tests run
// it in-process.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "vsa/control/velocity_estimator.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/transport.hpp"

namespace vsa::hw {

// Where the telemetry's θ̇ and θ̇_pm come from.
enum class RigVelocity {
  kPlant,      // the plant's (plus noise_rad_s): a drive that measures velocity; today's tests
  kEstimated,  // the rig core's estimate from the encoder counts: a rig with encoders only
};

struct RigOptions {
  unsigned telemetry_rate_hz = 1000;  // the host may ask for another rate in its Hello
  double h = 1e-6;                    // s, RK4 step of the plant
  double watchdog_s = 0.02;           // no command for this many s of rig time → zero torque
  double latency_s = 0.0;             // telemetry held back (rounded up to whole periods)
  // Gaussian noise on the measured angles and velocities, drawn from loop.seed; the draws restart
  // at each enable, so that a record from an enable on is the same however long the rig streamed
  // before it (a test's record does not change with the machine's load).
  double noise_rad = -1.0;            // angle noise σ; < 0 → the scenario's loop.noise_rad
  double noise_rad_s = -1.0;          // velocity noise σ; < 0 → the scenario's loop.noise_rad_s
  int encoder_bits = -1;              // < 0 → the scenario's loop.encoder_bits (0 = ideal)
  double torque_limit_Nm = 100.0;     // the drive never applies more; 0 = none
  double angle_limit_rad = 0.0;       // |θ| beyond → fault, zero torque; 0 = none
  double velocity_limit_rad_s = 0.0;  // |θ̇| beyond → fault, zero torque; 0 = none
  RigVelocity velocity = RigVelocity::kPlant;
  double velocity_cutoff_Hz = control::kDefaultVelocityCutoff_Hz;  // of the estimator (kEstimated)
  Impairments impairments{};                                       // applied to telemetry
  bool stream_before_hello = false;  // firmware that streams from power-up
  int realtime_priority = 0;         // SCHED_FIFO priority of the rig thread; 0 = normal
  // Hardware-in-the-loop lockstep: after each telemetry frame the plant waits (up to
  // lockstep_wait_s of wall time) for the host's command before it integrates the next period.
  // The loop is then exactly the simulation's sampled loop however loaded the machine is; off for
  // a real-time rig. A host that does not answer within lockstep_wait_s is let go: the rig runs
  // on in real time until its next command, so its own watchdog (watchdog_s of rig time) trips.
  bool lockstep = false;
  // Not watchdog_s: a 20 ms wall-time wait is what a user's machine under load (no SCHED_FIFO)
  // misses now and then, and each miss made the lockstep run differ from the simulation (seen in
  // 2 of 6 runs of vsa_sim_rig_virtual_log_contents as a non-root user under two CPU hogs). Nor
  // 1 s: the pty's kernel worker was traced delivering a frame 1.17 s late under that load, and
  // the rig let the host go, ran without its command and the run saturated (IdentifyOnRig.*).
  double lockstep_wait_s = 3.0;
};

struct RigStatus {
  bool running = false;
  bool connected = false;  // a Hello has been received
  bool enabled = false;    // torque is being applied
  double rig_time = 0.0;   // s
  double T_pm = 0.0;       // N·m, applied
  double theta = 0.0;      // rad
  std::uint8_t faults = 0;
  std::uint64_t commands = 0;  // valid commands received
  std::uint64_t telemetry_sent = 0;
  std::uint64_t watchdog_trips = 0;
  double last_command_time = 0.0;  // rig time of the last valid command
  double last_trip_time = 0.0;     // rig time of the last watchdog trip
  std::uint64_t overruns = 0;      // periods skipped: their tick would have been > ½ period late
  // Skipped periods the plant did not run through: the simulation was slower than real time for
  // two ticks in a row, so its clock fell behind the wall clock by these periods (a host sees a
  // rig clock that is slow). 0 on a machine that keeps up.
  std::uint64_t periods_behind_real_time = 0;
  double max_step_compute_s = 0.0;  // slowest tick's integration time
  // Lockstep: times the host did not answer within lockstep_wait_s and the rig ran on without
  // its command (0: the run is exactly the simulation's sampled loop).
  std::uint64_t lockstep_misses = 0;
  bool on_rig = false;              // the host switched the rig to its own control loop (v2)
  std::uint64_t control_steps = 0;  // on-rig control periods run
  std::string error;                // set when the port failed
  LinkCounters link{};
};

class VirtualRig {
 public:
  // Validates nothing beyond what PlantModel::make does; the scenario's plant, friction, gravity,
  // stiffness, disturbance and initial state are used, its controller is not.
  VirtualRig(const Scenario& scenario, std::unique_ptr<Transport> transport, RigOptions options);
  ~VirtualRig();
  VirtualRig(const VirtualRig&) = delete;
  VirtualRig& operator=(const VirtualRig&) = delete;

  void start();  // opens the transport and runs on its own thread
  void stop();   // zero torque, closes the transport, joins
  RigStatus status() const;
  // Closes the port from the rig's side (tests: the host must see it disappear).
  void close_port();
  // Stops answering: no telemetry, commands ignored (tests: the host watchdog must trip).
  void set_silent(bool silent) { silent_ = silent; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> silent_{false};
  std::thread thread_;
};

// The virtual rig in this process, running, joined to its host by a socket pair: what the GUI's
// "virtual rig" entry and `vsa-sim rig --virtual` use. The bytes are a serial port's (COBS
// frames, or SLCAN lines as from an adapter) without the tty layer, whose flush worker was traced
// holding a frame for up to 1.17 s on a loaded machine (docs/architecture.md, "A pty can hold a
// frame back"): lockstep's promise, exactly the sampled loop however loaded, holds only without
// it. The tty path is vsa-rig-sim's (a separate process on a pty) and VirtualRigOnPty's.
class VirtualRigInProcess {
 public:
  // slcan: the rig plays an SLCAN adapter and the host's end speaks to it at can_bitrate.
  VirtualRigInProcess(const Scenario& scenario, RigOptions options, bool slcan = false,
                      unsigned can_bitrate = 1000000);
  // The host's end of the link, once (null afterwards). Its describe() is kHostLinkName.
  std::unique_ptr<Transport> take_host_link() { return std::move(host_); }
  static constexpr const char* kHostLinkName = "an in-process socket";
  VirtualRig& rig() { return *rig_; }
  void stop() { rig_->stop(); }

 private:
  std::unique_ptr<Transport> host_;
  std::unique_ptr<VirtualRig> rig_;
};

// The virtual rig on its own pseudo-terminal, running: for a host in another process, and for the
// tests about a tty. Connect a bench loop to port() (serial framing, or SLCAN).
class VirtualRigOnPty {
 public:
  VirtualRigOnPty(const Scenario& scenario, RigOptions options, bool slcan = false);
  const std::string& port() const { return port_; }
  VirtualRig& rig() { return *rig_; }
  void stop() { rig_->stop(); }

 private:
  PtyPair pty_;
  std::string port_;
  std::unique_ptr<VirtualRig> rig_;
};

}  // namespace vsa::hw
