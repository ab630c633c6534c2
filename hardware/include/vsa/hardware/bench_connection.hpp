#pragma once
// One bench connection, from connect to disconnect: the in-process virtual rig (if chosen), the
// transport (serial ports locked: port_lock.hpp), the controller — the host's BenchLoop with the
// law-switching BenchController, or (on_rig) an OnRigSession whose controller runs on the rig —
// the log sink and the logger with its sidecar. The one setup `vsa-sim rig` and
// the GUI's bench panel share. Neither constructing nor start() blocks for long (opening the port,
// starting threads; the handshake runs on the loop's thread). shutdown() joins threads and closes
// files: a GUI calls it off its own thread.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/bench_log_sink.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/on_rig_session.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace vsa::hw {

enum class BenchLinkKind {
  kVirtualRig,  // VirtualRigInProcess: in this process, on a socket pair, backed by the core plant
  kSerial,      // COBS frames over a tty (USB serial adapter)
  kSlcan,       // SLCAN (Lawicel) USB–CAN adapter on a tty
  kSocketCan,   // SocketCAN interface (can0, vcan0)
};

struct BenchLinkOptions {
  BenchLinkKind kind = BenchLinkKind::kVirtualRig;
  std::string device;              // tty path or CAN interface; unused for the virtual rig
  unsigned baud = 3000000;         // serial and SLCAN; 0 keeps the port's speed
  unsigned can_bitrate = 1000000;  // SLCAN bus rate, bit/s
  // Virtual rig only: the plant waits for each command (exactly the sampled loop however loaded
  // the machine is), the rig's own command watchdog in s, and its thread's SCHED_FIFO priority.
  bool lockstep = true;
  double rig_watchdog_s = RigOptions{}.watchdog_s;
  int rig_realtime_priority = 0;
  bool virtual_slcan = false;  // the virtual rig plays an SLCAN adapter (SLCAN lines on its link)
  BenchConfig config{};        // rate, host watchdog, limits, reference, nominal model
  // The controller on the rig (protocol v2): an OnRigSession with these settings and
  // config.limits; config's rate, watchdog, model and gain override do not apply. The virtual
  // rig then measures no velocity (encoders only, RigVelocity::kEstimated).
  bool on_rig = false;
  OnRigSettings on_rig_settings{};
};

// What closing a log left behind.
struct BenchLogResult {
  std::filesystem::path csv;
  std::uint64_t rows = 0;  // whole rows in the CSV
  std::string error;       // the path and the reason the log is incomplete; empty if complete
};

class BenchConnection {
 public:
  // Opens the virtual rig and the transport and builds the loop (not started). Throws
  // TransportError (port), std::invalid_argument (gains, no port) or std::runtime_error.
  BenchConnection(const Scenario& scenario, const BenchLinkOptions& options);
  ~BenchConnection();  // shutdown() if it has not run
  BenchConnection(const BenchConnection&) = delete;
  BenchConnection& operator=(const BenchConnection&) = delete;

  // Starts the loop's thread and the handshake (once). Throws TransportError (drop the connection
  // then: its destructor stops the virtual rig).
  void start();

  bool on_rig() const { return session_ != nullptr; }
  // The host's loop (not on_rig) or the on-rig session (on_rig): the one that exists.
  BenchLoop& loop() { return *loop_; }
  const BenchLoop& loop() const { return *loop_; }
  OnRigSession& session() { return *session_; }
  const OnRigSession& session() const { return *session_; }
  VirtualRigInProcess* virtual_rig() { return rig_.get(); }
  // The loop's settings as connected (rate, watchdog, handshake timeout, limits).
  const BenchConfig& config() const { return config_; }
  const OnRigSettings& on_rig_settings() const { return on_rig_settings_; }  // on_rig
  // "serial /dev/ttyUSB0 at 3000000 baud": the link kind and the transport's own description.
  const std::string& describe() const { return describe_; }
  const std::string& transport_description() const { return transport_description_; }
  BenchLogSink& sink() { return sink_; }

  // Logs every cycle from now on to `csv` + sidecar. The sidecar says what ran: `running` (the
  // scenario as it runs now, live gain changes included), the loop's limits, host watchdog,
  // gain override and verdict, the port; `extra` adds the caller's own keys (study, duration).
  // Before or after start(). Throws vsa::IoError (a std::runtime_error) naming the path, or
  // std::runtime_error when already logging.
  void start_log(const std::filesystem::path& csv, const Scenario& running,
                 const nlohmann::json& extra = {});
  bool logging() const { return logger_ != nullptr; }
  std::string log_path() const;
  // Why the log stopped writing (path and reason), or empty while it is fine (any thread).
  std::string log_error() const;
  // Detaches the logger (wait-free, never blocks). Close it with close_log() off a GUI thread.
  std::unique_ptr<CsvLogger> take_log();
  // Waits for the push in flight, drains and closes the log with the outcome, every gain the run
  // used, the link statistics, the rig, the gain verdict and `extra`. Never throws: a failure is
  // in the result.
  BenchLogResult close_log(CsvLogger& log, const std::string& outcome,
                           const nlohmann::json& extra = {});

  // Zero torque and disable to the rig (on_rig: the session's disarm and stop), joins the loop,
  // closes the log (close_log), stops the virtual rig. Blocking (milliseconds); idempotent. The
  // log's result, if one was open; the loop (its final status) stays readable.
  std::optional<BenchLogResult> shutdown(const std::string& outcome = "disconnected",
                                         const nlohmann::json& extra = {});

 private:
  BenchLogResult close_on_rig_log(CsvLogger& log, const std::string& outcome,
                                  const nlohmann::json& extra);
  BenchLogResult finish_log(CsvLogger& log, nlohmann::json info, const nlohmann::json& extra);

  BenchConfig config_;
  std::unique_ptr<VirtualRigInProcess> rig_;
  BenchLogSink sink_;
  std::unique_ptr<CsvLogger> logger_;
  std::unique_ptr<BenchLoop> loop_;
  std::unique_ptr<OnRigSession> session_;
  OnRigSettings on_rig_settings_{};
  std::string transport_description_;
  std::string describe_;
  bool shut_ = false;
};

}  // namespace vsa::hw
