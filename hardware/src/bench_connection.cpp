#include "vsa/hardware/bench_connection.hpp"

#include <stdexcept>

#include "vsa/hardware/bench_controller.hpp"
#include "vsa/hardware/bench_json.hpp"

namespace vsa::hw {

namespace {
// The host's end of a link to a rig outside this process.
std::unique_ptr<Transport> make_transport(const BenchLinkOptions& o, const std::string& port) {
  switch (o.kind) {
    case BenchLinkKind::kVirtualRig:
      throw std::logic_error("the virtual rig makes both ends of its link");
    case BenchLinkKind::kSerial:
      return make_serial_transport(port, o.baud);
    case BenchLinkKind::kSlcan:
      return make_slcan_transport(port, o.baud, o.can_bitrate);
    case BenchLinkKind::kSocketCan:
      return make_socketcan_transport(port);
  }
  throw std::invalid_argument("unknown link kind");
}
std::string link_name(const BenchLinkOptions& o) {
  switch (o.kind) {
    case BenchLinkKind::kVirtualRig:
      return o.virtual_slcan ? "virtual rig, SLCAN on" : "virtual rig, serial frames on";
    case BenchLinkKind::kSerial:
      return "serial";
    case BenchLinkKind::kSlcan:
      return "SLCAN adapter on";
    case BenchLinkKind::kSocketCan:
      return "SocketCAN";
  }
  return {};
}
}  // namespace

BenchConnection::BenchConnection(const Scenario& scenario, const BenchLinkOptions& options)
    : config_(options.config) {
  // The gains are verified at the rig's rate before arming.
  config_.scenario = scenario;
  on_rig_settings_ = options.on_rig_settings;
  std::string port = options.device;
  if (options.kind == BenchLinkKind::kVirtualRig) {
    RigOptions ro;
    ro.telemetry_rate_hz = config_.telemetry_rate_hz;
    ro.lockstep = options.lockstep && !options.on_rig;  // the rig's own loop keeps its own time
    ro.watchdog_s = options.rig_watchdog_s;
    ro.realtime_priority = options.rig_realtime_priority;
    if (options.on_rig) {
      ro.velocity = RigVelocity::kEstimated;  // a rig with encoders only, as the paper's
      ro.velocity_cutoff_Hz = scenario.loop.velocity_cutoff_Hz;
    }
    rig_ = std::make_unique<VirtualRigInProcess>(scenario, ro, options.virtual_slcan,
                                                 options.can_bitrate);
  } else if (port.empty()) {
    throw std::invalid_argument("no port or CAN interface chosen");
  }
  // A throw from here on destroys the virtual rig, which stops it.
  std::unique_ptr<Transport> transport =
      rig_ ? rig_->take_host_link() : make_transport(options, port);
  transport_description_ = transport->describe();
  describe_ = link_name(options) + " " + transport_description_;
  if (options.on_rig) {
    OnRigConfig cfg;
    cfg.settings = on_rig_settings_;
    cfg.limits = config_.limits;
    session_ = std::make_unique<OnRigSession>(std::move(transport), scenario, cfg);
    session_->set_sink(&sink_);
    return;
  }
  auto controller = std::make_unique<BenchController>(scenario.controller, config_.model);
  loop_ = std::make_unique<BenchLoop>(std::move(transport), std::move(controller), config_);
  loop_->set_sink(&sink_);
}

BenchConnection::~BenchConnection() {
  shutdown();
}

void BenchConnection::start() {
  if (session_) {
    session_->start();
  } else {
    loop_->start();
  }
}

void BenchConnection::start_log(const std::filesystem::path& csv, const Scenario& running,
                                const nlohmann::json& extra) {
  if (logger_) throw std::runtime_error("already logging to " + log_path());
  nlohmann::json meta = {{"scenario", to_json(running)},
                         {"port", describe_},
                         {"limits",
                          {{"torque_Nm", config_.limits.torque_Nm},
                           {"angle_rad", config_.limits.angle_rad},
                           {"velocity_rad_s", config_.limits.velocity_rad_s}}}};
  if (session_) {
    // As `vsa-sim rig --on-rig` writes it.
    meta["mode"] = "on-rig";
    meta["on_rig"] = {{"control_rate_hz", on_rig_settings_.control_rate_hz},
                      {"decimation", on_rig_settings_.decimation},
                      {"heartbeat_ms", on_rig_settings_.heartbeat_ms}};
  } else {
    meta["watchdog_periods"] = config_.watchdog_periods;
    meta["allow_unverified_gains"] = config_.allow_unverified_gains;
    meta["gains"] = loop_->status().gains_verdict;
  }
  if (extra.is_object()) {
    for (auto it = extra.begin(); it != extra.end(); ++it) meta[it.key()] = it.value();
  }
  logger_ = std::make_unique<CsvLogger>(csv, meta);
  sink_.attach(logger_.get());
}

std::string BenchConnection::log_path() const {
  return logger_ ? logger_->csv_path().string() : std::string();
}

std::string BenchConnection::log_error() const {
  return logger_ && logger_->failed() ? logger_->error() : std::string();
}

std::unique_ptr<CsvLogger> BenchConnection::take_log() {
  sink_.detach();
  return std::move(logger_);
}

BenchLogResult BenchConnection::close_log(CsvLogger& log, const std::string& outcome,
                                          const nlohmann::json& extra) {
  sink_.quiesce();
  if (session_) return close_on_rig_log(log, outcome, extra);
  const BenchStatus st = loop_->status();
  // Every gain the run used (live changes included): the log alone reproduces the experiment.
  nlohmann::json changes = nlohmann::json::array();
  for (const GainChange& g : loop_->gain_history()) {
    Scenario s;
    s.controller = g.gains;
    changes.push_back({{"host_time_s", g.host_time},
                       {"rig_time_s", g.rig_time},
                       {"t_s", g.t},
                       {"controller", to_json(s)["controller"]}});
  }
  nlohmann::json info = {{"outcome", outcome},
                         {"gain_changes", changes},
                         {"link", link_stats_json(st)},
                         {"rig", rig_info_json(st.rig)},
                         {"gains", st.gains_verdict}};
  return finish_log(log, std::move(info), extra);
}

BenchLogResult BenchConnection::close_on_rig_log(CsvLogger& log, const std::string& outcome,
                                                 const nlohmann::json& extra) {
  const OnRigStatus st = session_->status();
  Scenario in_force;
  in_force.controller = st.gains;
  nlohmann::json info = {{"outcome", outcome},
                         {"state_at_end", to_string(st.state)},
                         {"reason", st.reason},
                         {"last_ack", st.last_ack},
                         {"gains_in_force", to_json(in_force)["controller"]},
                         {"on_rig_stats",
                          {{"frames", st.stats.frames},
                           {"samples", st.stats.samples},
                           {"gaps", st.stats.gaps},
                           {"out_of_order", st.stats.out_of_order},
                           {"heartbeats", st.stats.heartbeats},
                           {"host_stalls", st.stats.host_stalls},
                           {"sink_dropped", st.stats.sink_dropped}}}};
  return finish_log(log, std::move(info), extra);
}

BenchLogResult BenchConnection::finish_log(CsvLogger& log, nlohmann::json info,
                                           const nlohmann::json& extra) {
  if (extra.is_object()) {
    for (auto it = extra.begin(); it != extra.end(); ++it) info[it.key()] = it.value();
  }
  try {
    log.close(info);
  } catch (const std::exception&) {
    // The sidecar could not be written: close() has recorded why in error().
  }
  return {log.csv_path(), log.rows_written(), log.failed() ? log.error() : std::string()};
}

std::optional<BenchLogResult> BenchConnection::shutdown(const std::string& outcome,
                                                        const nlohmann::json& extra) {
  if (shut_) return std::nullopt;
  shut_ = true;
  if (session_) {
    session_->stop();  // a disarm to the rig's loop, the port closed
  } else {
    loop_->stop();
  }
  std::optional<BenchLogResult> result;
  if (auto log = take_log()) result = close_log(*log, outcome, extra);
  if (rig_) rig_->stop();
  return result;
}

}  // namespace vsa::hw
