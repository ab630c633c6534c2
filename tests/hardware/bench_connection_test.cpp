// The bench setup `vsa-sim rig` and the GUI share: a BenchConnection to the in-process virtual
// rig (lockstep), its log and sidecar, shutdown; the log sink that switches loggers while the loop
// runs; the controller that switches laws.
#include "vsa/hardware/bench_connection.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "../scratch.hpp"
#include "json_file.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/hardware/bench_controller.hpp"
#include "vsa/hardware/bench_log_sink.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using vsa::hw::BenchState;

namespace {

// DOB-SMC with gains stable in a 1 kHz loop against a low stiffness (the GUI's default).
vsa::Scenario bench_scenario() {
  vsa::Scenario s;
  s.name = "bench-connection-test";
  s.stiffness = vsa::StiffnessProfile::constant(5.0);
  s.controller = vsa::ControllerGains{};  // DOB-SMC
  s.controller.kp1 = 150.0;
  s.controller.kp2 = 5.0;
  s.controller.torque_limit_Nm = 10.0;
  return s;
}

vsa::hw::BenchLinkOptions virtual_link(const vsa::Scenario& sc) {
  vsa::hw::BenchLinkOptions o;
  o.kind = vsa::hw::BenchLinkKind::kVirtualRig;
  o.lockstep = true;
  o.rig_watchdog_s = 0.5;           // generous: this VM stalls threads for ~100 ms under load
  o.config.watchdog_periods = 400;  // the same
  o.config.reference = sc.reference;
  o.config.model = vsa::controller_model(sc);
  o.config.limits.torque_Nm = 10.0;
  return o;
}

TEST(BenchConnection, RunsTheVirtualRigLogsAndClosesTheSidecarWithTheRun) {
  const fs::path csv = vsa::test::unique_temp("vsa_conn.csv");
  const vsa::Scenario sc = bench_scenario();
  vsa::hw::BenchConnection conn(sc, virtual_link(sc));
  ASSERT_NE(conn.virtual_rig(), nullptr);
  EXPECT_NE(conn.describe().find("virtual rig"), std::string::npos) << conn.describe();
  EXPECT_NE(conn.describe().find(conn.transport_description()), std::string::npos);
  // Its link is the in-process socket pair, not a tty whose flush worker can hold a frame back.
  EXPECT_EQ(conn.transport_description(), vsa::hw::VirtualRigInProcess::kHostLinkName);
  // Logging before start() records the run from its first cycle.
  conn.start_log(csv, sc, {{"study", "test-study"}});
  EXPECT_TRUE(conn.logging());
  EXPECT_EQ(conn.log_path(), csv.string());
  EXPECT_THROW(conn.start_log(csv, sc), std::runtime_error) << "one log at a time";
  conn.start();
  ASSERT_EQ(conn.loop().wait_for({BenchState::kDisarmed, BenchState::kError}, 10.0),
            BenchState::kDisarmed)
      << conn.loop().status().message;
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (conn.loop().status().cycles < 200 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const std::optional<vsa::hw::BenchLogResult> logged =
      conn.shutdown("test over", {{"max_abs_e1_after_0_5s", 0.25}});
  ASSERT_TRUE(logged.has_value());
  EXPECT_EQ(logged->error, "");
  EXPECT_EQ(logged->csv, csv);
  EXPECT_GE(logged->rows, 200u);
  EXPECT_FALSE(conn.shutdown().has_value()) << "idempotent";
  EXPECT_EQ(conn.loop().state(), BenchState::kStopped) << "the loop stays readable";

  const nlohmann::json j = vsa::test::read_json(fs::path(csv.string() + ".json"));
  EXPECT_TRUE(j.at("complete").get<bool>());
  EXPECT_EQ(j.at("rows").get<std::uint64_t>(), logged->rows);
  // What ran, from the connection's own configuration.
  EXPECT_EQ(j.at("scenario").at("name"), "bench-connection-test");
  EXPECT_EQ(j.at("port"), conn.describe());
  EXPECT_EQ(j.at("limits").at("torque_Nm").get<double>(), 10.0);
  EXPECT_EQ(j.at("watchdog_periods").get<int>(), 400);
  EXPECT_FALSE(j.at("allow_unverified_gains").get<bool>());
  EXPECT_EQ(j.at("study"), "test-study") << "the caller's keys";
  // How it ended.
  EXPECT_EQ(j.at("outcome"), "test over");
  EXPECT_EQ(j.at("max_abs_e1_after_0_5s").get<double>(), 0.25);
  EXPECT_TRUE(j.at("gain_changes").is_array());
  EXPECT_GE(j.at("link").at("telemetry").get<std::uint64_t>(), 200u);
  EXPECT_EQ(j.at("rig").at("telemetry_rate_hz").get<unsigned>(), 1000u);
  EXPECT_EQ(j.at("gains"), conn.loop().status().gains_verdict);
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

// The controller on the rig: an OnRigSession with the paper's gains at 10 kHz on an encoder-only
// virtual rig, its Samples into the same log (the same columns), the sidecar saying on-rig.
TEST(BenchConnection, OnRigRunsTheSessionAndLogsItsSamplesInTheSameColumns) {
  const fs::path csv = vsa::test::unique_temp("vsa_conn_on_rig.csv");
  vsa::Scenario sc = bench_scenario();
  sc.controller = vsa::ControllerGains{};  // Table 2, unscaled
  sc.controller.torque_limit_Nm = 100.0;
  vsa::hw::BenchLinkOptions o = virtual_link(sc);
  o.on_rig = true;
  o.config.limits.torque_Nm = 100.0;
  vsa::hw::BenchConnection conn(sc, o);
  ASSERT_TRUE(conn.on_rig());
  EXPECT_EQ(conn.on_rig_settings().control_rate_hz, 10000u);
  conn.start_log(csv, sc, {{"study", "on-rig-test"}});
  conn.start();
  vsa::hw::OnRigSession& s = conn.session();
  ASSERT_EQ(s.wait_for({vsa::hw::OnRigState::kReady, vsa::hw::OnRigState::kFailed}, 20.0),
            vsa::hw::OnRigState::kReady)
      << s.status().reason;
  EXPECT_EQ(s.status().gains.kp1, 1500.0);
  EXPECT_LE(s.status().limits.torque_Nm, 100.0);
  ASSERT_TRUE(s.arm());
  ASSERT_EQ(s.wait_for({vsa::hw::OnRigState::kArmed, vsa::hw::OnRigState::kFailed}, 20.0),
            vsa::hw::OnRigState::kArmed)
      << s.status().reason;
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (s.status().stats.samples < 1000 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const std::optional<vsa::hw::BenchLogResult> logged = conn.shutdown("test over");
  EXPECT_EQ(s.state(), vsa::hw::OnRigState::kStopped);
  ASSERT_TRUE(logged.has_value());
  EXPECT_EQ(logged->error, "");
  EXPECT_GE(logged->rows, 1000u);
  const vsa::hw::BenchLog log = vsa::hw::read_bench_csv(csv.string());
  EXPECT_EQ(log.rows.size(), logged->rows);
  const nlohmann::json j = vsa::test::read_json(fs::path(csv.string() + ".json"));
  EXPECT_EQ(j.at("mode"), "on-rig");
  EXPECT_EQ(j.at("on_rig").at("control_rate_hz").get<unsigned>(), 10000u);
  EXPECT_EQ(j.at("limits").at("torque_Nm").get<double>(), 100.0);
  EXPECT_EQ(j.at("outcome"), "test over");
  EXPECT_EQ(j.at("gains_in_force").at("kp1").get<double>(), 1500.0);
  EXPECT_GE(j.at("on_rig_stats").at("samples").get<std::uint64_t>(), 1000u);
  EXPECT_EQ(j.at("study"), "on-rig-test");
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(BenchConnection, AnUnwritableLogIsAnIoErrorAndNothingLogs) {
  const vsa::Scenario sc = bench_scenario();
  vsa::hw::BenchConnection conn(sc, virtual_link(sc));
  EXPECT_THROW(conn.start_log("/dev/full", sc), vsa::IoError);
  EXPECT_FALSE(conn.logging());
  EXPECT_FALSE(conn.shutdown().has_value());
}

TEST(BenchConnection, ARealLinkNeedsAPort) {
  const vsa::Scenario sc = bench_scenario();
  vsa::hw::BenchLinkOptions o = virtual_link(sc);
  o.kind = vsa::hw::BenchLinkKind::kSerial;
  try {
    vsa::hw::BenchConnection conn(sc, o);
    ADD_FAILURE() << "connected without a port";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no port or CAN interface chosen");
  }
}

TEST(BenchLogSink, ForwardsToTheAttachedLoggerOnly) {
  const fs::path csv = vsa::test::unique_temp("vsa_sink.csv");
  vsa::hw::BenchLogSink sink;
  vsa::hw::BenchSample s;
  EXPECT_TRUE(sink.push(s));  // nothing attached: dropped silently
  EXPECT_EQ(sink.pushed(), 0u);
  auto log = std::make_unique<vsa::hw::CsvLogger>(csv, nlohmann::json::object());
  sink.attach(log.get());
  EXPECT_TRUE(sink.push(s));
  EXPECT_EQ(sink.pushed(), 1u);
  EXPECT_EQ(sink.detach(), log.get());
  sink.quiesce();  // returns: no push in flight
  EXPECT_TRUE(sink.push(s));
  EXPECT_EQ(sink.pushed(), 1u);
  log->close();
  EXPECT_EQ(log->rows_written(), 1u);
  fs::remove(csv);
  fs::remove(fs::path(csv.string() + ".json"));
}

TEST(BenchController, SwitchesTheLawWhenTheTypeChanges) {
  vsa::ControllerGains g = bench_scenario().controller;
  vsa::hw::BenchController c(g, vsa::ControllerModel{});
  EXPECT_EQ(c.type(), vsa::ControllerType::kDobSmc);
  g.type = vsa::ControllerType::kPd;
  g.Kp = 100.0;
  g.Kd = 0.0;
  c.set_gains(g);
  EXPECT_EQ(c.type(), vsa::ControllerType::kPd);
  vsa::Measurement y;
  vsa::ReferenceSample r;
  r.theta_d = 0.01;
  const vsa::Command cmd = c.update(y, r, 1e-3);
  EXPECT_NEAR(cmd.T_pm, 100.0 * 0.01, 0.1);  // PD: Kp·e (plus gravity feed-forward, if any)
  g.type = vsa::ControllerType::kNone;
  EXPECT_THROW(c.set_gains(g), std::invalid_argument);
  EXPECT_EQ(c.type(), vsa::ControllerType::kPd) << "a rejected change keeps the running law";
}

}  // namespace
