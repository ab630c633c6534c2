#include "vsa/widgets/bench_connection.hpp"

#include <stdexcept>

#include "vsa/hardware/bench_json.hpp"
#include "vsa/widgets/bench_controller.hpp"

namespace vsa::widgets {

namespace {
std::unique_ptr<hw::Transport> make_transport(const BenchLinkOptions& o, const std::string& port) {
  switch (o.kind) {
    case BenchLinkKind::kVirtualRig:
      if (o.virtual_slcan) return hw::make_slcan_transport(port, o.baud, o.can_bitrate);
      return hw::make_serial_transport(port, o.baud);
    case BenchLinkKind::kSerial:
      return hw::make_serial_transport(port, o.baud);
    case BenchLinkKind::kSlcan:
      return hw::make_slcan_transport(port, o.baud, o.can_bitrate);
    case BenchLinkKind::kSocketCan:
      return hw::make_socketcan_transport(port);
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

BenchConnection::BenchConnection(const Scenario& scenario, const BenchLinkOptions& options) {
  auto controller = std::make_unique<BenchController>(scenario.controller, options.config.model);
  std::string port = options.device;
  if (options.kind == BenchLinkKind::kVirtualRig) {
    hw::RigOptions ro;
    ro.telemetry_rate_hz = options.config.telemetry_rate_hz;
    ro.lockstep = options.lockstep;
    ro.watchdog_s = options.rig_watchdog_s;
    rig_ = std::make_unique<hw::VirtualRigOnPty>(scenario, ro, options.virtual_slcan);
    port = rig_->port();
  } else if (port.empty()) {
    throw std::invalid_argument("no port or CAN interface chosen");
  }
  auto transport = make_transport(options, port);
  describe_ = link_name(options) + " " + transport->describe();
  hw::BenchConfig config = options.config;
  config.scenario = scenario;  // the gains are verified at the rig's rate before arming
  loop_ = std::make_unique<hw::BenchLoop>(std::move(transport), std::move(controller), config);
  loop_->set_sink(&sink_);
  try {
    loop_->start();
  } catch (...) {
    if (rig_) rig_->stop();
    throw;
  }
}

BenchConnection::~BenchConnection() {
  shutdown();
}

void BenchConnection::startLog(const std::string& csv, const nlohmann::json& meta) {
  if (logger_) throw std::runtime_error("already logging to " + logPath());
  nlohmann::json m = meta;
  m["port"] = describe_;
  logger_ = std::make_unique<hw::CsvLogger>(csv, m);
  sink_.attach(logger_.get());
}

std::string BenchConnection::logPath() const {
  return logger_ ? logger_->csv_path().string() : std::string();
}

std::string BenchConnection::logError() const {
  return logger_ && logger_->failed() ? logger_->error() : std::string();
}

std::unique_ptr<hw::CsvLogger> BenchConnection::takeLog() {
  sink_.detach();
  return std::move(logger_);
}

void BenchConnection::closeLog(hw::CsvLogger& log, const std::string& outcome) {
  sink_.quiesce();
  const hw::BenchStatus st = loop_->status();
  // Every gain the run used (live changes included): the log alone reproduces the experiment.
  nlohmann::json changes = nlohmann::json::array();
  for (const hw::GainChange& g : loop_->gain_history()) {
    Scenario s;
    s.controller = g.gains;
    changes.push_back({{"host_time_s", g.host_time},
                       {"rig_time_s", g.rig_time},
                       {"t_s", g.t},
                       {"controller", to_json(s)["controller"]}});
  }
  log.close({{"outcome", outcome},
             {"gain_changes", changes},
             {"link", hw::link_stats_json(st)},
             {"rig", hw::rig_info_json(st.rig)}});
}

void BenchConnection::shutdown(const std::string& outcome) {
  if (shut_) return;
  shut_ = true;
  loop_->stop();
  if (auto log = takeLog()) closeLog(*log, outcome);
  if (rig_) rig_->stop();
}

}  // namespace vsa::widgets
