// vsa-sim rig: a headless bench experiment. Connects to the rig (serial, SLCAN, SocketCAN or an
// in-process virtual rig), arms, runs the scenario's controller against the rig for --duration
// seconds, logs every cycle, and leaves the rig disarmed with zero torque — also on Ctrl+C.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "variant_choice.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/bench_connection.hpp"
#include "vsa/hardware/bench_json.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/on_rig_session.hpp"

namespace vsa::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;  // the signal that asked us to stop, 0 if none
void on_signal(int sig) {
  g_signal = sig;
}

// From the run's start until its result is printed and flushed, Ctrl+C and SIGTERM only ask the
// run to stop. A signal that comes after the run ended on its own (a fault, say), while the log
// is closed or the result printed, must not kill the process before it has said how the run
// ended: the result would be lost in stdout's buffer.
class StopOnSignal {
 public:
  StopOnSignal() {
    g_signal = 0;
    old_int_ = std::signal(SIGINT, on_signal);
    old_term_ = std::signal(SIGTERM, on_signal);
  }
  ~StopOnSignal() {
    std::fflush(stdout);
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

// Said on stderr when --virtual starts the rig in this process.
constexpr const char* kVirtualRigNotice =
    "vsa-sim rig: virtual rig in this process (a socket pair, no tty)\n";

struct RigCliOptions {
  std::string port;
  unsigned baud = 3000000;
  bool slcan = false;
  unsigned can_bitrate = 1000000;
  std::string can;
  bool virtual_rig = false;
  std::string study;
  std::size_t variant = 0;
  std::vector<std::string> overrides;
  double duration = 4.0;
  std::string log;
  std::string mat;
  unsigned rate = 1000;
  int watchdog_periods = 10;
  double torque_limit = 0.0;
  double angle_limit = 3.5;
  double velocity_limit = 100.0;
  int rt_priority = 50;
  bool no_arm = false;
  bool lockstep = false;
  bool allow_unverified_gains = false;
  // --on-rig: the controller runs on the rig (protocol v2).
  bool on_rig = false;
  unsigned control_rate = hw::OnRigSettings{}.control_rate_hz;
  unsigned decimation = hw::OnRigSettings{}.decimation;
  unsigned heartbeat_ms = hw::OnRigSettings{}.heartbeat_ms;
};

// Waits (bounded) for the pre-arm gain check that the loop starts at the handshake.
hw::BenchStatus wait_for_gain_check(const hw::BenchLoop& bench) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  hw::BenchStatus st = bench.status();
  while (st.gains == hw::GainCheckState::kPending && std::chrono::steady_clock::now() < end &&
         g_signal == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    st = bench.status();
  }
  return st;
}

// --torque-limit, else the scenario's, else the host's default; the rig's can only tighten it.
double host_torque_limit(const RigCliOptions& o, const Scenario& sc) {
  if (o.torque_limit > 0) return o.torque_limit;
  if (sc.controller.torque_limit_Nm > 0) return sc.controller.torque_limit_Nm;
  return hw::BenchLimits{}.torque_Nm;
}

// After a closed log (`log_error` empty if it closed well): the .mat export if asked, then a log
// that failed is said with its path and is the exit code when the run itself succeeded.
void finish_log(const RigCliOptions& o, std::string& log_error, int& rc) {
  if (log_error.empty() && !o.mat.empty()) {
    try {
      hw::export_mat(hw::read_bench_csv(o.log), o.mat);
    } catch (const IoError& e) {
      log_error = e.what();
    }
  }
  if (!log_error.empty()) {
    std::fprintf(stderr, "vsa-sim rig: %s\n", log_error.c_str());
    if (rc == 0) rc = kExitIoError;
  }
}

// The on-rig loop (--on-rig): the session uploads the scenario, arms the rig's own loop, keeps it
// alive with heartbeats and logs its Samples; the host believes none of them (on_rig_session.hpp).
int on_rig_command(const RigCliOptions& o, const Study& study, const Scenario& sc) {
  hw::OnRigConfig cfg;
  cfg.settings.control_rate_hz = o.control_rate;
  cfg.settings.decimation = o.decimation;
  cfg.settings.heartbeat_ms = o.heartbeat_ms;
  cfg.limits.torque_Nm = host_torque_limit(o, sc);
  cfg.limits.angle_rad = o.angle_limit;
  cfg.limits.velocity_rad_s = o.velocity_limit;
  cfg.realtime_priority = o.rt_priority;
  std::unique_ptr<hw::VirtualRigInProcess> vrig;
  std::unique_ptr<hw::Transport> transport;
  if (o.virtual_rig) {
    hw::RigOptions ro;
    ro.velocity = hw::RigVelocity::kEstimated;  // a rig with encoders only
    ro.velocity_cutoff_Hz = sc.loop.velocity_cutoff_Hz;
    ro.realtime_priority = o.rt_priority;
    vrig = std::make_unique<hw::VirtualRigInProcess>(sc, ro, o.slcan, o.can_bitrate);
    transport = vrig->take_host_link();
    std::fputs(kVirtualRigNotice, stderr);
  } else if (!o.can.empty()) {
    transport = hw::make_socketcan_transport(o.can);
  } else if (o.slcan) {
    transport = hw::make_slcan_transport(o.port, o.baud, o.can_bitrate);
  } else {
    transport = hw::make_serial_transport(o.port, o.baud);
  }
  const std::string where = transport->describe();
  hw::OnRigSession session(std::move(transport), sc, cfg);  // throws for what cannot travel
  const nlohmann::json settings = {{"control_rate_hz", o.control_rate},
                                   {"decimation", o.decimation},
                                   {"heartbeat_ms", o.heartbeat_ms}};
  std::unique_ptr<hw::CsvLogger> log;
  if (!o.log.empty()) {
    log = std::make_unique<hw::CsvLogger>(
        o.log, nlohmann::json{{"scenario", to_json(sc)},
                              {"mode", "on-rig"},
                              {"on_rig", settings},
                              {"port", where},
                              {"limits",
                               {{"torque_Nm", cfg.limits.torque_Nm},
                                {"angle_rad", cfg.limits.angle_rad},
                                {"velocity_rad_s", cfg.limits.velocity_rad_s}}},
                              {"study", o.study},
                              {"variant", study.variants[o.variant].label},
                              {"duration_s", o.duration}});
    session.set_sink(log.get());
  }

  const StopOnSignal stop_on_signal;
  session.start();
  int rc = 0;
  std::string outcome = "completed";
  double max_e1 = 0.0, t_run = 0.0;
  const double setup_s = cfg.handshake_timeout_s + 4 * cfg.ack_timeout_s + 1.0;
  if (session.wait_for({hw::OnRigState::kReady, hw::OnRigState::kFailed}, setup_s) !=
      hw::OnRigState::kReady) {
    const auto st = session.status();
    outcome =
        "on-rig loop refused: " +
        (st.reason.empty() ? "no answer within " + std::to_string(setup_s) + " s" : st.reason);
    rc = kExitBenchFault;
  } else {
    const auto info = session.status().rig;
    std::fprintf(stderr,
                 "vsa-sim rig: connected to %s — protocol %u, on-rig loop at %u Hz, a sample "
                 "every %u periods, heartbeat timeout %u ms; uploads accepted\n",
                 where.c_str(), info.version, o.control_rate, o.decimation, o.heartbeat_ms);
    if (!o.no_arm &&
        (!session.arm() || session.wait_for({hw::OnRigState::kArmed, hw::OnRigState::kFailed},
                                            2 * cfg.ack_timeout_s) != hw::OnRigState::kArmed)) {
      outcome = "could not arm: " + session.status().reason;
      rc = kExitBenchFault;
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  hw::BenchSample s;
  while (rc == 0) {
    if (g_signal != 0) {
      session.disarm();
      const bool term = g_signal == SIGTERM;
      outcome = std::string(term ? "terminated (SIGTERM)" : "interrupted (Ctrl+C)") +
                ": the rig's loop disarmed";
      rc = term ? kExitSigterm : kExitSigint;
      break;
    }
    while (session.pop_sample(s)) {
      if (!s.armed) continue;
      t_run = s.t;
      if (s.t > 0.5) max_e1 = std::max(max_e1, std::abs(s.e1));
    }
    if (session.state() == hw::OnRigState::kFailed) {
      outcome = "disarmed: " + session.status().reason;
      rc = kExitBenchFault;
      break;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o.no_arm ? wall > o.duration : t_run >= o.duration) break;
    // A rig whose loop time never reaches --duration still ends in bounded wall time.
    if (wall > o.duration * 3 + 5) {
      outcome = "timed out waiting for the rig's loop time to reach --duration";
      rc = kExitBenchFault;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The rig's loop to zero torque, then the port closed (stop() disarms again).
  session.disarm();
  session.wait_for({hw::OnRigState::kReady, hw::OnRigState::kFailed}, 1.0);
  const std::string state_at_end = hw::to_string(session.state());
  session.stop();
  if (vrig) vrig->stop();
  const hw::OnRigStatus st = session.status();
  const nlohmann::json stats = {{"frames", st.stats.frames},
                                {"samples", st.stats.samples},
                                {"gaps", st.stats.gaps},
                                {"out_of_order", st.stats.out_of_order},
                                {"heartbeats", st.stats.heartbeats},
                                {"host_stalls", st.stats.host_stalls},
                                {"sink_dropped", st.stats.sink_dropped}};
  std::string log_error;
  std::uint64_t rows = 0;
  if (log) {
    try {
      log->close({{"outcome", outcome},
                  {"state_at_end", state_at_end},
                  {"max_abs_e1_after_0_5s", max_e1},
                  {"last_ack", st.last_ack},
                  {"on_rig_stats", stats}});
    } catch (const std::exception& e) {
      log_error = e.what();
    }
    if (log_error.empty() && log->failed()) log_error = log->error();
    rows = log->rows_written();
    finish_log(o, log_error, rc);
  }
  if (rc == kExitBenchFault) std::fprintf(stderr, "vsa-sim rig: %s\n", outcome.c_str());
  std::printf("%s\n", nlohmann::json{{"outcome", outcome},
                                     {"mode", "on-rig"},
                                     {"port", where},
                                     {"rig_time_s", t_run},
                                     {"max_abs_e1_after_0_5s", max_e1},
                                     {"state_at_end", state_at_end},
                                     {"last_ack", st.last_ack},
                                     {"on_rig", stats},
                                     {"log", o.log},
                                     {"log_rows", rows},
                                     {"log_error", log_error}}
                          .dump(2)
                          .c_str());
  return rc;
}

// The virtual rig's side of a run: its frames and commands, and what it could not do in time.
nlohmann::json rig_side_json(hw::VirtualRigInProcess& vrig) {
  const hw::RigStatus r = vrig.rig().status();
  return {{"telemetry_sent", r.telemetry_sent},
          {"commands", r.commands},
          {"watchdog_trips", r.watchdog_trips},
          {"lockstep_misses", r.lockstep_misses},
          {"overruns", r.overruns},
          {"periods_behind_real_time", r.periods_behind_real_time},
          {"tx_dropped", r.link.tx_dropped},
          {"rx_rejected", r.link.decode.rejected()},
          {"rig_time_s", r.rig_time},
          {"error", r.error}};
}

int rig_command(const RigCliOptions& o) {
  const int kinds = (o.port.empty() ? 0 : 1) + (o.can.empty() ? 0 : 1) + (o.virtual_rig ? 1 : 0);
  if (kinds != 1) throw std::runtime_error("give exactly one of --port, --can, --virtual");
  const Study study = load_study(o.study, o.overrides);
  choose_variant(study, o.variant, o.study);  // in range, or a message listing the variants
  const Scenario sc = study.variants[o.variant].scenario;
  if (!sc.closed_loop()) {
    throw std::runtime_error(o.study + ": the scenario has no controller (controller.type)");
  }
  if (o.on_rig) return on_rig_command(o, study, sc);

  hw::BenchLinkOptions link;
  if (o.virtual_rig) {
    link.kind = hw::BenchLinkKind::kVirtualRig;
    link.virtual_slcan = o.slcan;
  } else if (!o.can.empty()) {
    link.kind = hw::BenchLinkKind::kSocketCan;
    link.device = o.can;
  } else {
    link.kind = o.slcan ? hw::BenchLinkKind::kSlcan : hw::BenchLinkKind::kSerial;
    link.device = o.port;
  }
  link.baud = o.baud;
  link.can_bitrate = o.can_bitrate;
  link.lockstep = o.lockstep;
  link.rig_realtime_priority = o.rt_priority;

  hw::BenchConfig& cfg = link.config;
  cfg.telemetry_rate_hz = o.rate;
  cfg.watchdog_periods = o.watchdog_periods;
  cfg.reference = sc.reference;
  cfg.model = controller_model(sc);
  cfg.limits.torque_Nm = host_torque_limit(o, sc);
  cfg.allow_unverified_gains = o.allow_unverified_gains;
  cfg.limits.angle_rad = o.angle_limit;
  cfg.limits.velocity_rad_s = o.velocity_limit;
  cfg.realtime_priority = o.rt_priority;
  hw::BenchConnection conn(sc, link);
  if (conn.virtual_rig() != nullptr) {
    std::fputs(kVirtualRigNotice, stderr);
  }
  if (o.allow_unverified_gains) {
    std::fprintf(stderr,
                 "vsa-sim rig: WARNING: --allow-unverified-gains: the gains are not simulated at "
                 "the bench rate before arming (logged)\n");
  }
  const std::string& where = conn.transport_description();
  hw::BenchLoop& bench = conn.loop();
  if (!o.log.empty()) {
    conn.start_log(o.log, sc,
                   {{"study", o.study},
                    {"variant", study.variants[o.variant].label},
                    {"duration_s", o.duration}});
  }

  const StopOnSignal stop_on_signal;
  conn.start();
  int rc = 0;
  std::string outcome = "completed";
  double max_e1 = 0.0, t_run = 0.0;
  const auto st0 = bench.wait_for({hw::BenchState::kDisarmed, hw::BenchState::kError}, 5.0);
  if (st0 != hw::BenchState::kDisarmed) {
    outcome = "no connection: " + bench.status().message;
    rc = kExitBenchFault;
  } else {
    const auto info = bench.status().rig;
    std::fprintf(stderr,
                 "vsa-sim rig: connected to %s — protocol %u, %u Hz, encoder %u bits, rig "
                 "watchdog %u ms\n",
                 where.c_str(), info.version, info.telemetry_rate_hz, info.encoder_bits,
                 info.watchdog_ms);
    const hw::BenchStatus checked = wait_for_gain_check(bench);
    std::fprintf(stderr, "vsa-sim rig: gains %s: %s\n", hw::to_string(checked.gains).c_str(),
                 checked.gains_verdict.c_str());
    if (!o.no_arm && checked.gains == hw::GainCheckState::kFailed) {
      outcome = "arm refused: " + checked.gains_verdict;
      rc = kExitBenchFault;
    } else if (!o.no_arm &&
               (!bench.arm() || bench.wait_for({hw::BenchState::kArmed, hw::BenchState::kError,
                                                hw::BenchState::kEStopped},
                                               5.0) != hw::BenchState::kArmed)) {
      // The arm request waits for believable telemetry: say what the loop last refused.
      outcome = "could not arm: " + bench.status().message;
      rc = kExitBenchFault;
    }
    const auto t0 = std::chrono::steady_clock::now();
    bool armed_seen = false;
    hw::BenchSample s;
    while (rc == 0) {
      if (g_signal != 0) {
        bench.estop();
        const hw::BenchState stop_state =
            bench.wait_for({hw::BenchState::kEStopped, hw::BenchState::kError}, 1.0);
        const bool term = g_signal == SIGTERM;
        outcome = std::string(term ? "terminated (SIGTERM)" : "interrupted (Ctrl+C)") +
                  (stop_state == hw::BenchState::kEStopped
                       ? ": e-stop, rig disarmed"
                       : ": e-stop not confirmed within 1 s (" + hw::to_string(stop_state) +
                             "), the rig is disabled at shutdown");
        rc = term ? kExitSigterm : kExitSigint;
        break;
      }
      while (bench.pop_sample(s)) {
        if (!s.armed) continue;
        t_run = s.t;
        if (s.t > 0.5) max_e1 = std::max(max_e1, std::abs(s.e1));
      }
      const auto state = bench.state();
      if (state == hw::BenchState::kArmed) armed_seen = true;
      if (rc == 0 &&
          (state == hw::BenchState::kError || (armed_seen && state != hw::BenchState::kArmed))) {
        const auto st = bench.status();
        outcome = st.state == hw::BenchState::kError ? "link error: " + st.message
                                                     : to_string(st.reason) + ": " + st.reason_text;
        rc = kExitBenchFault;
        break;
      }
      if (o.no_arm) {
        if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(o.duration)) {
          break;
        }
      } else if (t_run >= o.duration) {
        break;
      }
      // A rig that never starts counting rig time still ends in bounded wall time.
      if (std::chrono::steady_clock::now() - t0 >
          std::chrono::duration<double>(o.duration * 3 + 5)) {
        outcome = "timed out waiting for rig time to reach --duration";
        rc = kExitBenchFault;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  // Zero torque and disable to the rig, the loop joined, the log closed with the link statistics
  // and the state the run ended in (after Ctrl+C "e-stopped", which a plain stop is not).
  const std::optional<hw::BenchLogResult> logged = conn.shutdown(
      outcome, {{"max_abs_e1_after_0_5s", max_e1}, {"state_at_end", hw::to_string(bench.state())}});
  const hw::BenchStatus st = bench.status();
  const nlohmann::json stats = hw::link_stats_json(st);
  // The run's result is printed even when the log could not be completed; the log's failure is
  // its own exit code (when the run itself succeeded) and is named with its path.
  std::string log_error;
  if (logged) {
    log_error = logged->error;
    finish_log(o, log_error, rc);
  }
  // Why the run ended, where the user watches, as the on-rig run does (the result is on stdout).
  if (rc == kExitBenchFault) std::fprintf(stderr, "vsa-sim rig: %s\n", outcome.c_str());
  nlohmann::json result = {{"outcome", outcome},
                           {"port", where},
                           {"rig_time_s", t_run},
                           {"max_abs_e1_after_0_5s", max_e1},
                           {"cycles", st.cycles},
                           {"gains", st.gains_verdict},
                           {"link", stats},
                           {"log", o.log},
                           {"log_rows", logged ? logged->rows : 0},
                           {"log_error", log_error}};
  // The other end of the link, when it is ours: what the virtual rig sent, received and missed.
  if (hw::VirtualRigInProcess* vrig = conn.virtual_rig())
    result["virtual_rig"] = rig_side_json(*vrig);
  std::printf("%s\n", result.dump(2).c_str());
  return rc;
}

}  // namespace

void register_rig(CLI::App& app) {
  auto opts = std::make_shared<RigCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "rig", "bench mode: run the scenario's controller against the rig (or the virtual rig)");
  cmd->add_option("--port", opts->port, "serial device of the rig (or of the SLCAN adapter)");
  cmd->add_option("--baud", opts->baud, "serial baud rate (any up to 3000000)");
  cmd->add_flag("--slcan", opts->slcan, "the port is an SLCAN (Lawicel) USB–CAN adapter");
  cmd->add_option("--can-bitrate", opts->can_bitrate, "CAN bit rate for --slcan");
  cmd->add_option("--can", opts->can, "SocketCAN interface (can0, vcan0)");
  cmd->add_flag("--virtual", opts->virtual_rig,
                "start a virtual rig in this process (on a socket pair, not a tty)");
  cmd->add_option("--study", opts->study, "study or scenario JSON with a controller")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--variant", opts->variant, "variant of the study (index)");
  cmd->add_option("--set", opts->overrides, "scenario override key=value (repeatable)");
  cmd->add_option("--duration", opts->duration, "seconds of rig time to run armed");
  cmd->add_option("--log", opts->log, "CSV log of every cycle (+ .json sidecar)");
  cmd->add_option("--mat", opts->mat, "also export the log to this MATLAB .mat file");
  CLI::Option* rate =
      cmd->add_option("--rate", opts->rate, "telemetry rate to ask the rig for, Hz");
  CLI::Option* watchdog = cmd->add_option("--watchdog-periods", opts->watchdog_periods,
                                          "disarm after this many periods without valid telemetry");
  cmd->add_option("--torque-limit", opts->torque_limit, "|T_pm| limit in N·m");
  cmd->add_option("--angle-limit", opts->angle_limit, "disarm above this |theta| in rad");
  cmd->add_option("--velocity-limit", opts->velocity_limit, "disarm above this |omega| in rad/s");
  cmd->add_option("--rt-priority", opts->rt_priority, "SCHED_FIFO priority of the loop (0 = off)");
  cmd->add_flag("--no-arm", opts->no_arm, "connect and log without arming (zero torque)");
  CLI::Option* unverified =
      cmd->add_flag("--allow-unverified-gains", opts->allow_unverified_gains,
                    "expert override: arm without simulating the gains at the bench rate first "
                    "(logged; the sustained-saturation disarm still applies)");
  CLI::Option* lockstep = cmd->add_flag(
      "--lockstep", opts->lockstep,
      "with --virtual: the rig waits for each command (a deterministic sampled loop)");
  // The host loop's own options mean nothing to the rig's loop, and the reverse: refused.
  CLI::Option* on_rig =
      cmd->add_flag("--on-rig", opts->on_rig,
                    "run the controller on the rig (protocol v2): upload, arm, heartbeats, log "
                    "its samples")
          ->excludes(rate)
          ->excludes(watchdog)
          ->excludes(unverified)
          ->excludes(lockstep);
  cmd->add_option("--control-rate", opts->control_rate,
                  "with --on-rig: the rig's control rate in Hz (1…20000, whole µs per period)")
      ->needs(on_rig);
  cmd->add_option("--decimation", opts->decimation,
                  "with --on-rig: one logged sample every N control periods (1…255)")
      ->needs(on_rig);
  cmd->add_option("--heartbeat-ms", opts->heartbeat_ms,
                  "with --on-rig: the rig disarms after this long without the host (1…65535)")
      ->needs(on_rig);
  cmd->callback([opts] {
    const int rc = rig_command(*opts);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace vsa::cli
