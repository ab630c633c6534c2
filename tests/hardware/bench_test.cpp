// End to end: the bench loop against the virtual rig over a pty (serial framing), SLCAN over a
// pty, and a socket pair standing in for SocketCAN; the state machine, limits, watchdogs, e-stop,
// corrupted links and a port that disappears.
#include "vsa/hardware/bench.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <thread>

#include "../scratch.hpp"
#include "eventually.hpp"
#include "socket_link.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/overlay.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace proto = vsa::proto;
using namespace std::chrono_literals;
using vsa::hw::BenchLoop;
using vsa::hw::BenchState;
using vsa::hw::DisarmReason;
using vsa::test::eventually;

namespace {

// A controller whose law the test writes; records what the bench loop did with it.
class ScriptedController : public vsa::Controller {
 public:
  using Law = std::function<double(const vsa::Measurement&, const vsa::ReferenceSample&)>;
  explicit ScriptedController(Law law) : law_(std::move(law)) {}
  vsa::Command update(const vsa::Measurement& y, const vsa::ReferenceSample& r,
                      double dt) override {
    ++updates;
    last_dt = dt;
    vsa::Command c;
    c.T_pm = law_(y, r);
    c.terms.e1 = y.theta - r.theta_d;
    return c;
  }
  void reset() override { ++resets; }
  void set_gains(const vsa::ControllerGains& g) override {
    if (!(g.Kp > 0)) throw std::invalid_argument("controller.Kp must be > 0");
    last_Kp = g.Kp;
    ++gain_sets;
  }
  void set_model(const vsa::ControllerModel&) override {}

  std::atomic<int> updates{0}, resets{0}, gain_sets{0};
  std::atomic<double> last_Kp{0.0}, last_dt{0.0};

 private:
  Law law_;
};

// Low stiffness: the paper's reference then needs a few N·m and PD tracks it at 1 kHz.
vsa::Scenario rig_scenario() {
  vsa::Scenario s;
  s.name = "bench-test";
  s.stiffness = vsa::StiffnessProfile::constant(5.0);
  return s;
}

// PD on the load angle with gravity and stiffness feed-forward: tracks within a few mrad.
ScriptedController::Law pd_law() {
  return [](const vsa::Measurement& y, const vsa::ReferenceSample& r) {
    return 40.0 * (r.theta_d - y.theta) + 1.5 * (r.dtheta_d - y.omega) +
           0.2212 * 9.81 * 0.15 * std::sin(y.theta) + 5.0 * y.theta;
  };
}

vsa::hw::RigOptions rig_options() {
  vsa::hw::RigOptions o;
  o.realtime_priority = 30;
  o.watchdog_s = 0.5;  // generous (see config()); HostStops… tests the rig watchdog itself
  return o;
}

struct PtyRig {
  vsa::hw::PtyPair pty;
  std::unique_ptr<vsa::hw::VirtualRig> rig;
  explicit PtyRig(vsa::hw::RigOptions opt = rig_options(), vsa::Scenario sc = rig_scenario()) {
    rig = std::make_unique<vsa::hw::VirtualRig>(
        sc, vsa::hw::make_fd_transport(pty.release_master(), "virtual-rig"), opt);
    rig->start();
  }
};

std::vector<vsa::hw::BenchSample> drain(BenchLoop& bench) {
  std::vector<vsa::hw::BenchSample> v;
  vsa::hw::BenchSample s;
  while (bench.pop_sample(s)) v.push_back(s);
  return v;
}

// What the host's clock saw of the link, for a failure message: the longest wait between two
// frames, and how far the rig's clock fell behind the host's (the age the host's stale check
// measures), each with the frame it happened at.
std::string timeline(const std::vector<vsa::hw::BenchSample>& v) {
  if (v.empty()) return "no samples";
  std::size_t gap_at = 0, lag_at = 0;
  double min_offset = v[0].host_time - v[0].rig_time, lag = 0.0, gap = 0.0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double wait = v[i].host_time - v[i - 1].host_time;
    if (wait > gap) gap = wait, gap_at = i;
    const double offset = v[i].host_time - v[i].rig_time;
    min_offset = std::min(min_offset, offset);
    if (offset - min_offset > lag) lag = offset - min_offset, lag_at = i;
  }
  const auto at = [&](std::size_t i) {
    return "frame " + std::to_string(i) + " of " + std::to_string(v.size()) + " (host " +
           std::to_string(v[i].host_time) + " s, rig " + std::to_string(v[i].rig_time) + " s)";
  };
  return "longest wait between frames " + std::to_string(gap * 1e3) + " ms, before " + at(gap_at) +
         "; the rig's clock fell " + std::to_string(lag * 1e3) + " ms behind the host's, at " +
         at(lag_at);
}

// Waits until the rig's clock has advanced `seconds` (the rig paces the loop: this is how long the
// loop ran, however the machine stalls it; 20 s of wall time at most).
bool run_for_rig_time(const vsa::hw::VirtualRig& rig, double seconds) {
  const double t0 = rig.status().rig_time;
  return eventually([&] { return rig.status().rig_time >= t0 + seconds; }, 20000ms);
}

// The next statistics snapshot (the loop publishes one every 250 ms): a status taken after now.
vsa::hw::BenchStatus next_snapshot(const BenchLoop& bench) {
  const double h = bench.status().host_time;
  EXPECT_TRUE(eventually([&] { return bench.status().host_time > h; }));
  return bench.status();
}

vsa::hw::BenchConfig config() {
  vsa::hw::BenchConfig c;
  c.model.stiffness = vsa::StiffnessProfile::constant(5.0);
  c.realtime_priority = 30;  // where permitted
  // Generous: this machine is a VM that can stall every thread for ~100 ms under load, and a
  // stalled loop is rightly disarmed. The watchdog tests set their own short value.
  c.watchdog_periods = 400;
  // The scripted laws are not a scenario the loop could simulate: the expert override arms them.
  c.allow_unverified_gains = true;
  return c;
}

}  // namespace

namespace {

// Starts the loop, arms it for one second against `rig`, stops both and checks the link carried
// it all: armed to the end, telemetry flowing, nothing dropped or rejected.
void arm_for_a_second(BenchLoop& bench, vsa::hw::VirtualRig& rig) {
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 5), BenchState::kDisarmed)
      << bench.status().message;
  ASSERT_TRUE(bench.arm());
  ASSERT_TRUE(run_for_rig_time(rig, 1.0));
  const auto st = next_snapshot(bench);
  bench.stop();
  rig.stop();
  EXPECT_EQ(st.state, BenchState::kArmed) << st.message;
  EXPECT_GT(st.link.telemetry, 900u) << "1 s of rig time at 1 kHz";
  EXPECT_EQ(st.link.dropped, 0u);
  EXPECT_EQ(st.link.rejected, 0u);
}

}  // namespace

TEST(Bench, HandshakeArmAndTrackOverAPty) {
  // Lockstep: the rig's plant waits for each command, so the tracking bound below measures the
  // control law through the link, not how often a loaded (or sanitized) host stalls.
  vsa::hw::RigOptions opt = rig_options();
  opt.lockstep = true;
  PtyRig r(opt);
  auto ctl = std::make_unique<ScriptedController>(pd_law());
  auto* c = ctl.get();
  // The host's limits on silence and frame age at 2 s, not 400 ms: this test is about the
  // handshake and the tracking over a tty, and under two CPU hogs the tty's kernel worker was
  // traced starting a frame's delivery 1.17 s after the rig wrote it (2 runs in 20 stopped on the
  // 400 ms watchdog). The watchdog has its own tests (RigStopsAnswering…, BenchSafety.*).
  auto cfg = config();
  cfg.watchdog_periods = 2000;
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0), std::move(ctl), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 5), BenchState::kDisarmed)
      << bench.status().message;
  EXPECT_TRUE(bench.status().handshake);
  EXPECT_EQ(bench.status().rig.telemetry_rate_hz, 1000);
  EXPECT_EQ(bench.status().rig.watchdog_ms, 500);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_TRUE(run_for_rig_time(*r.rig, 1.5));
  const auto st = bench.status();
  bench.stop();
  const auto samples = drain(bench);
  EXPECT_EQ(st.state, BenchState::kArmed)
      << st.message << "; " << timeline(samples) << "; the rig: lockstep misses "
      << r.rig->status().lockstep_misses;
  EXPECT_EQ(c->resets, 1);
  EXPECT_GT(c->updates, 500);
  EXPECT_NEAR(c->last_dt, 1e-3, 1e-6);
  std::size_t armed = 0;
  double max_e = 0.0;
  for (const auto& s : samples) {
    if (!s.armed) continue;
    ++armed;
    if (s.t > 0.3) max_e = std::max(max_e, std::abs(s.e1));
  }
  EXPECT_GT(armed, 500u);
  EXPECT_LT(max_e, 0.05) << "PD through the rig should track the reference";
  const auto final_status = bench.status();
  EXPECT_EQ(final_status.state, BenchState::kStopped);
  EXPECT_EQ(final_status.link.dropped, 0u);
  EXPECT_EQ(final_status.link.out_of_order, 0u);
  EXPECT_EQ(final_status.link.rejected, 0u);
  EXPECT_GT(final_status.link.rtt.count, 500u);
  EXPECT_GT(final_status.link.loop_rate_hz, 300.0);  // 1 kHz when idle; stalls slow it
  EXPECT_LT(final_status.link.loop_rate_hz, 1100.0);
  // After stop() the rig has been told: disabled, zero torque.
  ASSERT_TRUE(eventually([&] { return !r.rig->status().enabled; }, 1000ms));
  EXPECT_EQ(r.rig->status().T_pm, 0.0);
}

TEST(Bench, DobSmcTracksThePaperReferenceWithinTheSimulationBound) {
  // The same scenario simulated with a 1 kHz sampled loop gives the bound.
  vsa::Scenario sc = rig_scenario();
  // dob_smc. Table 2's kp1 = 1500, kp2 = 50 diverge with a 1 kHz sampled loop (in the simulation
  // too); a tenth of them is stable at 1 kHz.
  sc.controller = vsa::ControllerGains{};
  sc.controller.kp1 = 150.0;
  sc.controller.kp2 = 5.0;
  sc.loop.sample_period = 1e-3;
  sc.sim.duration = 3.0;
  const auto sim = vsa::run(sc);
  double sim_max = 0.0;
  for (const auto& s : sim) {
    if (s.t > 0.5) sim_max = std::max(sim_max, std::abs(s.e1));
  }

  auto opt = rig_options();
  opt.lockstep = true;  // the sampled loop of the simulation, whatever the machine's load
  // Over a socket pair, not a pty: in lockstep a pty's frame that the tty layer's kernel worker
  // holds back (seen for 400 ms under two CPU hogs, docs/architecture.md) stalls the whole loop
  // until the host's watchdog disarms it; the law through the bench loop is the point here.
  vsa::test::SocketLink ends = vsa::test::socket_link();
  vsa::hw::VirtualRig rig(sc, std::move(ends.rig), opt);
  rig.start();
  auto cfg = config();
  cfg.reference = sc.reference;
  cfg.limits.torque_Nm = 30.0;
  cfg.scenario = sc;  // the real law: its gains are verified at the rig's rate before arming
  cfg.allow_unverified_gains = false;
  BenchLoop bench(std::move(ends.host),
                  vsa::make_controller(sc.controller, vsa::controller_model(sc)), cfg);
  const auto csv = vsa::test::unique_temp("vsa_bench_dob_smc", ".csv");
  vsa::hw::CsvLogger log(csv, {{"scenario", vsa::to_json(sc)}});
  bench.set_sink(&log);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  std::vector<vsa::hw::BenchSample> samples;
  // 3 s of rig time (wall time is longer if the machine stalls the rig), 15 s at most.
  const auto end = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < end && bench.state() == BenchState::kArmed &&
         (samples.empty() || samples.back().t < 3.0)) {
    auto more = drain(bench);
    samples.insert(samples.end(), more.begin(), more.end());
    std::this_thread::sleep_for(20ms);
  }
  const auto st = bench.status();
  const vsa::hw::RigStatus rs = rig.status();
  bench.stop();
  EXPECT_EQ(st.state, BenchState::kArmed)
      << to_string(st.reason) << ": " << st.message << "; host: " << st.link.telemetry
      << " frames, " << st.link.commands << " commands, longest period " << st.link.period.max
      << " us, slowest reply " << st.link.latency.max << " us; rig: " << rs.telemetry_sent
      << " frames, " << rs.commands << " commands, " << rs.lockstep_misses
      << " lockstep misses, slowest tick " << rs.max_step_compute_s << " s";
  double bench_max = 0.0, t_max = 0.0;
  for (const auto& s : samples) {
    if (s.armed && s.t > 0.5 && s.t <= 3.0) {
      bench_max = std::max(bench_max, std::abs(s.e1));
      t_max = std::max(t_max, s.t);
    }
  }
  EXPECT_GT(t_max, 2.9);
  // Lockstep makes it the same sampled loop: only the fixed-point wire values differ.
  EXPECT_LT(bench_max, 1.2 * sim_max + 1e-4) << "simulation max |e1| = " << sim_max;
  EXPECT_EQ(st.link.dropped, 0u) << "no frame may be lost on a clean pty";
  EXPECT_EQ(st.link.rejected, 0u);
  // Theory against experiment (Figure 12) from the log: the simulation of the same reference
  // and gains lies on the rig's trace.
  log.close();
  const auto overlay = vsa::hw::overlay_simulation(vsa::hw::read_bench_csv(csv), sc);
  EXPECT_GT(overlay.t.size(), 2900u);
  EXPECT_LT(overlay.max_abs, 1e-4) << "rms " << overlay.rms;
  std::filesystem::remove(csv);
  std::filesystem::remove(log.sidecar_path());
  RecordProperty("overlay_max_residual_rad", std::to_string(overlay.max_abs));
  RecordProperty("sim_max_e1", std::to_string(sim_max));
  RecordProperty("bench_max_e1", std::to_string(bench_max));
  RecordProperty("jitter_p99_us", std::to_string(st.link.jitter.p99));
}

TEST(Bench, ArmIsRefusedBeforeTheHandshakeAndWhenNoRigAnswers) {
  vsa::hw::PtyPair pty;  // nobody on the other side
  auto cfg = config();
  cfg.handshake_timeout_s = 0.3;
  BenchLoop bench(vsa::hw::make_serial_transport(pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), cfg);
  bench.start();
  EXPECT_FALSE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kError}, 5), BenchState::kError);
  EXPECT_NE(bench.status().message.find("handshake"), std::string::npos) << bench.status().message;
  bench.stop();
  EXPECT_THROW(bench.start(), std::logic_error) << "a bench loop runs once";
}

TEST(Bench, RigStopsAnsweringHostDisarmsWithinItsWatchdog) {
  PtyRig r;
  auto cfg = config();
  // 100 ms at 1 kHz: a tenth of the default, and above what a loaded machine delays a frame by
  // (10 ms was not: as a user under two CPU hogs the pty's kernel worker alone ran a frame's
  // delivery up to 34 ms late, and the host disarmed itself before this test could arm).
  cfg.watchdog_periods = 100;
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.2));
  r.rig->set_silent(true);
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  const auto st = bench.status();
  // The watchdog disarmed, and it was the 100 ms one (how fast the host reacts on a loaded
  // machine is vsa-hw-bench's business, not a unit test's).
  EXPECT_EQ(st.reason, DisarmReason::kWatchdog) << st.message;
  EXPECT_NE(st.message.find("no valid telemetry for 100 ms (100 periods)"), std::string::npos)
      << st.message;
  std::this_thread::sleep_for(50ms);  // frames already in flight have arrived by now
  EXPECT_FALSE(bench.arm()) << "arming must wait for fresh telemetry";
  // Once the rig answers again the loop is usable again.
  r.rig->set_silent(false);
  EXPECT_TRUE(eventually([&] { return bench.arm(); }, 2000ms));
  EXPECT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  bench.stop();
}

TEST(Bench, HostStopsRigGoesToZeroTorqueWithinItsWatchdog) {
  auto opt = rig_options();
  opt.watchdog_s = 0.1;
  PtyRig r(opt);
  boost::asio::io_context io;
  auto host = vsa::hw::make_serial_transport(r.pty.slave_path(), 0);
  host->open(io);
  std::atomic<bool> info{false};
  host->async_read(
      [&](const proto::Message& m) {
        if (m.type == proto::MsgType::kRigInfo) info = true;
      },
      [](const std::string&) {});
  host->write(proto::make_message(proto::Hello{}));
  for (int i = 0; i < 200 && !info; ++i) io.run_for(5ms);
  ASSERT_TRUE(info);
  // Command 2 N·m for 200 ms, then fall silent without disabling (a crashed host).
  for (std::uint16_t k = 0; k < 200; ++k) {
    proto::Command c;
    c.seq = k;
    c.flags = proto::kCmdEnable;
    c.torque_pm = 500;  // 2 N·m
    host->write(proto::make_message(c));
    io.run_for(1ms);
  }
  const auto before = r.rig->status();
  EXPECT_TRUE(before.enabled);
  EXPECT_DOUBLE_EQ(before.T_pm, 2.0);
  ASSERT_TRUE(eventually([&] { return !r.rig->status().enabled; }, 2000ms));
  const auto after = r.rig->status();
  EXPECT_EQ(after.T_pm, 0.0);
  EXPECT_EQ(after.watchdog_trips, 1u);
  EXPECT_TRUE(after.faults & proto::kFaultWatchdog);
  // In rig time (deterministic, whatever the machine's load): the watchdog, within a period.
  EXPECT_NEAR(after.last_trip_time - after.last_command_time, 0.1, 1.5e-3);
}

TEST(Bench, CorruptedBytesAreCountedAndTheLoopGoesOn) {
  vsa::hw::RigOptions opt = rig_options();
  opt.impairments.corrupt_probability = 0.05;
  opt.impairments.seed = 11;
  PtyRig r(opt);
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), config());
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_TRUE(run_for_rig_time(*r.rig, 1.0));
  const auto st = next_snapshot(bench);
  bench.stop();
  EXPECT_EQ(st.state, BenchState::kArmed) << st.message;
  EXPECT_GT(st.link.rejected, 10u);
  EXPECT_GT(st.link.crc_errors + st.link.counters.decode.cobs, 0u);
  // Every corrupted telemetry frame shows up as a sequence gap, none is acted on.
  EXPECT_GE(st.link.dropped + 2, st.link.rejected / 2);
  EXPECT_GT(st.link.telemetry, 300u);
}

TEST(Bench, PortDisappearingStopsWithAClearMessageAndTheLogIsIntact) {
  PtyRig r;
  const auto csv = vsa::test::unique_temp("vsa_bench_port_gone", ".csv");
  vsa::hw::CsvLogger log(csv, {{"test", "port gone"}});
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), config());
  bench.set_sink(&log);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.3));
  r.rig->close_port();
  r.pty.close_master();
  ASSERT_EQ(bench.wait_for({BenchState::kError}, 3), BenchState::kError);
  const auto st = bench.status();
  EXPECT_EQ(st.reason, DisarmReason::kLinkError);
  EXPECT_NE(st.message.find("disappeared"), std::string::npos) << st.message;
  bench.stop();
  log.close({{"end", st.message}});
  const auto parsed = vsa::hw::read_bench_csv(csv);
  EXPECT_GT(parsed.rows.size(), 50u);
  EXPECT_EQ(parsed.rows.size(), log.rows_written());
  std::ifstream side(log.sidecar_path());
  const auto j = nlohmann::json::parse(side);
  EXPECT_TRUE(j.at("complete").get<bool>());
  EXPECT_NE(j.at("end").get<std::string>().find("disappeared"), std::string::npos);
  std::filesystem::remove(csv);
  std::filesystem::remove(log.sidecar_path());
}

TEST(Bench, EStopLatchesZeroTorqueUntilCleared) {
  PtyRig r;
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), config());
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_TRUE(eventually([&] { return r.rig->status().enabled; }));
  bench.estop();
  ASSERT_EQ(bench.wait_for({BenchState::kEStopped}, 2), BenchState::kEStopped);
  EXPECT_EQ(bench.status().reason, DisarmReason::kEStop);
  ASSERT_TRUE(eventually([&] { return !r.rig->status().enabled; }, 1000ms));
  EXPECT_FALSE(bench.arm());
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.05));
  EXPECT_FALSE(r.rig->status().enabled);
  drain(bench);
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.05));
  for (const auto& s : drain(bench)) {
    EXPECT_FALSE(s.armed);
    EXPECT_EQ(s.T_cmd, 0.0);
  }
  bench.clear_estop();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 2), BenchState::kDisarmed);
  EXPECT_TRUE(bench.arm());
  bench.stop();
}

namespace {

struct Disarmed {
  vsa::hw::BenchStatus status;
  std::vector<vsa::hw::BenchSample> samples;
  bool rig_enabled_after = true;  // the rig's drive, once the host had disarmed
};

// Arms `law` against the virtual rig and returns how the loop ended (10 s at most), with every
// cycle it emitted and whether the rig's drive was still enabled afterwards.
Disarmed run_until_disarmed(ScriptedController::Law law, vsa::hw::BenchConfig cfg = config(),
                            const std::function<void(BenchLoop&)>& while_armed = {}) {
  PtyRig r;
  Disarmed d;
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(std::move(law)), cfg);
  bench.start();
  EXPECT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  EXPECT_TRUE(bench.arm());
  EXPECT_EQ(bench.wait_for({BenchState::kArmed}, 5), BenchState::kArmed);
  EXPECT_TRUE(eventually([&] { return r.rig->status().enabled; }));
  if (while_armed) while_armed(bench);
  EXPECT_NE(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 10), BenchState::kArmed);
  d.status = bench.status();
  d.rig_enabled_after = !eventually([&] { return !r.rig->status().enabled; }, 2000ms);
  bench.stop();
  d.samples = drain(bench);
  return d;
}

}  // namespace

TEST(Bench, DisarmByTheUserZeroesTheTorqueAndDisablesTheDrive) {
  const auto d = run_until_disarmed(pd_law(), config(), [](BenchLoop& b) {
    std::this_thread::sleep_for(200ms);
    b.disarm();
  });
  EXPECT_EQ(d.status.reason, DisarmReason::kUser) << d.status.reason_text;
  EXPECT_FALSE(d.rig_enabled_after);
  ASSERT_FALSE(d.samples.empty());
  EXPECT_EQ(d.samples.back().T_cmd, 0.0);
}

TEST(Bench, TheVelocityLimitDisarms) {
  auto cfg = config();
  cfg.limits.velocity_rad_s = 0.2;  // the reference moves at up to 2.4 rad/s
  const auto d = run_until_disarmed(pd_law(), cfg);
  EXPECT_EQ(d.status.reason, DisarmReason::kVelocityLimit) << d.status.reason_text;
  EXPECT_NE(d.status.reason_text.find("|omega| ="), std::string::npos) << d.status.reason_text;
  EXPECT_FALSE(d.rig_enabled_after);
}

TEST(Bench, ANonFiniteCommandDisarms) {
  const auto d =
      run_until_disarmed([n = 0](const vsa::Measurement& y, const vsa::ReferenceSample& r) mutable {
        return ++n > 100 ? std::nan("") : pd_law()(y, r);  // after 100 good cycles
      });
  EXPECT_EQ(d.status.reason, DisarmReason::kController);
  EXPECT_NE(d.status.reason_text.find("non-finite"), std::string::npos) << d.status.reason_text;
  EXPECT_FALSE(d.rig_enabled_after);
  for (const auto& s : d.samples) EXPECT_TRUE(std::isfinite(s.T_cmd));
}

TEST(Bench, AControllerThatThrowsDisarms) {
  const auto d =
      run_until_disarmed([n = 0](const vsa::Measurement& y, const vsa::ReferenceSample& r) mutable {
        if (++n > 100) throw std::runtime_error("observer state lost");
        return pd_law()(y, r);
      });
  EXPECT_EQ(d.status.reason, DisarmReason::kController);
  EXPECT_NE(d.status.reason_text.find("controller failed: observer state lost"), std::string::npos)
      << d.status.reason_text;
  EXPECT_FALSE(d.rig_enabled_after);
}

TEST(Bench, ANegativeRunawayIsClampedAndSustainedSaturationDisarms) {
  auto cfg = config();
  cfg.limits.torque_Nm = 0.5;  // holds the load well inside the angle limit
  const auto d = run_until_disarmed(
      [](const vsa::Measurement&, const vsa::ReferenceSample&) { return -50.0; }, cfg);
  EXPECT_EQ(d.status.reason, DisarmReason::kSaturation) << d.status.reason_text;
  double min_cmd = 0.0;
  for (const auto& s : d.samples) min_cmd = std::min(min_cmd, s.T_cmd);
  EXPECT_DOUBLE_EQ(min_cmd, -0.5);
  EXPECT_FALSE(d.rig_enabled_after);
}

TEST(Bench, TheConstructorRefusesLimitsThatCannotProtect) {
  const auto make = [](const vsa::hw::BenchConfig& c) {
    BenchLoop b(vsa::hw::make_fd_transport(::dup(0), "none"),
                std::make_unique<ScriptedController>(pd_law()), c);
  };
  for (double torque : {0.0, -1.0, std::nan(""), 200.0}) {
    auto c = config();
    c.limits.torque_Nm = torque;
    EXPECT_THROW(make(c), std::invalid_argument) << "torque limit " << torque;
  }
  auto c = config();
  c.limits.angle_rad = 0.0;
  EXPECT_THROW(make(c), std::invalid_argument);
  c = config();
  c.limits.velocity_rad_s = std::nan("");
  EXPECT_THROW(make(c), std::invalid_argument);
  c = config();
  c.watchdog_periods = 0;
  EXPECT_THROW(make(c), std::invalid_argument);
  c = config();
  c.telemetry_rate_hz = 0;
  EXPECT_THROW(make(c), std::invalid_argument);
}

TEST(Bench, TorqueIsClampedAndTheAngleLimitDisarms) {
  PtyRig r;
  auto cfg = config();
  cfg.limits.torque_Nm = 1.5;
  cfg.limits.angle_rad = 0.15;  // 1.5 N·m holds the load near 0.27 rad: it must cross this
  // A runaway law: far more torque than allowed, always the same way.
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(
                      [](const vsa::Measurement&, const vsa::ReferenceSample&) { return 50.0; }),
                  cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  EXPECT_EQ(bench.status().reason, DisarmReason::kAngleLimit)
      << bench.status().message << "; rig sent " << r.rig->status().telemetry_sent << ", overruns "
      << r.rig->status().overruns << ", rig time " << r.rig->status().rig_time << ", tx dropped "
      << r.rig->status().link.tx_dropped << ", host got " << bench.status().link.telemetry;
  bench.stop();
  double max_cmd = 0.0, max_meas = 0.0;
  bool saturated = false;
  for (const auto& s : drain(bench)) {
    max_cmd = std::max(max_cmd, std::abs(s.T_cmd));
    max_meas = std::max(max_meas, std::abs(s.T_meas));
    saturated = saturated || s.saturated;
  }
  EXPECT_DOUBLE_EQ(max_cmd, 1.5);
  EXPECT_NEAR(max_meas, 1.5, 1e-3);
  EXPECT_TRUE(saturated);
}

TEST(Bench, LiveGainsGoThroughTheMailbox) {
  PtyRig r;
  auto ctl = std::make_unique<ScriptedController>(pd_law());
  auto* c = ctl.get();
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0), std::move(ctl), config());
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  vsa::ControllerGains g;
  for (int i = 1; i <= 100; ++i) {
    g.Kp = i;
    bench.set_gains(g);  // a slider dragged: only the latest value matters
  }
  ASSERT_TRUE(eventually([&] { return c->last_Kp == 100.0; }));
  EXPECT_LT(c->gain_sets, 100) << "a mailbox, not a queue";
  g.Kp = -1.0;  // rejected by the controller: reported, loop unaffected
  bench.set_gains(g);
  ASSERT_TRUE(eventually(
      [&] { return bench.status().message.find("gains rejected") != std::string::npos; }));
  EXPECT_EQ(c->last_Kp, 100.0);
  EXPECT_EQ(bench.state(), BenchState::kDisarmed);
  const auto history = bench.gain_history();
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(static_cast<int>(history.size()), c->gain_sets.load()) << "rejected ones not listed";
  EXPECT_EQ(history.back().gains.Kp, 100.0);
  for (std::size_t i = 1; i < history.size(); ++i) {
    EXPECT_GE(history[i].host_time, history[i - 1].host_time);
    EXPECT_GT(history[i].gains.Kp, history[i - 1].gains.Kp);
  }
  bench.stop();
}

TEST(Bench, SlcanLinesEndToEndThroughTheBenchLoop) {
  // SLCAN's 't' lines both ways, the adapter's set-up answered, the law tracking through them.
  // Over a socket pair in lockstep (TransportSlcan.* test the lines; a pty adds only the tty
  // layer): in real time the tracking bound measured the loaded host's lateness (max |e1|
  // 0.126 rad, 1 run in 9 as a non-root user under two CPU hogs, 2026-12-17), and in lockstep
  // a pty's frame held back by the tty layer stalls the loop (docs/architecture.md).
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  ::signal(SIGPIPE, SIG_IGN);  // a write after the peer closed fails instead of ending the test
  vsa::hw::RigOptions opt = rig_options();
  opt.lockstep = true;
  vsa::hw::VirtualRig rig(
      rig_scenario(),
      vsa::hw::make_slcan_fd_transport(sv[0], "rig-slcan", vsa::hw::SlcanRole::kAdapter), opt);
  rig.start();
  BenchLoop bench(vsa::hw::make_slcan_fd_transport(sv[1], "host-slcan", vsa::hw::SlcanRole::kHost),
                  std::make_unique<ScriptedController>(pd_law()), config());
  ASSERT_NO_FATAL_FAILURE(arm_for_a_second(bench, rig));
  double max_e = 0.0;
  for (const auto& s : drain(bench)) {
    if (s.armed && s.t > 0.3) max_e = std::max(max_e, std::abs(s.e1));
  }
  EXPECT_LT(max_e, 0.05);
}

TEST(Bench, SocketCanThroughASocketPairEndToEnd) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  vsa::hw::VirtualRig rig(rig_scenario(), vsa::hw::make_can_fd_transport(sv[0], "rig-can"),
                          rig_options());
  rig.start();
  BenchLoop bench(vsa::hw::make_can_fd_transport(sv[1], "host-can"),
                  std::make_unique<ScriptedController>(pd_law()), config());
  ASSERT_NO_FATAL_FAILURE(arm_for_a_second(bench, rig));
}

TEST(Bench, HostTimerPacingKeepsCommandingWhenTelemetryPauses) {
  auto opt = rig_options();
  opt.watchdog_s = 2.0;
  PtyRig r(opt);
  auto cfg = config();
  cfg.pacing = vsa::hw::BenchPacing::kHostTimer;
  cfg.watchdog_periods = 3000;
  cfg.max_rig_watchdog_s = 2.5;  // the rig's own watchdog is 2 s here
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.3));
  r.rig->set_silent(true);
  // Two snapshots into the silence (the first may hold frames that were in flight), then one
  // more, 250 ms of host time later.
  next_snapshot(bench);
  const auto a = next_snapshot(bench);
  const auto b = next_snapshot(bench);
  EXPECT_EQ(b.link.telemetry, a.link.telemetry) << "the rig is silent";
  EXPECT_GT(b.link.commands, a.link.commands + 50) << "the host timer keeps commanding";
  EXPECT_GT(b.link.missed_cycles, a.link.missed_cycles + 50);
  r.rig->set_silent(false);
  ASSERT_TRUE(eventually([&] { return bench.status().link.telemetry > b.link.telemetry + 50; }));
  const auto c = bench.status();
  bench.stop();
  EXPECT_EQ(c.state, BenchState::kArmed) << c.message;
  EXPECT_GT(c.link.telemetry, b.link.telemetry + 50);
  double max_e = 0.0;
  for (const auto& s : drain(bench)) {
    if (s.armed && s.t > 0.3 && s.t < 0.55) max_e = std::max(max_e, std::abs(s.e1));
  }
  EXPECT_LT(max_e, 0.05);
}

TEST(Bench, TelemetryPacingCountsEveryPeriodOfAPauseAsMissed) {
  PtyRig r;
  auto cfg = config();
  cfg.watchdog_periods = 3000;
  BenchLoop bench(vsa::hw::make_serial_transport(r.pty.slave_path(), 0),
                  std::make_unique<ScriptedController>(pd_law()), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  const auto a = next_snapshot(bench);
  r.rig->set_silent(true);
  ASSERT_TRUE(run_for_rig_time(*r.rig, 0.3));  // the gap: 300 ms of the rig's clock
  r.rig->set_silent(false);
  // A snapshot with telemetry from after the gap.
  ASSERT_TRUE(eventually([&] { return bench.status().link.telemetry > a.link.telemetry + 50; }));
  const auto b = bench.status();
  bench.stop();
  // A 300 ms gap at 1 kHz is ~300 missed cycles (one per period without telemetry), not one.
  EXPECT_GE(b.link.missed_cycles, a.link.missed_cycles + 290);
  EXPECT_EQ(b.link.dropped, a.link.dropped) << "a silent rig sends nothing: no sequence gap";
}
