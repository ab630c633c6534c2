// The host against a rig that lies (issue 9): the virtual rig on a pty, its link wrapped so that
// it answers the handshake truthfully and then lies in scripted ways — absurd values, a twist no
// drive can produce, clocks that step, jump, freeze or race, an implausible RigInfo — and a host
// that stalls. Every test asserts on the commands the host actually sent, as the rig decoded them
// from the wire: from the first lying frame on, never an enabled or non-zero command (the bound:
// the reply to the first lying frame is already zero torque, disabled).
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <chrono>
#include <csignal>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "forwarding_link.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/telemetry_check.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace proto = vsa::proto;
using namespace std::chrono_literals;
using vsa::hw::BenchLoop;
using vsa::hw::BenchState;
using vsa::hw::DisarmReason;

namespace {

// What one command looked like when it reached the rig.
struct Received {
  proto::Command command{};
  bool after_lie = false;  // the rig had already sent a lying frame
  std::chrono::steady_clock::time_point at{};
};

// The rig's side of the link, lying on request: `lie` rewrites each telemetry frame (from the
// moment it is set), `lie_info` the RigInfo of the handshake. Records every command received.
class LyingLink : public vsa::test::ForwardingLink {
 public:
  using Lie = std::function<void(proto::Telemetry&)>;
  using InfoLie = std::function<void(proto::RigInfo&)>;
  LyingLink(std::unique_ptr<vsa::hw::Transport> inner, InfoLie info_lie)
      : ForwardingLink(std::move(inner)), info_lie_(std::move(info_lie)) {}

  void write(const proto::Message& m) override {
    proto::Message out = m;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (out.type == proto::MsgType::kTelemetry && lie_) {
        lie_(out.telemetry);
        lied_ = true;
      }
      if (out.type == proto::MsgType::kRigInfo && info_lie_) info_lie_(out.rig_info);
    }
    if (out.type == proto::MsgType::kTelemetry) {
      std::lock_guard<std::mutex> lock(mu_);
      sent_.push_back(std::chrono::steady_clock::now());
    }
    inner().write(out);
    std::optional<proto::Message> extra;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (out.type == proto::MsgType::kTelemetry) extra = std::exchange(inject_, std::nullopt);
      if (extra) lied_ = true;
    }
    if (extra) inner().write(*extra);
  }
  void async_read(MessageHandler on_message, ErrorHandler on_error) override {
    inner().async_read(
        [this, on_message](const proto::Message& m) {
          if (m.type == proto::MsgType::kCommand) {
            std::lock_guard<std::mutex> lock(mu_);
            received_.push_back({m.command, lied_, std::chrono::steady_clock::now()});
          }
          on_message(m);
        },
        std::move(on_error));
  }
  std::string describe() const override { return "lying " + inner().describe(); }

  // Sends `m` after the next telemetry frame (on the rig's thread), as another node would.
  void inject(const proto::Message& m) {
    std::lock_guard<std::mutex> lock(mu_);
    inject_ = m;
  }
  void lie(Lie f) {
    std::lock_guard<std::mutex> lock(mu_);
    lie_ = std::move(f);
  }
  std::vector<Received> received() const {
    std::lock_guard<std::mutex> lock(mu_);
    return received_;
  }
  std::vector<std::chrono::steady_clock::time_point> sent() const {
    std::lock_guard<std::mutex> lock(mu_);
    return sent_;
  }

 private:
  InfoLie info_lie_;
  mutable std::mutex mu_;
  Lie lie_;
  std::optional<proto::Message> inject_;
  bool lied_ = false;
  std::vector<Received> received_;
  std::vector<std::chrono::steady_clock::time_point> sent_;
};

// The host's side of the link with a stall on request: a handler that blocks the host's control
// thread, as a descheduled process would. Records every command the host wrote, and whether the
// stall had ended.
class StallingLink : public vsa::test::ForwardingLink {
 public:
  explicit StallingLink(std::unique_ptr<vsa::hw::Transport> inner)
      : ForwardingLink(std::move(inner)) {}
  void open(boost::asio::io_context& io) override {
    io_ = &io;
    inner().open(io);
  }
  void write(const proto::Message& m) override {
    if (m.type == proto::MsgType::kCommand) {
      std::lock_guard<std::mutex> lock(mu_);
      written_.push_back({m.command, stalled_});
    }
    inner().write(m);
  }

  void stall(std::chrono::milliseconds d) {
    boost::asio::post(*io_, [this, d] {
      std::this_thread::sleep_for(d);
      std::lock_guard<std::mutex> lock(mu_);
      stalled_ = true;
    });
  }
  std::vector<Received> written() const {
    std::lock_guard<std::mutex> lock(mu_);
    return written_;
  }

 private:
  boost::asio::io_context* io_ = nullptr;
  mutable std::mutex mu_;
  bool stalled_ = false;
  std::vector<Received> written_;
};

// The host's side of the link, as the host's clock saw it: when each telemetry frame arrived
// (steady clock, taken microseconds before the loop takes its own) with the stamp it carried, and
// each command the host wrote, in one ordered record.
class HostRecordingLink : public vsa::test::ForwardingLink {
 public:
  struct Event {
    bool is_command = false;
    std::chrono::steady_clock::time_point at{};
    std::uint32_t rig_time_us = 0;  // telemetry
    proto::Command command{};       // command
  };
  explicit HostRecordingLink(std::unique_ptr<vsa::hw::Transport> inner)
      : ForwardingLink(std::move(inner)) {}
  void write(const proto::Message& m) override {
    if (m.type == proto::MsgType::kCommand)
      record({true, std::chrono::steady_clock::now(), 0, m.command});
    inner().write(m);
  }
  void async_read(MessageHandler on_message, ErrorHandler on_error) override {
    inner().async_read(
        [this, on_message](const proto::Message& m) {
          // The loop's clock check starts at the first frame after the rig's info: so here.
          if (m.type == proto::MsgType::kRigInfo) rig_info_seen_ = true;
          if (m.type == proto::MsgType::kTelemetry && rig_info_seen_) {
            record({false, std::chrono::steady_clock::now(), m.telemetry.rig_time_us, {}});
          }
          on_message(m);
        },
        std::move(on_error));
  }

  std::vector<Event> events() const {
    std::lock_guard<std::mutex> lock(mu_);
    return events_;
  }

 private:
  void record(const Event& e) {
    std::lock_guard<std::mutex> lock(mu_);
    events_.push_back(e);
  }
  bool rig_info_seen_ = false;  // the host's reading thread only
  mutable std::mutex mu_;
  std::vector<Event> events_;
};

// The longest time the host's side of the link went without a frame or a command, what came
// before and after it, and what the rig did meanwhile (its frames written, commands received,
// from +t ms after the silence began): what a failure message needs when a loop stopped on its
// watchdog — it told a rig that did not answer from a wire that did not deliver.
std::string silence_seen_by(const HostRecordingLink& host, const LyingLink& rig) {
  const auto ev = host.events();
  std::size_t at = 0;
  double longest = 0.0;
  for (std::size_t i = 1; i < ev.size(); ++i) {
    const double gap = std::chrono::duration<double>(ev[i].at - ev[i - 1].at).count();
    if (gap > longest) longest = gap, at = i;
  }
  if (at == 0) return "no events recorded";
  const auto what = [](const HostRecordingLink::Event& e) {
    return e.is_command ? std::string("a command")
                        : "a frame stamped " + std::to_string(e.rig_time_us) + " us";
  };
  const auto from = ev[at - 1].at, to = ev[at].at;
  const auto ms_after = [from](std::chrono::steady_clock::time_point t) {
    return std::to_string(std::chrono::duration<double>(t - from).count() * 1e3);
  };
  std::string rig_side;
  for (const auto& t : rig.sent()) {
    if (t > from && t < to) rig_side += " wrote a frame at +" + ms_after(t) + " ms;";
  }
  for (const Received& r : rig.received()) {
    if (r.at > from && r.at < to) rig_side += " received a command at +" + ms_after(r.at) + " ms;";
  }
  return "the host's side of the link was silent for " + std::to_string(longest * 1e3) +
         " ms between " + what(ev[at - 1]) + " and " + what(ev[at]) + " (event " +
         std::to_string(at) + " of " + std::to_string(ev.size()) + "); meanwhile the rig" +
         (rig_side.empty() ? std::string(" did nothing") : rig_side);
}

// Low stiffness and the real DOB+SMC law with gains that hold at 1 kHz (a tenth of Table 2's).
vsa::Scenario scenario() {
  vsa::Scenario s;
  s.name = "bench-safety";
  s.stiffness = vsa::StiffnessProfile::constant(5.0);
  s.controller = vsa::ControllerGains{};
  s.controller.kp1 = 150.0;
  s.controller.kp2 = 5.0;
  s.sim.duration = 3.0;
  return s;
}

vsa::hw::BenchConfig config(const vsa::Scenario& sc) {
  vsa::hw::BenchConfig c;
  c.model = vsa::controller_model(sc);
  c.reference = sc.reference;
  c.scenario = sc;
  c.limits.torque_Nm = 20.0;
  c.watchdog_periods = 400;  // generous: the machine stalls; the clock tests need their own
  return c;
}

// The wire between the lying rig and the host. A socket pair by default: the kernel hands a
// socket's bytes to the reader at once, while a pty's go through the tty layer's flip buffer,
// whose work item was seen to wait 400 ms and more for a kernel worker under two CPU hogs (20
// runs as a non-root user, 2026-12-17: the rig wrote its frame 2 ms after the command, the host's
// tty still had 0 bytes to read 150 ms later, and the host rightly disarmed on its 400 ms
// watchdog; 1–7 runs in 150 of one test). These tests are about what the host believes, not the
// tty layer; the pty is kept where the port itself is the point (a second host on it, the
// backlog a port's buffer holds).
enum class Wire : std::uint8_t { kSocketPair, kPty };

struct LyingBench {
  std::optional<vsa::hw::PtyPair> pty;
  LyingLink* link = nullptr;
  std::unique_ptr<vsa::hw::VirtualRig> rig;
  std::unique_ptr<BenchLoop> bench;

  using HostWrap =
      std::function<std::unique_ptr<vsa::hw::Transport>(std::unique_ptr<vsa::hw::Transport>)>;

  explicit LyingBench(LyingLink::InfoLie info_lie = {}, bool lockstep = true,
                      vsa::hw::BenchConfig cfg = config(scenario()), double rig_watchdog_s = 0.5,
                      const HostWrap& wrap_host = {}, Wire wire = Wire::kSocketPair) {
    vsa::hw::RigOptions o;
    o.lockstep = lockstep;  // each command answers the frame before it, however loaded we are
    o.watchdog_s = rig_watchdog_s;
    int rig_fd = -1;
    std::unique_ptr<vsa::hw::Transport> host;
    if (wire == Wire::kPty) {
      pty.emplace();
      rig_fd = pty->release_master();
      host = vsa::hw::make_serial_transport(pty->slave_path(), 0);
    } else {
      // A write to a socket whose peer has closed (the teardown) raises SIGPIPE, which would end
      // the test process; on a pty, like a serial port, it fails with EIO.
      ::signal(SIGPIPE, SIG_IGN);
      int sv[2];
      if (::socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) throw std::runtime_error("socketpair");
      rig_fd = sv[0];
      host = vsa::hw::make_fd_transport(sv[1], "host");
    }
    auto l = std::make_unique<LyingLink>(vsa::hw::make_fd_transport(rig_fd, "lying-rig"),
                                         std::move(info_lie));
    link = l.get();
    rig = std::make_unique<vsa::hw::VirtualRig>(scenario(), std::move(l), o);
    rig->start();
    if (wrap_host) host = wrap_host(std::move(host));
    const vsa::Scenario sc = scenario();
    bench = std::make_unique<BenchLoop>(
        std::move(host), vsa::make_controller(sc.controller, vsa::controller_model(sc)), cfg);
  }
  ~LyingBench() {
    bench->stop();
    rig->stop();
  }

  // Connects, arms and runs armed for `seconds` of rig time.
  void arm_and_run(double seconds) {
    bench->start();
    ASSERT_EQ(bench->wait_for({BenchState::kDisarmed, BenchState::kError}, 10),
              BenchState::kDisarmed)
        << bench->status().message;
    ASSERT_TRUE(bench->arm()) << bench->status().message;
    ASSERT_EQ(bench->wait_for({BenchState::kArmed}, 10), BenchState::kArmed)
        << bench->status().message;
    const double t0 = rig->status().rig_time;
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (rig->status().rig_time < t0 + seconds && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(5ms);
    }
    ASSERT_EQ(bench->state(), BenchState::kArmed) << bench->status().message;
  }

  // Lies from now on; waits for the disarm and 50 more commands. Returns the disarm status.
  vsa::hw::BenchStatus lie_and_wait(LyingLink::Lie lie) {
    link->lie(std::move(lie));
    EXPECT_EQ(bench->wait_for({BenchState::kDisarmed, BenchState::kError}, 10),
              BenchState::kDisarmed);
    const auto status = bench->status();
    const std::size_t n = link->received().size();
    const auto end = std::chrono::steady_clock::now() + 10s;
    while (link->received().size() < n + 50 && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(5ms);
    }
    return status;
  }
};

// From the first lying frame on: zero torque, disabled; and enabled commands before it.
void expect_no_torque_on_lies(const std::vector<Received>& rx) {
  std::size_t before = 0, after = 0;
  for (const Received& r : rx) {
    if (!r.after_lie) {
      before += (r.command.flags & proto::kCmdEnable) != 0 ? 1 : 0;
      continue;
    }
    ++after;
    EXPECT_EQ(r.command.flags & proto::kCmdEnable, 0) << "command " << r.command.seq;
    EXPECT_EQ(r.command.torque_pm, 0) << "command " << r.command.seq;
  }
  EXPECT_GT(before, 100u) << "the loop ran armed before the lie";
  EXPECT_GE(after, 50u) << "commands after the lie were seen";
}

constexpr std::int32_t kMicro = 1'000'000;  // counts per rad (and per rad/s)

// Runs armed for 0.3 s, then lies with `lie`: the loop must disarm for `reason`, say `words`, and
// never command torque on a lying frame.
void expect_lie_disarms(LyingLink::Lie lie, DisarmReason reason, const std::string& words) {
  LyingBench s;
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  const auto st = s.lie_and_wait(std::move(lie));
  EXPECT_EQ(st.reason, reason) << to_string(st.reason) << ": " << st.reason_text;
  EXPECT_NE(st.reason_text.find(words), std::string::npos) << st.reason_text;
  expect_no_torque_on_lies(s.link->received());
}

}  // namespace

TEST(BenchSafety, AMotorAngleOfAThousandRadiansDisarmsInThatCycle) {
  expect_lie_disarms([](proto::Telemetry& t) { t.theta_pm = 1000 * kMicro; },
                     DisarmReason::kTelemetry, "twist");
}

// Cases that held before issue 9, now against the lying rig too.
TEST(BenchSafety, AnAbsurdLoadAngleDisarmsInThatCycle) {
  expect_lie_disarms([](proto::Telemetry& t) { t.theta = 1000 * kMicro; },
                     DisarmReason::kAngleLimit, "|theta| = 1000 rad above the limit");
}

TEST(BenchSafety, AnAbsurdLoadVelocityDisarmsInThatCycle) {
  expect_lie_disarms([](proto::Telemetry& t) { t.omega = 500 * kMicro; },
                     DisarmReason::kVelocityLimit, "|omega| = 500 rad/s above the limit");
}

TEST(BenchSafety, AMotorVelocityAtTheInt32MaximumDisarms) {
  expect_lie_disarms([](proto::Telemetry& t) { t.omega_pm = INT32_MAX; }, DisarmReason::kTelemetry,
                     "omega_pm");
}

TEST(BenchSafety, ATwistNoDriveWithinTheTorqueLimitCanProduceDisarms) {
  // 20 mrad through K_a = 13752 N·m/rad would take 275 N·m; the host's limit is 20 N·m.
  expect_lie_disarms([](proto::Telemetry& t) { t.theta_pm = t.theta + 20'000; },
                     DisarmReason::kTelemetry, "twist");
}

TEST(BenchSafety, ALoadAngleThatTeleportsWithinTheLimitDisarms) {
  // Both angles move 1 rad in one 1 ms frame (the twist stays plausible): 1000 rad/s.
  expect_lie_disarms(
      [](proto::Telemetry& t) {
        t.theta += kMicro;
        t.theta_pm += kMicro;
      },
      DisarmReason::kTelemetry, "theta moved");
}

TEST(BenchSafety, ARigClockThatStepsBackAFewMillisecondsDisarms) {
  expect_lie_disarms([](proto::Telemetry& t) { t.rig_time_us -= 3000; }, DisarmReason::kRigClock,
                     "stepped back");
}

TEST(BenchSafety, ARigClockThatJumpsForwardDisarms) {
  expect_lie_disarms([](proto::Telemetry& t) { t.rig_time_us += 2'000'000; },
                     DisarmReason::kRigClock, "jumped forward");
}

TEST(BenchSafety, AFrozenRigClockDisarms) {
  expect_lie_disarms(
      [frozen = std::uint32_t{0}](proto::Telemetry& t) mutable {
        if (frozen == 0) frozen = t.rig_time_us - 1000;  // the previous frame's stamp (lockstep)
        t.rig_time_us = frozen;
      },
      DisarmReason::kRigClock, "frozen");
}

TEST(BenchSafety, ARigClockRunningAtTwiceTheHostsRateDisarms) {
  HostRecordingLink* host = nullptr;
  LyingBench s({}, true, config(scenario()), 0.5, [&host](std::unique_ptr<vsa::hw::Transport> in) {
    auto h = std::make_unique<HostRecordingLink>(std::move(in));
    host = h.get();
    return std::unique_ptr<vsa::hw::Transport>(std::move(h));
  });
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  std::uint32_t base = 0;
  const auto st = s.lie_and_wait([&base](proto::Telemetry& t) {
    if (base == 0) base = t.rig_time_us;
    t.rig_time_us = base + 2 * (t.rig_time_us - base);
  });
  const vsa::hw::RigStatus rs = s.rig->status();
  EXPECT_EQ(st.reason, DisarmReason::kRigClock)
      << silence_seen_by(*host, *s.link) << "; the rig: " << rs.telemetry_sent << " frames sent, "
      << rs.commands << " commands received, " << rs.lockstep_misses << " lockstep misses, "
      << rs.watchdog_trips << " watchdog trips, slowest tick " << rs.max_step_compute_s
      << " s, decoded " << rs.link.decode.ok << " rejected " << rs.link.decode.rejected()
      << " bytes in " << rs.link.bytes_rx << "; the host: " << host->counters().messages_tx
      << " messages out, " << host->counters().tx_dropped << " dropped, bytes out "
      << host->counters().bytes_tx;
  EXPECT_NE(st.reason_text.find("ahead of the host"), std::string::npos) << st.reason_text;
  // Each frame is plausible on its own until the rig's clock has gained W = 400 ms on the host's
  // since the first frame (less the 1000 ppm drift allowed). The host may obey frames until then,
  // never beyond. The lead is measured here from the host's own arrival times, not counted in
  // frames: on a loaded machine the lockstep rig's clock falls behind the host's before the lie
  // (the CI's ASan run obeyed 412 frames, not 400), and that lag is lead the rig may make up.
  const auto ev = host->events();
  const auto first =
      std::find_if(ev.begin(), ev.end(), [](const auto& e) { return !e.is_command; });
  ASSERT_NE(first, ev.end());
  double rig_s = 0.0;
  std::uint32_t last_us = first->rig_time_us;
  int frames_beyond_w = 0;  // frames received whose lead exceeded W
  std::size_t enabled_beyond = 0, commands_beyond = 0;
  for (auto e = first; e != ev.end(); ++e) {
    if (e->is_command) {
      // The reply to the first frame beyond W is the disarming one; from the second on, none
      // may be enabled.
      if (frames_beyond_w >= 2) {
        ++commands_beyond;
        enabled_beyond += (e->command.flags & proto::kCmdEnable) != 0;
      }
      continue;
    }
    rig_s += static_cast<std::int32_t>(e->rig_time_us - last_us) * 1e-6;
    last_us = e->rig_time_us;
    const double host_s = std::chrono::duration<double>(e->at - first->at).count();
    const double lead_s = rig_s - host_s - vsa::hw::RigClock::kDriftAllowance * rig_s;
    if (lead_s > 0.4) ++frames_beyond_w;
  }
  EXPECT_GT(frames_beyond_w, 0) << "the lie reached W";
  EXPECT_GT(commands_beyond, 40u) << "commands after the lead passed W were seen";
  EXPECT_EQ(enabled_beyond, 0u) << "enabled commands after the rig's lead passed W";
}

TEST(BenchSafety, ABacklogAfterAHostStallIsNotControlledOn) {
  auto cfg = config(scenario());
  cfg.watchdog_periods = 200;    // W = 200 ms
  cfg.max_rig_watchdog_s = 3.0;  // the rig's own watchdog (2 s) outlasts the stall: only the host
                                 // can keep the motor from obeying stale frames
  StallingLink* host = nullptr;
  // The rig runs in real time: it goes on sending while the host is stalled. Over a pty, whose
  // buffer holds the backlog as a serial port's does (a socket pair's fills after ~280 frames).
  LyingBench s(
      {}, false, cfg, 2.0,
      [&host](std::unique_ptr<vsa::hw::Transport> inner) {
        auto h = std::make_unique<StallingLink>(std::move(inner));
        host = h.get();
        return std::unique_ptr<vsa::hw::Transport>(std::move(h));
      },
      Wire::kPty);
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  host->stall(1500ms);  // ~1500 frames pile up
  ASSERT_EQ(s.bench->wait_for({BenchState::kDisarmed, BenchState::kError}, 10),
            BenchState::kDisarmed);
  std::this_thread::sleep_for(300ms);
  const auto st = s.bench->status();
  // Whichever the host handles first after the stall, its expired watchdog or the backlog, it
  // disarms, and the backlog is refused rather than controlled on.
  EXPECT_TRUE(st.reason == DisarmReason::kStale || st.reason == DisarmReason::kWatchdog)
      << to_string(st.reason) << ": " << st.reason_text;
  // ~1500 frames were sent during the stall; those more than W old when read are refused (the
  // rig itself skips periods when this machine stalls it, so fewer may arrive).
  EXPECT_GT(st.link.refused, 300u) << "the stale frames were refused";
  std::size_t after = 0;
  for (const auto& w : host->written()) {
    if (!w.after_lie) continue;  // here: written after the stall
    ++after;
    EXPECT_EQ(w.command.flags & proto::kCmdEnable, 0);
    EXPECT_EQ(w.command.torque_pm, 0);
  }
  EXPECT_GT(after, 100u);
}

TEST(BenchSafety, ARigAnnouncingOneHertzIsRefusedAndTheHostWatchdogStaysItsOwn) {
  LyingBench s([](proto::RigInfo& r) { r.telemetry_rate_hz = 1; });
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kError, BenchState::kDisarmed}, 10), BenchState::kError);
  const auto st = s.bench->status();
  EXPECT_NE(st.message.find("rig info refused: the rig announces 1 Hz"), std::string::npos)
      << st.message;
  EXPECT_DOUBLE_EQ(st.watchdog_s, 0.4) << "400 periods of the host's 1 kHz";
  for (const auto& r : s.link->received()) EXPECT_EQ(r.command.flags & proto::kCmdEnable, 0);
}

TEST(BenchSafety, ARigTorqueLimitAboveTheWireMaximumIsRefused) {
  LyingBench s([](proto::RigInfo& r) { r.torque_limit_cNm = 65535; });
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kError, BenchState::kDisarmed}, 10), BenchState::kError);
  EXPECT_NE(s.bench->status().message.find("torque limit of 655.4 N·m"), std::string::npos)
      << s.bench->status().message;
}

TEST(BenchSafety, ARigInfoTheDecoderRejectsIsReportedAsRejectedNotAsSilence) {
  // watchdog_ms = 0 is outside the wire's range: the frames arrive and are rejected.
  LyingBench s([](proto::RigInfo& r) { r.watchdog_ms = 0; });
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kError, BenchState::kDisarmed}, 10), BenchState::kError);
  const std::string m = s.bench->status().message;
  EXPECT_NE(m.find("frames arrived but were rejected"), std::string::npos) << m;
  EXPECT_NE(m.find("with values out of range"), std::string::npos) << m;
  EXPECT_EQ(m.find("right port, baud"), std::string::npos) << m;
}

TEST(BenchSafety, TheRigsTorqueLimitOnlyTightensTheHosts) {
  // The rig announces 5 N·m (the host allows 20): no command above 5 N·m, ever.
  LyingBench s([](proto::RigInfo& r) { r.torque_limit_cNm = 500; });
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.5));
  EXPECT_DOUBLE_EQ(s.bench->status().limits.torque_Nm, 5.0);
  const auto rx = s.link->received();
  ASSERT_GT(rx.size(), 300u);
  int max_counts = 0;
  for (const auto& r : rx) max_counts = std::max(max_counts, std::abs(int{r.command.torque_pm}));
  EXPECT_LE(max_counts * proto::kTorqueScale, 5.0 + 1e-9);
  EXPECT_GT(max_counts * proto::kTorqueScale, 1.0) << "the loop did drive the rig";
}

TEST(BenchSafety, ASecondHostOnTheSamePortIsRefusedAndNamesTheHolder) {
  LyingBench s({}, true, config(scenario()), 0.5, {}, Wire::kPty);
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.2));
  const vsa::Scenario sc = scenario();
  try {
    BenchLoop second(vsa::hw::make_serial_transport(s.pty->slave_path(), 0),
                     vsa::make_controller(sc.controller, vsa::controller_model(sc)), config(sc));
    second.start();
    ADD_FAILURE() << "the second host opened the port";
  } catch (const vsa::hw::TransportError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("in use by another host"), std::string::npos) << what;
    EXPECT_NE(what.find("pid " + std::to_string(::getpid())), std::string::npos) << what;
  }
  EXPECT_EQ(s.bench->state(), BenchState::kArmed) << "the first host is undisturbed";
}

TEST(BenchSafety, AnEStopBeforeTheHandshakeStaysLatched) {
  LyingBench s;
  s.bench->estop();  // before start(): nothing to talk to yet
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kEStopped, BenchState::kDisarmed}, 10),
            BenchState::kEStopped);
  EXPECT_FALSE(s.bench->arm()) << "latched until clear_estop()";
  s.bench->clear_estop();
  EXPECT_EQ(s.bench->wait_for({BenchState::kDisarmed}, 10), BenchState::kDisarmed);
}

TEST(BenchSafety, ARigWhoseOwnWatchdogIsLongerThanTheHostAllowsIsRefused) {
  LyingBench s([](proto::RigInfo& r) { r.watchdog_ms = 5000; });
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kError, BenchState::kDisarmed}, 10), BenchState::kError);
  EXPECT_NE(s.bench->status().message.find("longer than the host allows (1000 ms)"),
            std::string::npos)
      << s.bench->status().message;
}

TEST(BenchSafety, AnotherHostsCommandOnTheCanBusDisarmsAndArmingIsRefused) {
  // A socket pair carries struct can_frame records as SocketCAN does; the rig side also sends
  // what another host on the bus would: its Command (a host's socket sees the others' frames).
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
  vsa::hw::RigOptions o;
  o.lockstep = true;
  o.watchdog_s = 0.5;
  auto l = std::make_unique<LyingLink>(vsa::hw::make_can_fd_transport(sv[0], "rig-can"),
                                       LyingLink::InfoLie{});
  LyingLink* link = l.get();
  vsa::hw::VirtualRig rig(scenario(), std::move(l), o);
  rig.start();
  const vsa::Scenario sc = scenario();
  BenchLoop bench(vsa::hw::make_can_fd_transport(sv[1], "host-can"),
                  vsa::make_controller(sc.controller, vsa::controller_model(sc)), config(sc));
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 10), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 10), BenchState::kArmed);
  std::this_thread::sleep_for(200ms);
  proto::Command other;
  other.seq = 7;
  other.flags = proto::kCmdEnable;
  other.torque_pm = 2500;  // 10 N·m
  link->inject(proto::make_message(other));
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 10), BenchState::kDisarmed);
  const auto st = bench.status();
  EXPECT_EQ(st.reason, DisarmReason::kSharedLink);
  EXPECT_NE(st.reason_text.find("another host is on this link (its Command seq 7"),
            std::string::npos)
      << st.reason_text;
  EXPECT_FALSE(bench.arm()) << "never again on a shared link";
  std::this_thread::sleep_for(100ms);
  bench.stop();
  rig.stop();
  // The reply to the frame before the intruder's Command may still be enabled; none after it.
  std::size_t enabled_after = 0, after = 0;
  for (const auto& r : link->received()) {
    if (!r.after_lie) continue;
    ++after;
    if ((r.command.flags & proto::kCmdEnable) != 0) ++enabled_after;
  }
  EXPECT_LE(enabled_after, 1u);
  EXPECT_GT(after, 20u);
}

// Issue 19, item 5: the bench loop's branches no other test reached.
namespace {

// Waits (rig-paced, so in rig time) until the rig has received `n` more commands.
void wait_for_commands(const LyingLink& link, std::size_t n) {
  const std::size_t target = link.received().size() + n;
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (link.received().size() < target && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
}

std::size_t enabled_after_lie(const std::vector<Received>& rx) {
  std::size_t n = 0;
  for (const Received& r : rx) n += r.after_lie && (r.command.flags & proto::kCmdEnable) != 0;
  return n;
}

// The host's link with a write that fails on request, as a serial port unplugged mid-write does.
class FailingWriteLink : public vsa::test::ForwardingLink {
 public:
  explicit FailingWriteLink(std::unique_ptr<vsa::hw::Transport> inner)
      : ForwardingLink(std::move(inner)) {}
  void write(const proto::Message& m) override {
    if (fail_) throw vsa::hw::TransportError("write to the test port failed: Input/output error");
    inner().write(m);
  }
  void fail() { fail_ = true; }

 private:
  std::atomic<bool> fail_{false};
};

}  // namespace

TEST(BenchSafety, AFaultMessageFromTheRigDisarms) {
  LyingBench s;
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  proto::Fault f;
  f.code = static_cast<std::uint8_t>(proto::FaultCode::kEncoder);
  f.faults = proto::kFaultEncoder;
  s.link->inject(proto::make_message(f));  // the telemetry itself stays clean
  ASSERT_EQ(s.bench->wait_for({BenchState::kDisarmed, BenchState::kError}, 10),
            BenchState::kDisarmed);
  const auto st = s.bench->status();
  EXPECT_EQ(st.reason, DisarmReason::kRigFault) << to_string(st.reason);
  EXPECT_NE(st.reason_text.find("rig fault code"), std::string::npos) << st.reason_text;
  wait_for_commands(*s.link, 50);
  // The reply to the telemetry the Fault followed may still be enabled; none after it.
  EXPECT_LE(enabled_after_lie(s.link->received()), 1u);
}

TEST(BenchSafety, TelemetryFaultsDisarmAndAnArmRequestTheyHoldBackExpires) {
  HostRecordingLink* host = nullptr;
  LyingBench s({}, true, config(scenario()), 0.5, [&host](std::unique_ptr<vsa::hw::Transport> in) {
    auto h = std::make_unique<HostRecordingLink>(std::move(in));
    host = h.get();
    return std::unique_ptr<vsa::hw::Transport>(std::move(h));
  });
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  const auto st =
      s.lie_and_wait([](proto::Telemetry& t) { t.faults = proto::kFaultEncoder; });  // latched
  EXPECT_EQ(st.reason, DisarmReason::kRigFault) << to_string(st.reason);
  EXPECT_NE(st.reason_text.find("rig reports faults 0x"), std::string::npos) << st.reason_text;
  // Arm while the rig reports the fault: the request waits, is never granted, and expires.
  const auto asked = std::chrono::steady_clock::now();
  ASSERT_TRUE(s.bench->arm());
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (s.bench->status().message.find("arm refused") == std::string::npos &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_NE(s.bench->status().message.find("arm refused: the rig reports faults 0x"),
            std::string::npos)
      << s.bench->status().message;
  // The wait is counted in the rig time of the frames the host received after the request. The
  // earliest it can have started: the stamp before the newest frame that had arrived when arm()
  // was called (that frame's cycle may have taken the request and counted its whole period). The
  // latest it can have ended: the newest frame when the refusal was seen. (Reading the rig's own
  // clock instead was off by the frames in flight: 0.498 s, 1 run in 4 under two CPU hogs.)
  const auto seen = std::chrono::steady_clock::now();
  std::uint32_t before_us = 0, start_us = 0, end_us = 0;
  for (const HostRecordingLink::Event& e : host->events()) {
    if (e.is_command) continue;
    if (e.at <= asked) before_us = start_us, start_us = e.rig_time_us;
    if (e.at <= seen) end_us = e.rig_time_us;
  }
  ASSERT_NE(before_us, 0u) << "frames before the request were recorded";
  EXPECT_GE(static_cast<std::int32_t>(end_us - before_us) * 1e-6, vsa::hw::kArmRequestExpiry_s);
  // The fault clears: the expired request must not arm the motor by surprise.
  s.link->lie({});
  wait_for_commands(*s.link, 300);
  EXPECT_EQ(s.bench->state(), BenchState::kDisarmed);
  EXPECT_EQ(enabled_after_lie(s.link->received()), 0u);
}

TEST(BenchSafety, ARigThatDisablesItsDriveWhileArmedDisarms) {
  expect_lie_disarms([](proto::Telemetry& t) { t.status &= ~proto::kStatusEnabled; },
                     DisarmReason::kRigFault, "drive disabled");
}

TEST(BenchSafety, TheHostWatchdogWhileDisarmedTellsTheUserAndRefusesToArm) {
  LyingBench s;
  s.bench->start();
  ASSERT_EQ(s.bench->wait_for({BenchState::kDisarmed, BenchState::kError}, 10),
            BenchState::kDisarmed);
  s.rig->set_silent(true);  // silence, while disarmed (the port stays open)
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (s.bench->status().message.find("no valid telemetry") == std::string::npos &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const auto st = s.bench->status();
  EXPECT_NE(st.message.find("no valid telemetry for 400 ms"), std::string::npos) << st.message;
  EXPECT_EQ(st.state, BenchState::kDisarmed) << "a silent rig while disarmed is not an error";
  EXPECT_FALSE(s.bench->arm()) << "no arming on a silent link";
}

TEST(BenchSafety, SamplesNobodyDrainsAreCountedAsDroppedAndTheLoopGoesOn) {
  auto cfg = config(scenario());
  cfg.sample_ring = 16;  // nobody pops: the ring is full after 16 cycles
  LyingBench s({}, true, cfg);
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.5));
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (s.bench->status().samples_dropped < 100 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const auto st = s.bench->status();
  EXPECT_GE(st.samples_dropped, 100u);
  EXPECT_LE(st.samples_dropped, st.cycles);
  EXPECT_EQ(st.state, BenchState::kArmed) << "a slow plot never disarms the loop";
}

TEST(BenchSafety, StopWhileArmedEndsWithZeroTorqueDisabledAndSaysSo) {
  LyingBench s;
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  {
    const auto before = s.link->received();
    ASSERT_FALSE(before.empty());
    ASSERT_NE(before.back().command.flags & proto::kCmdEnable, 0) << "the loop was driving";
  }
  s.bench->stop();
  const auto st = s.bench->status();
  EXPECT_EQ(st.state, BenchState::kStopped);
  EXPECT_EQ(st.reason, DisarmReason::kStopped) << to_string(st.reason);
  EXPECT_EQ(st.reason_text, "stopped while armed");
  // The rig reads what the host wrote before closing: the last word is disabled, zero torque.
  const auto end = std::chrono::steady_clock::now() + 5s;
  auto last_enabled = [&] {
    const auto rx = s.link->received();
    return rx.empty() || (rx.back().command.flags & proto::kCmdEnable) != 0;
  };
  while (last_enabled() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const auto rx = s.link->received();
  ASSERT_FALSE(rx.empty());
  const auto host = s.bench->status();
  const auto rig = s.rig->status();
  const std::string sides = "the host sent " + std::to_string(host.link.commands) +
                            " commands (dropped " + std::to_string(host.link.tx_dropped) +
                            "), the rig received " + std::to_string(rx.size()) + " (" +
                            std::to_string(rig.commands) + " valid; error '" + rig.error + "')";
  EXPECT_EQ(rx.back().command.flags & proto::kCmdEnable, 0) << sides;
  EXPECT_EQ(rx.back().command.torque_pm, 0) << sides;
}

TEST(BenchSafety, AFailedWriteStopsTheLoopWithTheReasonAndTheRigsWatchdogZeroesTheTorque) {
  FailingWriteLink* host = nullptr;
  // Real time: the rig's own watchdog (0.5 s) runs on while no command arrives.
  LyingBench s({}, false, config(scenario()), 0.5,
               [&host](std::unique_ptr<vsa::hw::Transport> inner) {
                 auto h = std::make_unique<FailingWriteLink>(std::move(inner));
                 host = h.get();
                 return std::unique_ptr<vsa::hw::Transport>(std::move(h));
               });
  ASSERT_NO_FATAL_FAILURE(s.arm_and_run(0.3));
  host->fail();
  ASSERT_EQ(s.bench->wait_for({BenchState::kError}, 10), BenchState::kError);
  const auto st = s.bench->status();
  EXPECT_EQ(st.reason, DisarmReason::kLinkError) << to_string(st.reason);
  EXPECT_NE(st.reason_text.find("write to the test port failed"), std::string::npos)
      << st.reason_text;
  EXPECT_FALSE(s.bench->arm());
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (s.rig->status().enabled && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  const auto rig = s.rig->status();
  EXPECT_FALSE(rig.enabled);
  EXPECT_EQ(rig.T_pm, 0.0);
  EXPECT_TRUE(rig.faults & proto::kFaultWatchdog);
}
