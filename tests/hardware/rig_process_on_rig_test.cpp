// `vsa-sim rig --on-rig` as its own process against the virtual rig in this process (on a pty):
// the host stopped for half a second (SIGSTOP, SIGCONT) does not disturb the loop on the rig, and
// the host killed (SIGKILL) leaves the rig disarmed at zero torque within its heartbeat timeout.
// The virtual rig's loop follows its own plant time, so two runs of the same scenario give the
// same samples at the same loop times: the stalled run is compared with an undisturbed one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "../scratch.hpp"
#include "link_peer.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/transport.hpp"
#include "vsa/hardware/virtual_rig.hpp"

#ifndef VSA_SIM_PATH
#error "VSA_SIM_PATH must name the vsa-sim executable"
#endif

using namespace std::chrono_literals;

namespace {

const std::string kFig7 = std::string(VSA_RESOURCE_DIR) + "/studies/fig7_tracking_constant_k.json";

// The rig vsa-sim would start with --virtual --on-rig: Figure 7's plant, θ̇ from the encoder.
std::unique_ptr<vsa::hw::VirtualRigOnPty> fig7_rig() {
  const vsa::Scenario sc = vsa::load_study(kFig7, {}).variants.at(0).scenario;
  vsa::hw::RigOptions o;
  o.velocity = vsa::hw::RigVelocity::kEstimated;
  o.velocity_cutoff_Hz = sc.loop.velocity_cutoff_Hz;
  return std::make_unique<vsa::hw::VirtualRigOnPty>(sc, o);
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

struct Child {
  pid_t pid = -1;
  int out = -1;  // its stdout
};

// Starts vsa-sim rig --on-rig on `port` for `duration` s of loop time, logging to `csv`.
Child spawn_host(const std::string& port, const std::string& duration, const std::string& csv) {
  int p[2];
  if (::pipe(p) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A test killed by CTest's timeout must not leave its host running.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::dup2(p[1], STDOUT_FILENO);
    ::close(p[0]);
    ::close(p[1]);
    ::execl(VSA_SIM_PATH, VSA_SIM_PATH, "rig", "--on-rig", "--port", port.c_str(), "--baud", "0",
            "--study", kFig7.c_str(), "--duration", duration.c_str(), "--torque-limit", "100",
            "--rt-priority", "0", "--log", csv.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(p[1]);
  return {pid, p[0]};
}

// Its exit code (-1 if it did not exit normally) and its stdout.
int reap(const Child& c, std::string& text) {
  char buf[4096];
  for (ssize_t n; (n = ::read(c.out, buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  ::close(c.out);
  int status = 0;
  if (::waitpid(c.pid, &status, 0) != c.pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

// Waits (a failure bound of 60 s of wall time) until the rig's loop has run `s` of rig time.
bool wait_armed_for(vsa::hw::VirtualRig& rig, double s) {
  const auto end = std::chrono::steady_clock::now() + 60s;
  double armed_at = -1.0;
  while (std::chrono::steady_clock::now() < end) {
    const auto st = rig.status();
    if (st.on_rig && st.enabled && armed_at < 0) armed_at = st.rig_time;
    if (armed_at >= 0 && st.rig_time >= armed_at + s) return true;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

struct Rows {
  std::map<long long, double> e1;  // armed rows: loop time in µs → e1
  double rig_minus_t = 0.0;        // rig_time − t of the armed rows (the arming instant)
  double max_host_gap_s = 0.0;     // largest host_time step between consecutive rows
  double t_end = 0.0;
};
Rows rows_of(const std::string& csv) {
  Rows r;
  const auto rows = vsa::hw::samples_from_log(vsa::hw::read_bench_csv(csv));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0)
      r.max_host_gap_s = std::max(r.max_host_gap_s, rows[i].host_time - rows[i - 1].host_time);
    if (!rows[i].armed) continue;
    r.e1[std::llround(rows[i].t * 1e6)] = rows[i].e1;
    r.rig_minus_t = rows[i].rig_time - rows[i].t;
    r.t_end = rows[i].t;
  }
  return r;
}

}  // namespace

TEST(RigProcess, OnRigAHostStoppedForHalfASecondDoesNotDisturbTheLoopOnTheRig) {
  const std::string base = vsa::test::unique_temp("vsa_on_rig_stall").string();
  // The undisturbed run.
  {
    auto rig = fig7_rig();
    std::string text;
    const Child c = spawn_host(rig->port(), "1.5", base + "_a.csv");
    ASSERT_GT(c.pid, 0);
    ASSERT_EQ(reap(c, text), 0) << text;
    rig->stop();
  }
  // The same with the host stopped for 0.5 s of wall time once the loop has run 0.5 s.
  double r_stop = 0.0, r_cont = 0.0;
  std::string text;
  {
    auto rig = fig7_rig();
    const Child c = spawn_host(rig->port(), "1.5", base + "_b.csv");
    ASSERT_GT(c.pid, 0);
    const bool armed = wait_armed_for(rig->rig(), 0.5);
    if (armed) {
      r_stop = rig->rig().status().rig_time;
      ::kill(c.pid, SIGSTOP);
      std::this_thread::sleep_for(500ms);
      r_cont = rig->rig().status().rig_time;
      ::kill(c.pid, SIGCONT);
    }
    const int rc = reap(c, text);
    ASSERT_TRUE(armed) << text;
    ASSERT_EQ(rc, 0) << text;
    const auto st = rig->rig().status();
    EXPECT_EQ(st.watchdog_trips, 0u) << "the rig's heartbeat watchdog (1 s) rode out the stall";
    rig->stop();
  }
  // The rig's loop ran while the host was stopped (slower than real time on a loaded machine).
  EXPECT_GT(r_cont - r_stop, 0.05) << "rig time over the stall";
  const nlohmann::json out = nlohmann::json::parse(text, nullptr, false);
  ASSERT_TRUE(out.is_object()) << text;
  EXPECT_EQ(out.value("outcome", ""), "completed");
  EXPECT_GE(out["on_rig"].value("host_stalls", 0), 1) << "the host noticed its own stall";

  const Rows a = rows_of(base + "_a.csv");
  const Rows b = rows_of(base + "_b.csv");
  EXPECT_GT(b.max_host_gap_s, 0.4) << "the stall shows in the host's clock";
  EXPECT_GE(b.t_end, 1.5);
  // Every sample the stalled host logged equals the undisturbed run's at the same loop time, to
  // the wire's 1 nrad: in the stall window too (those the pty buffered), and after it.
  const double t_stop = r_stop - b.rig_minus_t, t_cont = r_cont - b.rig_minus_t;
  std::size_t common = 0, in_stall = 0, after = 0;
  double max_a = 0.0, max_b = 0.0;
  // Up to --duration: the frame that straddles the disarm says armed for its disarmed sample.
  for (const auto& [t_us, e1] : b.e1) {
    if (t_us > 1'500'000) break;
    const auto it = a.e1.find(t_us);
    if (it == a.e1.end()) continue;
    ++common;
    ASSERT_NEAR(e1, it->second, 1e-9) << "t = " << t_us * 1e-6 << " s";
    const double t = t_us * 1e-6;
    if (t >= t_stop && t <= t_cont) {
      ++in_stall;
      max_b = std::max(max_b, std::abs(e1));
    }
    if (t > t_cont) ++after;
  }
  for (const auto& [t_us, e1] : a.e1) {
    const double t = t_us * 1e-6;
    if (t >= t_stop && t <= t_cont) max_a = std::max(max_a, std::abs(e1));
  }
  EXPECT_GT(in_stall, 0u) << "samples of the stall window reached the log";
  EXPECT_GT(after, 1000u);
  EXPECT_GT(common, 0.5 * static_cast<double>(a.e1.size()));
  RecordProperty("stall_rig_time_s", sci(r_cont - r_stop));
  RecordProperty("stall_window_samples_logged", std::to_string(in_stall));
  RecordProperty("stall_max_abs_e1_rad_undisturbed", sci(max_a));
  RecordProperty("stall_max_abs_e1_rad_logged", sci(max_b));
  for (const char* s : {"_a.csv", "_a.csv.json", "_b.csv", "_b.csv.json"}) {
    std::remove((base + s).c_str());
  }
}

TEST(RigProcess, OnRigTheHostKilledLeavesTheRigDisarmedAtZeroTorqueWithinItsHeartbeatTimeout) {
  const std::string csv = vsa::test::unique_temp("vsa_on_rig_kill", ".csv").string();
  auto rig = fig7_rig();
  const Child c = spawn_host(rig->port(), "60", csv);
  ASSERT_GT(c.pid, 0);
  const bool armed = wait_armed_for(rig->rig(), 0.3);
  const double r_kill = rig->rig().status().rig_time;
  ::kill(c.pid, SIGKILL);
  std::string text;
  reap(c, text);
  ASSERT_TRUE(armed) << text;
  LinkPeer after(rig->port());
  const auto end = std::chrono::steady_clock::now() + 60s;
  const auto fault_of = [](const std::vector<vsa::proto::Message>& v) {
    return std::find_if(v.begin(), v.end(), [](const vsa::proto::Message& m) {
      return m.type == vsa::proto::MsgType::kFault;
    });
  };
  std::vector<vsa::proto::Message> v;
  bool done = false;
  while (!done && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
    v = after.messages();
    const auto f = fault_of(v);
    // The Fault and 100 Samples frames after it.
    done = f != v.cend() && std::count_if(f, v.cend(), [](const vsa::proto::Message& m) {
                              return m.type == vsa::proto::MsgType::kSamples;
                            }) > 100;
  }
  ASSERT_TRUE(done) << "no Fault from the rig after the host died";
  const auto f = fault_of(v);
  EXPECT_EQ(f->fault.code, static_cast<std::uint8_t>(vsa::proto::FaultCode::kWatchdog));
  // The trip is one heartbeat timeout (1 s, the default) after the last heartbeat the rig heard,
  // which the host sent at most a few of its 10 ms ticks before the kill.
  const double trip_after_kill_s = f->fault.rig_time_us * vsa::proto::kTimeScale - r_kill;
  EXPECT_LE(trip_after_kill_s, 1.0 + 0.1);
  EXPECT_GE(trip_after_kill_s, 0.5);
  // Every sample from the frame after the trip on: disarmed, zero torque.
  std::size_t checked = 0;
  for (auto it = f; it != v.cend(); ++it) {
    if (it->type != vsa::proto::MsgType::kSamples) continue;
    if (it->samples.rig_time_us <= f->fault.rig_time_us + 200) continue;
    ++checked;
    EXPECT_EQ(it->samples.status & vsa::proto::kStatusLoopArmed, 0);
    for (const auto& x : it->samples.s) EXPECT_EQ(x.torque_pm, 0);
  }
  EXPECT_GT(checked, 50u);
  const auto st = rig->rig().status();
  EXPECT_FALSE(st.enabled);
  EXPECT_EQ(st.T_pm, 0.0);
  EXPECT_EQ(st.watchdog_trips, 1u);
  RecordProperty("trip_after_kill_rig_s", sci(trip_after_kill_s));
  rig->stop();
  std::remove(csv.c_str());
  std::remove((csv + ".json").c_str());
}
