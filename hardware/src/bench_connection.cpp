#include "vsa/hardware/bench_connection.hpp"

#include <stdexcept>

#include "vsa/hardware/bench_controller.hpp"
#include "vsa/hardware/bench_json.hpp"

namespace vsa::hw {

namespace {
std::unique_ptr<Transport> make_transport(const BenchLinkOptions& o, const std::string& port) {
  switch (o.kind) {
    case BenchLinkKind::kVirtualRig:
      if (o.virtual_slcan) return make_slcan_transport(port, o.baud, o.can_bitrate);
      return make_serial_transport(port, o.baud);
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
  auto controller = std::make_unique<BenchController>(scenario.controller, config_.model);
  std::string port = options.device;
  if (options.kind == BenchLinkKind::kVirtualRig) {
    RigOptions ro;
    ro.telemetry_rate_hz = config_.telemetry_rate_hz;
    ro.lockstep = options.lockstep;
    ro.watchdog_s = options.rig_watchdog_s;
    ro.realtime_priority = options.rig_realtime_priority;
    rig_ = std::make_unique<VirtualRigOnPty>(scenario, ro, options.virtual_slcan);
    port = rig_->port();
  } else if (port.empty()) {
    throw std::invalid_argument("no port or CAN interface chosen");
  }
  // A throw from here on destroys the virtual rig, which stops it.
  std::unique_ptr<Transport> transport = make_transport(options, port);
  transport_description_ = transport->describe();
  describe_ = link_name(options) + " " + transport_description_;
  loop_ = std::make_unique<BenchLoop>(std::move(transport), std::move(controller), config_);
  loop_->set_sink(&sink_);
}

BenchConnection::~BenchConnection() {
  shutdown();
}

void BenchConnection::start() {
  loop_->start();
}

void BenchConnection::start_log(const std::filesystem::path& csv, const Scenario& running,
                                const nlohmann::json& extra) {
  if (logger_) throw std::runtime_error("already logging to " + log_path());
  nlohmann::json meta = {{"scenario", to_json(running)},
                         {"port", describe_},
                         {"limits",
                          {{"torque_Nm", config_.limits.torque_Nm},
                           {"angle_rad", config_.limits.angle_rad},
                           {"velocity_rad_s", config_.limits.velocity_rad_s}}},
                         {"watchdog_periods", config_.watchdog_periods},
                         {"allow_unverified_gains", config_.allow_unverified_gains},
                         {"gains", loop_->status().gains_verdict}};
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
  loop_->stop();
  std::optional<BenchLogResult> result;
  if (auto log = take_log()) result = close_log(*log, outcome, extra);
  if (rig_) rig_->stop();
  return result;
}

}  // namespace vsa::hw
