#pragma once
// The bench loop: runs a vsa::Controller against the rig over any Transport, on its own thread,
// paced by the rig's telemetry. The API is what the GUI needs: start / stop / arm / disarm /
// estop, live gains through a latest-value mailbox, every cycle out through a lock-free SPSC ring,
// and status / link-statistics snapshots.
//
//   vsa::hw::VirtualRigOnPty rig(scenario, {});                       // or a real port
//   vsa::hw::BenchConfig cfg;
//   cfg.reference = scenario.reference;
//   cfg.model = vsa::controller_model(scenario);
//   vsa::hw::BenchLoop bench(vsa::hw::make_serial_transport(rig.port(), 3'000'000),
//                            vsa::make_controller(scenario.controller, cfg.model), cfg);
//   vsa::hw::CsvLogger log("run.csv", {{"scenario", vsa::to_json(scenario)}});
//   bench.set_sink(&log);
//   bench.start();                       // handshake → kDisarmed
//   bench.arm();                         // → kArmed at the next telemetry frame
//   bench.set_gains(g);                  // from a slider, any thread
//   while (bench.pop_sample(s)) plot(s); // GUI timer
//   bench.estop();                       // button / key: zero torque now, latched
//   bench.stop(); log.close({...});
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vsa/core/controller.hpp"
#include "vsa/core/reference.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/transport.hpp"

namespace vsa::hw {

enum class BenchState : std::uint8_t {
  kStopped,     // not started, or stopped
  kConnecting,  // handshake in progress
  kDisarmed,    // telemetry flowing, zero torque commanded
  kArmed,       // the controller drives the rig
  kEStopped,    // e-stop latched: zero torque until clear_estop()
  kError,       // the link failed; stop() and start again
};

enum class DisarmReason : std::uint8_t {
  kNone,
  kUser,           // disarm()
  kWatchdog,       // no valid telemetry for watchdog_periods
  kEStop,          // estop()
  kAngleLimit,     // |θ| above the limit
  kVelocityLimit,  // |θ̇| above the limit
  kRigFault,       // the rig reported a fault or dropped its enable
  kController,     // the controller returned a non-finite command or threw
  kLinkError,      // the transport failed (port gone)
  kStopped,        // stop()
  kTelemetry,      // a frame no drive within the host's limits can produce (telemetry_check.hpp)
  kRigClock,       // rig time did not advance, jumped or ran ahead of the host's clock
  kStale,          // a backlog: frames older than the host watchdog period
  kSaturation,     // the command sat at the torque limit in most cycles of a window
  kSharedLink,     // another host's Command or Hello arrived: two hosts on one rig
};

std::string to_string(BenchState s);
std::string to_string(DisarmReason r);

// The host's own limits. They always apply: the limits a rig announces can only tighten them.
struct BenchLimits {
  double torque_Nm = 10.0;        // |T_pm| commanded is clamped to this; 0 < value ≤ 131 N·m
  double angle_rad = 3.5;         // |θ| beyond → disarm
  double velocity_rad_s = 100.0;  // |θ̇| beyond → disarm
};

// Sustained saturation while armed: the command at the torque limit in more than this fraction of
// the cycles of a window of this length (rig time) disarms.
inline constexpr double kSaturationWindowS = 0.25;
inline constexpr double kSaturationFraction = 0.5;
// Consecutive believed frames needed before an arm request takes effect.
inline constexpr int kArmAfterBelievedFrames = 10;
// An arm request that the rig's faults (or an unbelievable link) keep from being granted for this
// long, in rig time, is dropped with a message: the user presses Arm again.
inline constexpr double kArmRequestExpiry_s = 0.5;

// Where the pre-arm gain check (gain_check.hpp) stands.
enum class GainCheckState : std::uint8_t {
  kPending,     // simulating (starts at the handshake, with the rig's rate)
  kPassed,      // the sampled loop at the rig's rate holds
  kFailed,      // refused: arm() returns false
  kOverridden,  // not checked: allow_unverified_gains (an expert's override, logged)
};
std::string to_string(GainCheckState s);

enum class BenchPacing : std::uint8_t {
  kTelemetry,  // one command per telemetry frame (default: the rig sets the rate)
  kHostTimer,  // one command per period of a host timer, with the newest telemetry
};

struct BenchConfig {
  BenchPacing pacing = BenchPacing::kTelemetry;
  unsigned telemetry_rate_hz = 1000;  // asked for in the handshake
  int watchdog_periods = 10;          // host watchdog: no valid telemetry for this many periods
  double handshake_timeout_s = 2.0;
  BenchLimits limits{};
  Reference reference{};
  ControllerModel model{};  // nominal plant: K in the samples, the telemetry bounds
  // The scenario whose controller the loop runs: before arming, its sampled loop is simulated at
  // the rig's rate with the host's limits, and gains that diverge or saturate are refused.
  // Without one, arming is refused unless allow_unverified_gains is set.
  std::optional<Scenario> scenario{};
  bool allow_unverified_gains = false;  // an expert's override: arm without the check (logged)
  double max_rig_watchdog_s = 1.0;      // a rig whose own command watchdog is longer is refused
  std::size_t sample_ring = 1 << 16;    // capacity of the SPSC ring to the GUI
  int realtime_priority = 0;            // SCHED_FIFO priority of the control thread; 0 = normal
};

// One control cycle (one telemetry frame), as logged and plotted.
struct BenchSample {
  double host_time = 0.0;  // s since start()
  double rig_time = 0.0;   // s, rig clock
  double t = 0.0;          // s since arming (the reference's time); 0 while disarmed
  std::uint16_t seq = 0;
  double theta = 0.0, omega = 0.0, theta_pm = 0.0, omega_pm = 0.0;
  double theta_d = 0.0, e1 = 0.0, s1 = 0.0;
  double T_cmd = 0.0;   // N·m, commanded (after the limit)
  double T_meas = 0.0;  // N·m, what the rig reports applying
  double T_d_hat = 0.0;
  double K = 0.0;  // N·m/rad, nominal stiffness at this instant
  bool armed = false;
  bool saturated = false;
  std::uint8_t status = 0, faults = 0;
  double period_us = 0.0;   // since the previous telemetry
  double latency_us = 0.0;  // telemetry received → command written
  double rtt_us = 0.0;      // command written → telemetry that echoes it (0 if none this cycle)
};

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;  // µs
  std::uint64_t count = 0;
};

struct LinkStats {
  std::uint64_t telemetry = 0;     // valid telemetry frames used
  std::uint64_t commands = 0;      // commands sent
  std::uint64_t dropped = 0;       // telemetry sequence gaps (frames that never arrived)
  std::uint64_t out_of_order = 0;  // old or repeated sequence numbers (ignored)
  std::uint64_t crc_errors = 0;
  std::uint64_t rejected = 0;  // every rejected frame, CRC included
  std::uint64_t tx_dropped = 0;
  std::uint64_t missed_cycles = 0;  // nominal periods without telemetry (gaps > 1.5 periods)
  std::uint64_t refused = 0;        // decoded frames the host did not believe (range, clock)
  double loop_rate_hz = 0.0;        // telemetry frames per second over the run
  Percentiles period{};             // telemetry period
  Percentiles jitter{};             // |period − nominal|
  Percentiles latency{};            // telemetry in → command out
  Percentiles rtt{};                // command out → echo in
  LinkCounters counters{};
};

struct BenchStatus {
  BenchState state = BenchState::kStopped;
  DisarmReason reason = DisarmReason::kNone;  // why the last disarm happened
  std::string reason_text;                    // what that disarm said (with its numbers)
  std::string message;                        // the latest event, e.g. the port error
  BenchLimits limits{};                       // in force: the host's, tightened by the rig's
  double watchdog_s = 0.0;                    // host watchdog period in force
  GainCheckState gains = GainCheckState::kPending;
  std::string gains_verdict;  // the gain check's one line
  bool handshake = false;
  proto::RigInfo rig{};
  std::uint64_t cycles = 0;
  std::uint64_t gain_updates = 0;
  std::uint64_t samples_dropped = 0;  // the sample ring was full (nobody reading)
  bool realtime = false;              // the control thread runs SCHED_FIFO
  double host_time = 0.0;
  LinkStats link{};
};

// A live gain change that took effect (for the log's sidecar: a run is reproducible only with
// every gain it ran with).
struct GainChange {
  double host_time = 0.0;  // s since start()
  double rig_time = 0.0;   // s
  double t = 0.0;          // s since arming; 0 while disarmed
  ControllerGains gains{};
};

// Where each cycle goes besides the ring: the CSV logger implements it (wait-free push).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual bool push(const BenchSample& s) = 0;  // called on the control thread; must not block
};

class BenchLoop {
 public:
  BenchLoop(std::unique_ptr<Transport> transport, std::unique_ptr<Controller> controller,
            BenchConfig config);
  ~BenchLoop();
  BenchLoop(const BenchLoop&) = delete;
  BenchLoop& operator=(const BenchLoop&) = delete;

  void set_sink(SampleSink* sink);  // before start()
  // Opens the transport (throws TransportError) and starts the control thread and the handshake.
  // A BenchLoop runs once: to reconnect, make a new one (a second start() throws logic_error).
  void start();
  // Zero torque and disable to the rig, closes the port, joins. Idempotent.
  void stop();

  // Requests; they take effect on the control thread at the next cycle. arm() returns false if
  // the loop is not in kDisarmed (no handshake yet, e-stopped, error).
  bool arm();
  void disarm();
  void estop();                                  // zero torque now, latched
  void clear_estop();                            // back to kDisarmed
  void set_gains(const ControllerGains& gains);  // latest value wins
  void set_reference(const Reference& reference);

  // Single consumer (the GUI or a test): the next cycle, if any.
  bool pop_sample(BenchSample& out);
  BenchStatus status() const;
  BenchState state() const { return state_.load(); }
  // Every set_gains() that the controller accepted, in order.
  std::vector<GainChange> gain_history() const;

  // Blocks until state() is one of the wanted ones or the timeout passes; returns the state.
  BenchState wait_for(std::initializer_list<BenchState> wanted, double timeout_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<BenchState> state_{BenchState::kStopped};
  std::thread thread_;
  bool started_ = false;
};

}  // namespace vsa::hw
