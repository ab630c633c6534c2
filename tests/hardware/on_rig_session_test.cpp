// The host's on-rig session (vsa::hw::OnRigSession, issue 12 part 4) against the virtual rig: the
// rig core runs the loop on its own plant time; the rig's end of the link records every message
// the host sent (as the rig decoded it) and, on request, lies: a version-1 rig, absurd samples, a
// frozen clock, silence, another host. Waits are on states and messages, bounded generously (a
// loaded two-core machine, ASan); the suite is OnRig so that the TSan preset leaves it out with
// the other real-time virtual-rig tests.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../scratch.hpp"
#include "forwarding_link.hpp"
#include "max_abs_e1.hpp"
#include "socket_link.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/on_rig_session.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace proto = vsa::proto;
using namespace std::chrono_literals;
using vsa::hw::OnRigSession;
using vsa::hw::OnRigState;

namespace {

// The rig's end of the link: records what the host sent; rewrites the rig's Samples with `lie`
// (from the moment it is set; returning false drops the frame), RigInfo as a version-1 rig would
// answer (none to a version-2 Hello, version 1 to a version-1 Hello), and injects messages.
class RigLink : public vsa::test::ForwardingLink {
 public:
  using Lie = std::function<bool(proto::Samples&)>;
  explicit RigLink(std::unique_ptr<vsa::hw::Transport> inner, bool v1_only = false)
      : ForwardingLink(std::move(inner)), v1_only_(v1_only) {}

  void write(const proto::Message& m) override {
    proto::Message out = m;
    std::vector<proto::Message> injected;
    {
      std::lock_guard<std::mutex> lock(mu_);
      injected.swap(injected_);
      if (out.type == proto::MsgType::kSamples && lie_) {
        lied_ = true;
        if (!lie_(out.samples)) return;
      }
      if (out.type == proto::MsgType::kRigInfo && v1_only_) {
        if (last_hello_version_ != 1) return;  // a version-1 rig cannot decode a v2 Hello
        out.rig_info.version = 1;
      }
    }
    for (const proto::Message& x : injected) inner().write(x);
    inner().write(out);
  }
  void async_read(MessageHandler on_message, ErrorHandler on_error) override {
    inner().async_read(
        [this, on_message](const proto::Message& m) {
          {
            std::lock_guard<std::mutex> lock(mu_);
            received_.push_back({m, lied_});
            if (m.type == proto::MsgType::kHello) last_hello_version_ = m.hello.version;
          }
          // A version-1 rig never sees version 2's messages (it counts them as unknown).
          if (v1_only_ && static_cast<std::uint8_t>(m.type) > proto::kMaxMsgTypeV1) return;
          on_message(m);
        },
        std::move(on_error));
  }
  std::string describe() const override { return "recorded " + inner().describe(); }

  void lie(Lie f) {
    std::lock_guard<std::mutex> lock(mu_);
    lie_ = std::move(f);
  }
  // A message another host would put on the wire: written on the rig's thread, before the rig's
  // next message (the transport is the rig thread's alone).
  void inject(const proto::Message& m) {
    std::lock_guard<std::mutex> lock(mu_);
    injected_.push_back(m);
  }
  // What the rig receives from now on counts as after the lie.
  void mark() {
    std::lock_guard<std::mutex> lock(mu_);
    lied_ = true;
  }

  struct Received {
    proto::Message m;
    bool after_lie = false;
  };
  std::vector<Received> received() const {
    std::lock_guard<std::mutex> lock(mu_);
    return received_;
  }

 private:
  bool v1_only_;
  mutable std::mutex mu_;
  Lie lie_;
  bool lied_ = false;
  int last_hello_version_ = 0;
  std::vector<Received> received_;
  std::vector<proto::Message> injected_;
};

vsa::Scenario fig7_at_10kHz_with_encoder_velocity(double duration_s) {
  const std::string file = std::string(VSA_RESOURCE_DIR) + "/studies/fig7_tracking_constant_k.json";
  return vsa::load_study(file, {"loop.sample_period=1e-4", "loop.velocity_source=encoder",
                                "sim.duration=" + std::to_string(duration_s)})
      .variants.at(0)
      .scenario;
}

// Low stiffness and the DOB-SMC law with gains that hold at 1 kHz: cheap for the lying-rig tests.
vsa::Scenario slow_scenario() {
  vsa::Scenario s;
  s.name = "on-rig-session";
  s.stiffness = vsa::StiffnessProfile::constant(5.0);
  s.controller = vsa::ControllerGains{};
  s.controller.kp1 = 150.0;
  s.controller.kp2 = 5.0;
  s.sim.duration = 3.0;
  return s;
}

// The virtual rig behind a RigLink on a socket link (the session's logic, not the tty:
// socket_link.hpp), and the host's session on the other end.
struct Bench {
  RigLink* link = nullptr;
  std::unique_ptr<vsa::hw::VirtualRig> rig;
  std::unique_ptr<OnRigSession> session;

  Bench(const vsa::Scenario& sc, vsa::hw::OnRigConfig cfg, vsa::hw::RigOptions o = {},
        bool v1_only = false) {
    // Both ends at the CLI's SCHED_FIFO default where the process may (root, as in CI): on a
    // busy machine a starved reader loses frames once the link's buffer is full, and a starved
    // rig falls behind real time; neither is what these tests are about.
    cfg.realtime_priority = 30;
    o.realtime_priority = 30;
    vsa::test::SocketLink ends = vsa::test::socket_link();
    auto l = std::make_unique<RigLink>(std::move(ends.rig), v1_only);
    link = l.get();
    rig = std::make_unique<vsa::hw::VirtualRig>(sc, std::move(l), o);
    rig->start();
    session = std::make_unique<OnRigSession>(std::move(ends.host), sc, cfg);
  }
  ~Bench() {
    session->stop();
    rig->stop();
  }
  void connect_and_arm() {
    session->start();
    ASSERT_EQ(session->wait_for({OnRigState::kReady, OnRigState::kFailed}, 20), OnRigState::kReady)
        << session->status().reason;
    ASSERT_TRUE(session->arm());
    ASSERT_EQ(session->wait_for({OnRigState::kArmed, OnRigState::kFailed}, 20), OnRigState::kArmed)
        << session->status().reason;
  }
  // Waits (bounded in wall time: a failure bound only) until the rig's loop time reaches t_s.
  void run_until(double t_s) {
    const auto end = std::chrono::steady_clock::now() + 120s;
    while (session->status().stats.loop_time_s < t_s && std::chrono::steady_clock::now() < end &&
           session->state() == OnRigState::kArmed) {
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_EQ(session->state(), OnRigState::kArmed) << session->status().reason;
    ASSERT_GE(session->status().stats.loop_time_s, t_s);
  }
};

std::vector<vsa::hw::BenchSample> drain(OnRigSession& s) {
  std::vector<vsa::hw::BenchSample> out;
  vsa::hw::BenchSample x;
  while (s.pop_sample(x)) out.push_back(x);
  return out;
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

using vsa::test::max_abs_e1;

std::vector<proto::Command> commands(const std::vector<RigLink::Received>& rx, bool after_lie) {
  std::vector<proto::Command> out;
  for (const auto& r : rx)
    if (r.m.type == proto::MsgType::kCommand && r.after_lie == after_lie)
      out.push_back(r.m.command);
  return out;
}
std::size_t count(const std::vector<RigLink::Received>& rx, proto::MsgType t) {
  return static_cast<std::size_t>(std::count_if(
      rx.begin(), rx.end(), [t](const RigLink::Received& r) { return r.m.type == t; }));
}

// Figure 7's paper gains need up to 77 N·m at 10 kHz: the host's limit (default 10 N·m) is raised
// to the wire's range so that the loop is the simulation's, which has no limit.
vsa::hw::OnRigConfig fig7_config() {
  vsa::hw::OnRigConfig c;  // 10 kHz, decimation 2, heartbeat timeout 1 s
  c.limits.torque_Nm = 100.0;
  return c;
}

vsa::hw::RigOptions estimated_velocity(const vsa::Scenario& sc) {
  vsa::hw::RigOptions o;
  o.velocity = vsa::hw::RigVelocity::kEstimated;  // θ̇ from counts, as loop.velocity_source
  o.velocity_cutoff_Hz = sc.loop.velocity_cutoff_Hz;
  o.torque_limit_Nm = 0.0;  // the simulation has no drive limit either
  return o;
}

}  // namespace

// (a) Figure 7 with DOB-SMC and the paper's gains on the rig at 10 kHz through the session: the
// uploads as the host sent them, the tracking of vsa::run at the same rate, the log gap-free at
// the decimated rate, and the rig left disarmed at zero torque.
TEST(OnRig, TheSessionRunsFigure7At10kHzOnTheRigAsTheSimulationAndLogsEverySample) {
  const vsa::Scenario sc = fig7_at_10kHz_with_encoder_velocity(1.0);
  Bench b(sc, fig7_config(), estimated_velocity(sc));
  const std::string csv = vsa::test::unique_temp("vsa_on_rig_session", ".csv").string();
  vsa::hw::CsvLogger log(csv, {{"mode", "on-rig"}});
  b.session->set_sink(&log);
  ASSERT_NO_FATAL_FAILURE(b.connect_and_arm());
  ASSERT_NO_FATAL_FAILURE(b.run_until(1.0));
  b.session->disarm();
  ASSERT_EQ(b.session->wait_for({OnRigState::kReady, OnRigState::kFailed}, 5), OnRigState::kReady);
  const auto st = b.session->status();
  b.session->stop();
  log.close();
  EXPECT_EQ(st.stats.gaps, 0u);
  EXPECT_EQ(st.stats.out_of_order, 0u);

  // What the host sent, in order: Hello v2, Mode (10 kHz, decimation 2, 1000 ms), Gains,
  // Reference, Stiffness, the arming Command, and last disarms; heartbeats from the accepted Mode
  // on, in between.
  const auto all = b.link->received();
  std::vector<RigLink::Received> rx;
  for (const auto& r : all)
    if (r.m.type != proto::MsgType::kHeartbeat) rx.push_back(r);
  ASSERT_GE(rx.size(), 6u);
  EXPECT_EQ(rx[0].m.type, proto::MsgType::kHello);
  EXPECT_EQ(rx[0].m.hello.version, proto::kProtocolVersion2);
  ASSERT_EQ(rx[1].m.type, proto::MsgType::kMode);
  EXPECT_EQ(rx[1].m.mode.mode, static_cast<std::uint8_t>(proto::ControlMode::kOnRig));
  EXPECT_EQ(rx[1].m.mode.control_rate_hz, 10000);
  EXPECT_EQ(rx[1].m.mode.decimation, 2);
  EXPECT_EQ(rx[1].m.mode.heartbeat_ms, 1000);
  EXPECT_EQ(rx[2].m.type, proto::MsgType::kGains);
  EXPECT_EQ(rx[3].m.type, proto::MsgType::kReference);
  EXPECT_EQ(rx[4].m.type, proto::MsgType::kStiffness);
  // One enable, then only disarms (disarm() and stop()'s).
  const auto cmds = commands(rx, false);
  ASSERT_GE(cmds.size(), 2u);
  EXPECT_EQ(cmds.front().flags, proto::kCmdEnable);
  for (std::size_t i = 1; i < cmds.size(); ++i) EXPECT_EQ(cmds[i].flags, 0) << i;
  // Heartbeats every 10 ms of host time for at least the loop's 1 s (the rig ran in between).
  EXPECT_GE(count(all, proto::MsgType::kHeartbeat), 50u);
  EXPECT_GT(st.stats.heartbeats, 0u);
  EXPECT_EQ(b.rig->status().T_pm, 0.0);
  EXPECT_FALSE(b.rig->status().enabled);

  // The log: every armed row 200 µs of loop time after the previous one, none missing.
  const auto rows = vsa::hw::samples_from_log(vsa::hw::read_bench_csv(csv));
  std::vector<vsa::hw::BenchSample> armed;
  for (const auto& r : rows)
    if (r.armed) armed.push_back(r);
  ASSERT_GE(armed.size(), 5000u);
  for (std::size_t i = 1; i < armed.size(); ++i) {
    ASSERT_NEAR(armed[i].t - armed[i - 1].t, 2e-4, 1e-9) << "row " << i;
  }
  EXPECT_EQ(armed.front().theta_d, armed.front().theta - armed.front().e1);
  const double rig_max = max_abs_e1(rows, 0.5, 1.0);
  const double sim_max = max_abs_e1(vsa::run(sc), 0.5, 1.0);
  ASSERT_GT(sim_max, 0.0);
  EXPECT_NEAR(rig_max, sim_max, 0.1 * sim_max) << "rig " << rig_max << " rad, sim " << sim_max;
  RecordProperty("rig_max_e1_rad", sci(rig_max));
  RecordProperty("sim_max_e1_rad", sci(sim_max));
  std::remove(csv.c_str());
  std::remove((csv + ".json").c_str());
}

// (b) The host's own check refuses gains outside the LMI band before anything is sent.
TEST(OnRig, TheHostRefusesALiveGainUploadOutsideTheLmiBandWithoutSendingIt) {
  const vsa::Scenario sc = slow_scenario();
  vsa::hw::OnRigConfig cfg;
  cfg.settings.control_rate_hz = 1000;
  cfg.settings.decimation = 1;
  Bench b(sc, cfg);
  b.session->start();
  ASSERT_EQ(b.session->wait_for({OnRigState::kReady, OnRigState::kFailed}, 20), OnRigState::kReady)
      << b.session->status().reason;
  vsa::ControllerGains bad = sc.controller;
  bad.X = 3.96;  // above (1 + √(1 − ξΩ))/ξ = 3.949
  const auto a = b.session->upload_gains(bad);
  EXPECT_FALSE(a.accepted);
  EXPECT_EQ(a.text.rfind("refused by the host: ", 0), 0u) << a.text;
  EXPECT_NE(a.text.find("X"), std::string::npos) << a.text;
  EXPECT_EQ(b.session->status().gains.X, sc.controller.X);
  EXPECT_EQ(count(b.link->received(), proto::MsgType::kGains), 1u) << "only the first upload";
}

// (b) Past the host's check, the rig refuses them while its loop runs: the Ack's reason comes
// back as text, the gains in force stay, and the tracking over the rest of the run is the
// simulation's with the original gains. Valid gains are accepted at a rig time.
TEST(OnRig, ALiveGainUploadOutsideTheLmiBandIsRejectedByTheRigAndTheTrackingStays) {
  const vsa::Scenario sc = fig7_at_10kHz_with_encoder_velocity(1.2);
  vsa::hw::OnRigConfig cfg = fig7_config();
  cfg.host_gain_check = false;  // the rig's check alone decides
  Bench b(sc, cfg, estimated_velocity(sc));
  ASSERT_NO_FATAL_FAILURE(b.connect_and_arm());
  ASSERT_NO_FATAL_FAILURE(b.run_until(0.4));
  const auto same = b.session->upload_gains(sc.controller);
  EXPECT_TRUE(same.accepted) << same.text;
  EXPECT_EQ(same.text.rfind("accepted at rig time ", 0), 0u) << same.text;
  vsa::ControllerGains bad = sc.controller;
  bad.X = 3.96;
  const auto a = b.session->upload_gains(bad);
  EXPECT_FALSE(a.accepted);
  EXPECT_EQ(a.text, "rejected by the rig: controller.X outside the LMI band of Eq. 18");
  EXPECT_EQ(b.session->status().last_ack,
            "Gains rejected by the rig: controller.X outside the LMI band of Eq. 18");
  EXPECT_EQ(b.session->status().gains.X, sc.controller.X);
  const double t_rejected = b.session->status().stats.loop_time_s;
  ASSERT_LT(t_rejected, 0.7) << "the rejection came in time to look at the tracking after it";
  ASSERT_NO_FATAL_FAILURE(b.run_until(1.2));
  const auto rows = drain(*b.session);
  const double rig_max = max_abs_e1(rows, 0.7, 1.2);
  const double sim_max = max_abs_e1(vsa::run(sc), 0.7, 1.2);
  EXPECT_NEAR(rig_max, sim_max, 0.1 * sim_max) << "rig " << rig_max << " rad, sim " << sim_max;
  RecordProperty("rig_max_e1_after_rejection_rad", sci(rig_max));
  RecordProperty("sim_max_e1_rad", sci(sim_max));
  // Both uploads reached the rig, X = 3.96 among them.
  const auto rx = b.link->received();
  EXPECT_EQ(count(rx, proto::MsgType::kGains), 3u);
}

// (d) A rig that speaks version 1 only (no answer to a version-2 Hello, RigInfo version 1 to the
// version-1 one): refused with the reason; no Mode, no Command reached it, nothing armed.
TEST(OnRig, ARigThatSpeaksOnlyVersion1IsRefusedAndNothingIsArmed) {
  const vsa::Scenario sc = slow_scenario();
  vsa::hw::OnRigConfig cfg;
  Bench b(sc, cfg, {}, true);
  b.session->start();
  ASSERT_EQ(b.session->wait_for({OnRigState::kFailed, OnRigState::kReady}, 20),
            OnRigState::kFailed);
  EXPECT_EQ(b.session->status().reason,
            "the rig speaks protocol version 1 only; the on-rig loop needs version 2 (use the host "
            "loop)");
  EXPECT_FALSE(b.session->arm());
  std::this_thread::sleep_for(100ms);
  const auto rx = b.link->received();
  ASSERT_EQ(count(rx, proto::MsgType::kHello), 2u);
  EXPECT_EQ(rx[0].m.hello.version, 2);
  EXPECT_EQ(rx[1].m.hello.version, 1);
  EXPECT_EQ(count(rx, proto::MsgType::kMode), 0u);
  EXPECT_EQ(count(rx, proto::MsgType::kGains), 0u);
  EXPECT_EQ(count(rx, proto::MsgType::kCommand), 0u);
  EXPECT_FALSE(b.rig->status().enabled);
}

namespace {

// (e) Runs armed for 0.2 s of loop time, then the rig lies with `lie`: the session must fail with
// `words` in its reason, and the rig must have received a disarm and no enable after the lie.
void expect_lie_disarms(RigLink::Lie lie, const std::string& words) {
  const vsa::Scenario sc = slow_scenario();
  vsa::hw::OnRigConfig cfg;
  cfg.settings.control_rate_hz = 1000;
  cfg.settings.decimation = 1;
  cfg.limits.torque_Nm = 20.0;
  Bench b(sc, cfg);
  ASSERT_NO_FATAL_FAILURE(b.connect_and_arm());
  ASSERT_NO_FATAL_FAILURE(b.run_until(0.2));
  b.link->lie(std::move(lie));
  ASSERT_EQ(b.session->wait_for({OnRigState::kFailed}, 20), OnRigState::kFailed);
  const std::string reason = b.session->status().reason;
  EXPECT_NE(reason.find(words), std::string::npos) << reason;
  // The repeated disarms go out on the next ticks; then nothing but silence from the host: no
  // heartbeat either, so a rig that ignored the disarm would trip its own watchdog.
  std::this_thread::sleep_for(200ms);
  const std::size_t heartbeats = count(b.link->received(), proto::MsgType::kHeartbeat);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(count(b.link->received(), proto::MsgType::kHeartbeat), heartbeats);
  const auto after = commands(b.link->received(), true);
  ASSERT_FALSE(after.empty()) << "no disarm reached the rig";
  for (const auto& c : after) EXPECT_EQ(c.flags & proto::kCmdEnable, 0) << "command " << c.seq;
  EXPECT_FALSE(b.rig->status().enabled);
  EXPECT_EQ(b.rig->status().T_pm, 0.0);
}

}  // namespace

TEST(OnRig, ASampleBeyondTheHostsAngleLimitDisarms) {
  expect_lie_disarms(
      [](proto::Samples& s) {
        s.s[1].theta = 4'000'000;  // 4 rad, the host's limit is 3.5 rad
        return true;
      },
      "|theta| = 4 rad beyond the host's angle limit 3.5 rad");
}

TEST(OnRig, ASampleTorqueBeyondTheHostsTorqueLimitDisarms) {
  expect_lie_disarms(
      [](proto::Samples& s) {
        s.s[0].torque_pm = 6000;  // 24 N·m, the host's limit is 20 N·m
        return true;
      },
      "|T_pm| = 24 N*m beyond the host's torque limit 20 N*m");
}

TEST(OnRig, AFrozenRigClockDisarms) {
  std::uint32_t frozen = 0;
  expect_lie_disarms(
      [&frozen](proto::Samples& s) {
        if (frozen == 0) frozen = s.rig_time_us;
        s.rig_time_us = frozen;
        return true;
      },
      "the rig's clock stopped");
}

TEST(OnRig, ARigClockThatJumpsAheadOfTheFrameSequenceDisarms) {
  expect_lie_disarms(
      [](proto::Samples& s) {
        s.rig_time_us += 50'000;  // 50 ms ahead from this frame on, with no frame missing
        return true;
      },
      "rig time advanced 52000 us over 1 Samples frame(s), expected 2000 us");
}

TEST(OnRig, ARigThatFallsSilentIsDetectedAndDisarmed) {
  expect_lie_disarms([](proto::Samples&) { return false; }, "the rig is silent");
}

TEST(OnRig, AnotherHostsCommandOnTheLinkDisarms) {
  const vsa::Scenario sc = slow_scenario();
  vsa::hw::OnRigConfig cfg;
  cfg.settings.control_rate_hz = 1000;
  cfg.settings.decimation = 1;
  Bench b(sc, cfg);
  ASSERT_NO_FATAL_FAILURE(b.connect_and_arm());
  proto::Command other;
  other.flags = proto::kCmdEnable;
  b.link->mark();
  b.link->inject(proto::make_message(other));
  ASSERT_EQ(b.session->wait_for({OnRigState::kFailed}, 20), OnRigState::kFailed);
  EXPECT_EQ(b.session->status().reason,
            "another host's Command on this link: two hosts on one rig");
  std::this_thread::sleep_for(100ms);
  const auto after = commands(b.link->received(), true);
  ASSERT_FALSE(after.empty());
  for (const auto& c : after) EXPECT_EQ(c.flags & proto::kCmdEnable, 0);
}

// Version 2's messages over the CAN mapping (Samples are 8 segments, ids up to base + 0x67): a
// whole session through the CAN transports on a socket pair.
TEST(OnRig, TheSessionRunsOverCanFramesOnASocketPair) {
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  const vsa::Scenario sc = slow_scenario();
  vsa::hw::VirtualRig rig(sc, vsa::hw::make_can_fd_transport(sv[0], "rig-can"), {});
  rig.start();
  vsa::hw::OnRigConfig cfg;
  cfg.settings.control_rate_hz = 1000;
  cfg.settings.decimation = 1;
  OnRigSession s(vsa::hw::make_can_fd_transport(sv[1], "host-can"), sc, cfg);
  s.start();
  ASSERT_EQ(s.wait_for({OnRigState::kReady, OnRigState::kFailed}, 20), OnRigState::kReady)
      << s.status().reason;
  ASSERT_TRUE(s.arm());
  ASSERT_EQ(s.wait_for({OnRigState::kArmed, OnRigState::kFailed}, 20), OnRigState::kArmed)
      << s.status().reason;
  const auto end = std::chrono::steady_clock::now() + 60s;
  while (s.status().stats.loop_time_s < 0.3 && std::chrono::steady_clock::now() < end &&
         s.state() == OnRigState::kArmed) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(s.state(), OnRigState::kArmed) << s.status().reason;
  EXPECT_GE(s.status().stats.loop_time_s, 0.3);
  EXPECT_EQ(s.status().stats.gaps, 0u);
  s.stop();
  rig.stop();
}
