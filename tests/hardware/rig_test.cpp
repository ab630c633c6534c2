// The virtual rig's injected imperfections, seen from the bench loop: latency, noise, lost
// frames, encoder resolution.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "eventually.hpp"
#include "forwarding_link.hpp"
#include "socket_link.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/virtual_rig.hpp"

using namespace std::chrono_literals;
using vsa::hw::BenchState;

namespace {

class ZeroController : public vsa::Controller {
 public:
  vsa::Command update(const vsa::Measurement&, const vsa::ReferenceSample&, double) override {
    return {};
  }
  void reset() override {}
  void set_gains(const vsa::ControllerGains&) override {}
  void set_model(const vsa::ControllerModel&) override {}
};

// A started virtual rig on one end of a socket link, and the host's end (these tests are about the
// rig and the host, not the tty: socket_link.hpp).
struct LinkedRig {
  LinkedRig(const vsa::Scenario& sc, const vsa::hw::RigOptions& opt)
      : link(vsa::test::socket_link()), rig(sc, std::move(link.rig), opt) {
    rig.start();
  }
  std::unique_ptr<vsa::hw::Transport> host() { return std::move(link.host); }
  vsa::test::SocketLink link;
  vsa::hw::VirtualRig rig;
};

struct RigRun {
  vsa::hw::BenchStatus status;
  std::vector<vsa::hw::BenchSample> samples;
};

// Connects a disarmed bench loop to a virtual rig with `opt` for `duration` of rig time (commands
// still flow: zero torque, enable clear). Rig time, not wall time: under ThreadSanitizer the rig
// is slower than real time, and 500 ms of wall time gave 87 frames instead of ~500 (the CI run of
// 2026-12-17); the wall-time cap is a failure bound only.
RigRun run_disarmed(vsa::hw::RigOptions opt, std::chrono::milliseconds duration,
                    vsa::Scenario sc = {}) {
  opt.realtime_priority = 30;
  opt.watchdog_s = 0.5;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  LinkedRig rig(sc, opt);
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a scripted law, not a scenario
  cfg.realtime_priority = 30;
  cfg.watchdog_periods = 400;
  vsa::hw::BenchLoop bench(rig.host(), std::make_unique<ZeroController>(), cfg);
  bench.start();
  EXPECT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  RigRun r;
  const double until = rig.rig.status().rig_time + std::chrono::duration<double>(duration).count();
  const auto cap = std::chrono::steady_clock::now() + 60 * duration;
  vsa::hw::BenchSample s;
  while (rig.rig.status().rig_time < until && std::chrono::steady_clock::now() < cap) {
    while (bench.pop_sample(s)) r.samples.push_back(s);
    std::this_thread::sleep_for(10ms);
  }
  bench.stop();
  rig.rig.stop();
  while (bench.pop_sample(s)) r.samples.push_back(s);
  r.status = bench.status();
  return r;
}

}  // namespace

TEST(VirtualRig, InjectedLatencyShowsInTheRoundTripTime) {
  vsa::hw::RigOptions opt;
  opt.latency_s = 0.005;
  const RigRun r = run_disarmed(opt, 600ms);
  ASSERT_GT(r.status.link.rtt.count, 100u);
  EXPECT_GE(r.status.link.rtt.p50, 5000.0);
  EXPECT_LT(r.status.link.rtt.p50, 50000.0);
  const RigRun base = run_disarmed({}, 300ms);
  EXPECT_LT(base.status.link.rtt.p50, r.status.link.rtt.p50 - 3000.0);
}

TEST(VirtualRig, InjectedNoiseHasTheRequestedSpread) {
  vsa::hw::RigOptions opt;
  opt.noise_rad = 1e-3;
  const RigRun r = run_disarmed(opt, 500ms);
  ASSERT_GT(r.samples.size(), 100u);
  double sum = 0.0, sum2 = 0.0;
  for (const auto& s : r.samples) {
    sum += s.theta;
    sum2 += s.theta * s.theta;
  }
  const double n = static_cast<double>(r.samples.size());
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_GT(sd, 0.7e-3);
  EXPECT_LT(sd, 1.3e-3);
}

namespace {

// The angles the host measured in its first `n` armed cycles that the rig measured enabled, after
// `frames_before` disarmed ones, from a lockstep rig at rest with angle noise (no torque: the
// angles are the noise alone). The status bit, not the armed flag alone: the cycle the host arms
// on may carry a frame measured before the enable or, on a loaded machine, the first one after.
std::vector<double> armed_angles_after(std::uint64_t frames_before, std::size_t n) {
  vsa::hw::RigOptions opt;
  opt.lockstep = true;
  opt.noise_rad = 1e-4;  // within the host's twist check (a few mrad)
  opt.encoder_bits = 0;
  vsa::Scenario sc;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  LinkedRig rig(sc, opt);
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a scripted law, not a scenario
  cfg.watchdog_periods = 2000;
  vsa::hw::BenchLoop bench(rig.host(), std::make_unique<ZeroController>(), cfg);
  bench.start();
  EXPECT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  EXPECT_TRUE(vsa::test::eventually([&] { return bench.status().cycles >= frames_before; }, 30s));
  EXPECT_TRUE(bench.arm());
  EXPECT_EQ(bench.wait_for({BenchState::kArmed}, 5), BenchState::kArmed);
  std::vector<double> got;
  vsa::hw::BenchSample s;
  EXPECT_TRUE(vsa::test::eventually(
      [&] {
        while (got.size() < n && bench.pop_sample(s)) {
          if (s.armed && (s.status & vsa::proto::kStatusEnabled) != 0) got.push_back(s.theta);
        }
        return got.size() == n || bench.state() != BenchState::kArmed;
      },
      30s));
  EXPECT_EQ(bench.state(), BenchState::kArmed)
      << bench.status().reason_text << " / " << bench.status().message;
  bench.stop();
  rig.rig.stop();
  return got;
}

}  // namespace

// A record from an arm on is the same however long the rig streamed before (RigOptions::noise_rad):
// an identification test fits the same realisation on an idle and on a loaded machine.
TEST(VirtualRig, NoiseRestartsAtEachEnable) {
  const std::vector<double> soon = armed_angles_after(20, 300);
  const std::vector<double> late = armed_angles_after(400, 300);
  ASSERT_EQ(soon.size(), 300u);
  ASSERT_EQ(late.size(), 300u);
  // Which cycle is the first enabled one depends on the machine's load (a host that armed on a
  // frame measured before the enable, or the first one after: the repeat of 2026-12-25 saw both,
  // "3.6e-05 vs 3.6e-05" for what had been asserted to differ); from the enable on, the noise is
  // the same draw for draw.
  for (std::size_t i = 0; i < soon.size(); ++i)
    ASSERT_EQ(soon[i], late[i]) << "enabled cycle " << i;
}

TEST(VirtualRig, DroppedFramesAreCountedAsSequenceGaps) {
  vsa::hw::RigOptions opt;
  opt.impairments.drop_probability = 0.1;
  const RigRun r = run_disarmed(opt, 800ms);
  const double got = static_cast<double>(r.status.link.telemetry);
  const double lost = static_cast<double>(r.status.link.dropped);
  ASSERT_GT(got, 200.0);
  EXPECT_GT(lost / (got + lost), 0.05);
  EXPECT_LT(lost / (got + lost), 0.15);
  EXPECT_EQ(r.status.link.rejected, 0u) << "lost, not damaged";
}

TEST(VirtualRig, EncoderResolutionQuantisesTheAngles) {
  vsa::hw::RigOptions opt;
  opt.encoder_bits = 10;
  vsa::Scenario sc;
  sc.initial[vsa::kTheta] = 0.1234;  // released from here: the load swings through many counts
  sc.initial[vsa::kThetaPm] = 0.1234;
  const RigRun r = run_disarmed(opt, 400ms, sc);
  ASSERT_GT(r.samples.size(), 100u);
  const double q = 2.0 * 3.14159265358979323846 / 1024.0;
  std::size_t distinct = 0;
  double last = 1e9;
  for (const auto& s : r.samples) {
    const double k = s.theta / q;
    ASSERT_NEAR(k, std::round(k), 1e-3) << s.theta;
    if (s.theta != last) ++distinct;
    last = s.theta;
  }
  EXPECT_GT(distinct, 3u);
}

namespace {
class ConstantController : public vsa::Controller {
 public:
  explicit ConstantController(double T) : T_(T) {}
  vsa::Command update(const vsa::Measurement&, const vsa::ReferenceSample&, double) override {
    vsa::Command c;
    c.T_pm = T_;
    return c;
  }
  void reset() override {}
  void set_gains(const vsa::ControllerGains&) override {}
  void set_model(const vsa::ControllerModel&) override {}

 private:
  double T_;
};
}  // namespace

TEST(VirtualRig, DriveTorqueLimitAndAngleFaultDisarmTheHost) {
  vsa::hw::RigOptions opt;
  opt.realtime_priority = 30;
  opt.watchdog_s = 0.5;
  opt.torque_limit_Nm = 1.0;  // the drive's own limit, below the host's
  opt.angle_limit_rad = 0.1;  // the firmware's own angle fault
  vsa::Scenario sc;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  LinkedRig rig(sc, opt);
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a constant law, not a scenario
  cfg.realtime_priority = 30;
  cfg.watchdog_periods = 400;
  cfg.limits.torque_Nm = 10.0;
  cfg.limits.angle_rad = 3.0;
  vsa::hw::BenchLoop bench(rig.host(), std::make_unique<ConstantController>(5.0), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  EXPECT_EQ(bench.status().rig.torque_limit_cNm, 100);
  EXPECT_EQ(bench.status().rig.angle_limit_mrad, 100);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  const auto st = bench.status();
  EXPECT_EQ(st.reason, vsa::hw::DisarmReason::kRigFault) << st.message;
  double max_meas = 0.0;
  bool limited = false, angle_fault = false;
  vsa::hw::BenchSample s;
  // The rig's Fault message can disarm the host before the telemetry that carries the fault bit
  // arrives (a loaded machine): read samples until it has, the wall-time cap a failure bound only.
  const auto cap = std::chrono::steady_clock::now() + 5s;
  while (!angle_fault && std::chrono::steady_clock::now() < cap) {
    while (bench.pop_sample(s)) {
      max_meas = std::max(max_meas, std::abs(s.T_meas));
      limited = limited || (s.status & vsa::proto::kStatusTorqueLimited) != 0;
      angle_fault = angle_fault || (s.faults & vsa::proto::kFaultAngleLimit) != 0;
    }
    std::this_thread::sleep_for(5ms);
  }
  bench.stop();
  rig.rig.stop();
  // The law asks for 5 N·m; the rig's announced 1 N·m tightens the host's 10 N·m, so the host
  // already clamps to it and the drive never has to.
  EXPECT_DOUBLE_EQ(st.limits.torque_Nm, 1.0);
  EXPECT_NEAR(max_meas, 1.0, 4e-3);
  EXPECT_FALSE(limited) << "the host sent more than the drive's announced limit";
  EXPECT_TRUE(angle_fault);
}

namespace {

// A host that takes 60 ms over every 100th cycle: what a user's loaded machine does to a host
// without SCHED_FIFO.
class SlowEveryHundredthController : public ZeroController {
 public:
  vsa::Command update(const vsa::Measurement& m, const vsa::ReferenceSample& r,
                      double dt) override {
    if (++calls_ % 100 == 0) std::this_thread::sleep_for(60ms);
    return ZeroController::update(m, r, dt);
  }

 private:
  unsigned calls_ = 0;
};

// The host's end of a link that can fall silent without closing, as a host that hangs does (a
// host that closes its end ends the rig's link instead).
class MutableHostLink : public vsa::test::ForwardingLink {
 public:
  explicit MutableHostLink(std::unique_ptr<vsa::hw::Transport> inner)
      : ForwardingLink(std::move(inner)) {}
  void write(const vsa::proto::Message& m) override {
    if (!muted_) inner().write(m);
  }
  void mute() { muted_ = true; }

 private:
  std::atomic<bool> muted_{false};
};

}  // namespace

TEST(VirtualRig, InLockstepASlowHostIsWaitedForAndASilentOneIsLetGo) {
  vsa::hw::RigOptions opt;
  opt.lockstep = true;  // the rig's own command watchdog stays at its default 20 ms
  vsa::Scenario sc;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  LinkedRig rig(sc, opt);
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a scripted law, not a scenario
  cfg.watchdog_periods = 400;
  auto host = std::make_unique<MutableHostLink>(rig.host());
  MutableHostLink* host_link = host.get();
  vsa::hw::BenchLoop bench(std::move(host), std::make_unique<SlowEveryHundredthController>(), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());  // the law runs (and stalls) only while armed
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 5), BenchState::kArmed);
  const auto cap = std::chrono::steady_clock::now() + 30s;  // a failure bound only
  while (rig.rig.status().commands < 300 && std::chrono::steady_clock::now() < cap) {
    std::this_thread::sleep_for(10ms);
  }
  const vsa::hw::RigStatus answered = rig.rig.status();
  ASSERT_GE(answered.commands, 300u);
  // Three stalls of 60 ms, three times the rig's watchdog: each frame still waited for its
  // command (and the rig caught up with its grid after each, so no frame is stale to the host).
  EXPECT_EQ(answered.lockstep_misses, 0u);
  EXPECT_EQ(answered.watchdog_trips, 0u);
  EXPECT_EQ(bench.status().state, BenchState::kArmed) << bench.status().message;
  EXPECT_EQ(bench.status().link.dropped, 0u);
  // The host stops answering: after lockstep_wait_s the rig runs on in real time.
  host_link->mute();
  const auto let_go = std::chrono::steady_clock::now() + 30s;
  while (rig.rig.status().lockstep_misses == 0 && std::chrono::steady_clock::now() < let_go) {
    std::this_thread::sleep_for(10ms);
  }
  const double t_let_go = rig.rig.status().rig_time;
  std::this_thread::sleep_for(300ms);
  const vsa::hw::RigStatus after = rig.rig.status();
  EXPECT_EQ(after.lockstep_misses, 1u);
  EXPECT_GT(after.rig_time - t_let_go, 0.1) << "the rig stayed waiting for a host that is gone";
  bench.stop();
  rig.rig.stop();
}

namespace {

// The rig's end of a link with a gate on its telemetry: while the gate is shut the rig's thread
// waits inside its write, as a rig that is descheduled, or busy, would.
class GatedRigLink : public vsa::test::ForwardingLink {
 public:
  explicit GatedRigLink(std::unique_ptr<vsa::hw::Transport> inner)
      : ForwardingLink(std::move(inner)) {}
  void write(const vsa::proto::Message& m) override {
    if (m.type == vsa::proto::MsgType::kTelemetry) {
      std::unique_lock<std::mutex> lock(mu_);
      if (shut_) {
        waiting_ = true;
        cv_.notify_all();
        cv_.wait(lock, [this] { return !shut_; });
      }
    }
    inner().write(m);
  }

  void shut() {
    std::lock_guard<std::mutex> lock(mu_);
    shut_ = true;
  }
  // Waits until the rig's thread is held at the gate (a failure bound of 10 s).
  bool wait_until_held() {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, 10s, [this] { return waiting_; });
  }
  void open_gate() {
    std::lock_guard<std::mutex> lock(mu_);
    shut_ = false;
    cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool shut_ = false, waiting_ = false;
};

}  // namespace

// The host stops while the rig is busy writing a frame: its last words (disable, zero torque) are
// in the link when the rig's write fails on the closed socket. The rig still reads and obeys them.
TEST(VirtualRig, AHostThatClosesWhileTheRigWritesIsStillObeyed) {
  vsa::test::SocketLink ends = vsa::test::socket_link();  // a write after the peer closed fails
  auto link = std::make_unique<GatedRigLink>(std::move(ends.rig));
  GatedRigLink* gate = link.get();
  vsa::hw::RigOptions opt;
  opt.watchdog_s = 0.5;
  vsa::Scenario sc;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  vsa::hw::VirtualRig rig(sc, std::move(link), opt);
  rig.start();
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a constant law, not a scenario
  cfg.watchdog_periods = 400;
  vsa::hw::BenchLoop bench(std::move(ends.host), std::make_unique<ConstantController>(0.2), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed}, 5), BenchState::kDisarmed);
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 5), BenchState::kArmed);
  ASSERT_TRUE(
      vsa::test::eventually([&] { return rig.status().enabled && rig.status().T_pm > 0.1; }));
  gate->shut();
  ASSERT_TRUE(gate->wait_until_held());
  bench.stop();  // writes disable at zero torque, then closes its end
  const std::uint64_t before = rig.status().commands;
  gate->open_gate();
  ASSERT_TRUE(vsa::test::eventually([&] { return !rig.status().error.empty(); }));
  ASSERT_TRUE(vsa::test::eventually([&] { return !rig.status().enabled; }, 2000ms))
      << "the rig stopped at its failed write with the host's last commands unread ("
      << rig.status().commands - before << " read after the failure)";
  const vsa::hw::RigStatus st = rig.status();
  EXPECT_EQ(st.T_pm, 0.0);
  EXPECT_GT(st.commands, before);
  // The user is told the first failure: the write to the closed link.
  EXPECT_NE(st.error.find("write failed"), std::string::npos) << st.error;
  rig.stop();
}
