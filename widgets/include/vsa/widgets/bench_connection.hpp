#pragma once
// One bench connection, from Connect to Disconnect: the in-process virtual rig (if chosen), the
// transport, the running BenchLoop, the log sink and the logger. Qt-free. The constructor is quick
// (opens the port, starts the threads; the handshake runs on the loop's thread). shutdown() joins
// threads and closes files: the panel calls it off the GUI thread.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/virtual_rig.hpp"
#include "vsa/widgets/bench_log_sink.hpp"

namespace vsa::widgets {

enum class BenchLinkKind {
  kVirtualRig,  // VirtualRigOnPty in this process, backed by the core plant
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
  // the machine is), and the rig's own command watchdog in s.
  bool lockstep = true;
  double rig_watchdog_s = 0.2;
  bool virtual_slcan = false;  // the virtual rig plays an SLCAN adapter (CAN frames on the pty)
  hw::BenchConfig config{};    // rate, host watchdog, limits, reference, nominal model
};

class BenchConnection {
 public:
  // Throws hw::TransportError (port), std::invalid_argument (gains) or std::runtime_error.
  BenchConnection(const Scenario& scenario, const BenchLinkOptions& options);
  ~BenchConnection();  // shutdown() if it has not run
  BenchConnection(const BenchConnection&) = delete;
  BenchConnection& operator=(const BenchConnection&) = delete;

  hw::BenchLoop& loop() { return *loop_; }
  const hw::BenchLoop& loop() const { return *loop_; }
  hw::VirtualRigOnPty* virtualRig() { return rig_.get(); }
  const std::string& describe() const { return describe_; }
  BenchLogSink& sink() { return sink_; }

  // Starts logging every cycle to `csv` (+ sidecar) with `meta`; throws std::runtime_error.
  void startLog(const std::string& csv, const nlohmann::json& meta);
  bool logging() const { return logger_ != nullptr; }
  std::string logPath() const;
  // Why the log stopped writing (path and reason), or empty while it is fine (any thread).
  std::string logError() const;
  // Detaches the logger (GUI thread, wait-free). Close it with closeLog() off the GUI thread.
  std::unique_ptr<hw::CsvLogger> takeLog();
  // Waits for the push in flight, drains and closes the log with the link statistics.
  void closeLog(hw::CsvLogger& log, const std::string& outcome);

  // Zero torque and disable to the rig, joins the loop, closes the log, stops the virtual rig.
  // Blocking (milliseconds); idempotent.
  void shutdown(const std::string& outcome = "disconnected");

 private:
  std::unique_ptr<hw::VirtualRigOnPty> rig_;
  BenchLogSink sink_;
  std::unique_ptr<hw::CsvLogger> logger_;
  std::unique_ptr<hw::BenchLoop> loop_;
  std::string describe_;
  bool shut_ = false;
};

}  // namespace vsa::widgets
