// The virtual rig as its own process (vsa-rig-sim), as a user runs it: the bench loop connects
// to the pty it prints, runs, and sees a clear error when the rig process goes away.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../scratch.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/log.hpp"

#ifndef VSA_RIG_SIM_PATH
#error "VSA_RIG_SIM_PATH must name the vsa-rig-sim executable"
#endif

using namespace std::chrono_literals;
using vsa::hw::BenchState;

namespace {

class PdLaw : public vsa::Controller {
 public:
  vsa::Command update(const vsa::Measurement& y, const vsa::ReferenceSample& r, double) override {
    vsa::Command c;
    c.T_pm = 40.0 * (r.theta_d - y.theta) + 1.5 * (r.dtheta_d - y.omega) + 5.0 * y.theta +
             0.2212 * 9.81 * 0.15 * std::sin(y.theta);
    c.terms.e1 = y.theta - r.theta_d;
    return c;
  }
  void reset() override {}
  void set_gains(const vsa::ControllerGains&) override {}
  void set_model(const vsa::ControllerModel&) override {}
};

// Starts vsa-rig-sim with a pipe on its stdout; returns its pid and the pty path it printed.
pid_t spawn_rig(std::string& path) {
  int out[2];
  if (::pipe(out) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A test killed by CTest's timeout must not leave its rig running (two orphaned rigs under
    // TSan took 1.3 cores for an hour): the child goes with its parent.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::execl(VSA_RIG_SIM_PATH, VSA_RIG_SIM_PATH, "--set", "stiffness.K0=5", "--watchdog-ms", "500",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  FILE* f = ::fdopen(out[0], "r");
  char line[256] = {};
  if (f == nullptr || std::fgets(line, sizeof line, f) == nullptr) return -1;
  path = line;
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  std::fclose(f);
  return pid;
}

}  // namespace

TEST(RigProcess, BenchAgainstVsaRigSimAndTheRigProcessDying) {
  std::string path;
  const pid_t pid = spawn_rig(path);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << path;
  vsa::hw::BenchConfig cfg;
  cfg.allow_unverified_gains = true;  // a scripted law, not a scenario
  cfg.watchdog_periods = 400;
  cfg.realtime_priority = 30;
  vsa::hw::BenchLoop bench(vsa::hw::make_serial_transport(path, 0), std::make_unique<PdLaw>(), cfg);
  bench.start();
  ASSERT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 5), BenchState::kDisarmed)
      << bench.status().message;
  ASSERT_TRUE(bench.arm());
  ASSERT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(bench.state(), BenchState::kArmed) << bench.status().message;
  ASSERT_EQ(::kill(pid, SIGKILL), 0);  // the rig (or its USB adapter) vanishes
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_EQ(bench.wait_for({BenchState::kError}, 3), BenchState::kError);
  const auto st = bench.status();
  EXPECT_EQ(st.reason, vsa::hw::DisarmReason::kLinkError);
  EXPECT_NE(st.message.find(path), std::string::npos) << st.message;
  EXPECT_GT(st.link.telemetry, 100u);
  EXPECT_EQ(st.link.dropped, 0u);
  bench.stop();
}

// Runs vsa-sim rig against its virtual rig, sends `sig` once it runs armed, and checks the exit
// code, the outcome's words and a log that ends disarmed with zero torque commanded.
void signal_ends_the_run_with_an_estop(int sig, int exit_code, const std::string& words) {
  // A name no earlier run can have left behind: a stale log from a test process that had the
  // same pid (CI runs thousands of processes, pids wrap) and failed before removing it looked
  // "running" at once, and the signal killed the child before it had installed its handler.
  const std::string csv = vsa::test::unique_temp("vsa_sig_" + std::to_string(sig), ".csv").string();
  std::remove(csv.c_str());
  std::remove((csv + ".json").c_str());
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // A test killed by CTest's timeout must not leave its rig running (two orphaned rigs under
    // TSan took 1.3 cores for an hour): the child goes with its parent.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::execl(VSA_SIM_PATH, VSA_SIM_PATH, "rig", "--virtual", "--study", VSA_FIG12_STUDY, "--variant",
            "1", "--rate", "2000", "--watchdog-periods", "2000", "--duration", "60",
            "--torque-limit", "60", "--log", csv.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  // Wait until it is running armed (the log grows), then Ctrl+C. Generous: under ASan on a busy
  // machine the child needs seconds to start and arm.
  const auto end = std::chrono::steady_clock::now() + 60s;
  bool running = false;
  while (std::chrono::steady_clock::now() < end && !running) {
    std::this_thread::sleep_for(50ms);
    try {
      // Armed rows: the child arms only after it has installed its signal handlers.
      const auto log = vsa::hw::read_bench_csv(csv);
      const auto a = std::find(log.columns.begin(), log.columns.end(), "armed");
      const auto ai = static_cast<std::size_t>(a - log.columns.begin());
      running = a != log.columns.end() && log.rows.size() > 400 &&
                std::any_of(log.rows.begin(), log.rows.end(),
                            [&](const auto& r) { return r.size() > ai && r[ai] == 1.0; });
    } catch (const std::exception&) {
    }
  }
  ASSERT_TRUE(running);
  ASSERT_EQ(::kill(pid, sig), 0);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  // A run that ended on its own before the signal came says so in its result.
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << "; printed:\n"
                                 << text;
  EXPECT_EQ(WEXITSTATUS(status), exit_code) << text;
  EXPECT_NE(text.find(words), std::string::npos) << text;
  // The log is complete, and it ends disarmed with zero torque commanded.
  const auto log = vsa::hw::read_bench_csv(csv);
  ASSERT_GT(log.rows.size(), 400u);
  const auto& cols = log.columns;
  const auto col = [&](const char* n) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), n) - cols.begin());
  };
  const auto& last = log.rows.back();
  EXPECT_EQ(last[col("armed")], 0.0);
  EXPECT_EQ(last[col("T_cmd")], 0.0);
  bool was_armed = false;
  for (const auto& r : log.rows) was_armed = was_armed || r[col("armed")] == 1.0;
  EXPECT_TRUE(was_armed);
  // An e-stop, not a plain stop (whose log would end the same way): the bench was e-stopped
  // when the run ended.
  std::ifstream sidecar(csv + ".json");
  const nlohmann::json meta = nlohmann::json::parse(sidecar, nullptr, false);
  ASSERT_TRUE(meta.is_object());
  EXPECT_EQ(meta.value("state_at_end", std::string()), "e-stopped") << meta.dump();
  EXPECT_EQ(meta.value("outcome", std::string()), words + ", rig disarmed");
  std::remove(csv.c_str());
  std::remove((csv + ".json").c_str());
}

TEST(RigProcess, CtrlCInVsaSimRigEStopsAndLeavesZeroTorqueInTheLog) {
  signal_ends_the_run_with_an_estop(SIGINT, 130, "interrupted (Ctrl+C): e-stop");
}

TEST(RigProcess, SigtermInVsaSimRigIsReportedAsSuchAndEStops) {
  signal_ends_the_run_with_an_estop(SIGTERM, 143, "terminated (SIGTERM): e-stop");
}
