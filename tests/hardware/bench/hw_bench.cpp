// vsa-hw-bench: performance numbers of bench mode (not a test; nothing here asserts).
//   loop    — the bench loop against the virtual rig over a pty: period jitter, missed cycles
//   maxrate — the highest telemetry rate sustained without a missed cycle or a lost frame
//   machine — a bare SCHED_FIFO clock_nanosleep loop: what this machine allows at all
//   log     — the CSV logger at 5 kHz × 22 channels in real time
//   codec   — frames encoded + decoded per second
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "../../scratch.hpp"
#include "machine.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/crc.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace {

using Clock = std::chrono::steady_clock;

class HoldController : public vsa::Controller {
 public:
  vsa::Command update(const vsa::Measurement& y, const vsa::ReferenceSample& r, double) override {
    vsa::Command c;
    c.T_pm = 40.0 * (r.theta_d - y.theta) + 1.5 * (r.dtheta_d - y.omega) + 5.0 * y.theta;
    c.terms.e1 = y.theta - r.theta_d;
    return c;
  }
  void reset() override {}
  void set_gains(const vsa::ControllerGains&) override {}
  void set_model(const vsa::ControllerModel&) override {}
};

struct LoopResult {
  vsa::hw::BenchStatus st;
  vsa::hw::RigStatus rig;
};

// What else happened on the machine while `run` ran: steal, and the CPU time of all processes.
template <class F>
void with_machine_report(F&& run) {
  const auto a = vsa::hwbench::cpu_times();
  const double own = vsa::hwbench::process_cpu_s();
  const std::string load = vsa::hwbench::load_average();
  const auto t0 = Clock::now();
  run();
  const auto b = vsa::hwbench::cpu_times();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpus = static_cast<double>(std::thread::hardware_concurrency());
  const double busy = std::max(0.0, wall * cpus - (b.idle_s - a.idle_s));
  const double ours = vsa::hwbench::process_cpu_s() - own;
  std::printf(
      "  machine: steal %.0f ms; CPU busy %.1f s, of which this process %.1f s, others %.1f s; "
      "load average %s -> %s\n",
      (b.steal_s - a.steal_s) * 1e3, busy, ours, std::max(0.0, busy - ours), load.c_str(),
      vsa::hwbench::load_average().c_str());
}

LoopResult run_loop(unsigned rate, double seconds, int rt, bool lockstep, bool quiet) {
  vsa::Scenario sc;
  sc.stiffness = vsa::StiffnessProfile::constant(5.0);
  vsa::hw::PtyPair pty;
  vsa::hw::RigOptions ro;
  ro.telemetry_rate_hz = rate;
  ro.realtime_priority = rt;
  ro.lockstep = lockstep;
  ro.watchdog_s = 1.0;
  vsa::hw::VirtualRig rig(sc, vsa::hw::make_fd_transport(pty.release_master(), "rig"), ro);
  rig.start();
  vsa::hw::BenchConfig cfg;
  cfg.telemetry_rate_hz = rate;
  cfg.realtime_priority = rt;
  cfg.watchdog_periods = static_cast<int>(rate);  // 1 s: measure, do not disarm
  vsa::hw::BenchLoop bench(vsa::hw::make_serial_transport(pty.slave_path(), 3000000),
                           std::make_unique<HoldController>(), cfg);
  bench.start();
  if (bench.wait_for({vsa::hw::BenchState::kDisarmed}, 5) != vsa::hw::BenchState::kDisarmed) {
    std::fprintf(stderr, "no handshake: %s\n", bench.status().message.c_str());
    return {};
  }
  bench.arm();
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  vsa::hw::BenchSample s;
  while (Clock::now() < end) {
    while (bench.pop_sample(s)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  LoopResult r{bench.status(), rig.status()};
  bench.stop();
  rig.stop();
  if (!quiet) {
    const auto& l = r.st.link;
    std::printf(
        "rate %5u Hz  %4.0f s  realtime=%d  measured %.1f Hz  cycles %llu  missed %llu  dropped "
        "%llu  rejected %llu\n"
        "  period  p50 %7.1f  p99 %7.1f  max %9.1f us\n"
        "  jitter  p50 %7.1f  p99 %7.1f  max %9.1f us   (|period - nominal|)\n"
        "  latency p50 %7.1f  p99 %7.1f  max %9.1f us   (telemetry in -> command out)\n"
        "  rtt     p50 %7.1f  p99 %7.1f  max %9.1f us   (command out -> echo in)\n"
        "  rig: %llu periods skipped (tick > half a period late), slowest tick %.3f ms of "
        "integration, state %s\n",
        rate, seconds, r.st.realtime ? 1 : 0, l.loop_rate_hz,
        static_cast<unsigned long long>(r.st.cycles),
        static_cast<unsigned long long>(l.missed_cycles),
        static_cast<unsigned long long>(l.dropped), static_cast<unsigned long long>(l.rejected),
        l.period.p50, l.period.p99, l.period.max, l.jitter.p50, l.jitter.p99, l.jitter.max,
        l.latency.p50, l.latency.p99, l.latency.max, l.rtt.p50, l.rtt.p99, l.rtt.max,
        static_cast<unsigned long long>(r.rig.overruns), r.rig.max_step_compute_s * 1e3,
        vsa::hw::to_string(r.st.state).c_str());
  }
  return r;
}

void log_bench(unsigned rate, double seconds) {
  const auto csv = vsa::test::unique_temp("vsa_hw_bench_log", ".csv");
  vsa::hw::CsvLogger log(csv, {});
  const auto t0 = Clock::now();
  const auto n = static_cast<std::uint64_t>(rate * seconds);
  double worst_push_us = 0.0;
  for (std::uint64_t i = 0; i < n; ++i) {
    vsa::hw::BenchSample s;
    s.host_time = static_cast<double>(i) / rate;
    s.theta = std::sin(s.host_time);
    s.seq = static_cast<std::uint16_t>(i);
    const auto a = Clock::now();
    log.push(s);
    worst_push_us = std::max(worst_push_us,
                             std::chrono::duration<double, std::micro>(Clock::now() - a).count());
    std::this_thread::sleep_until(t0 +
                                  std::chrono::duration<double>(static_cast<double>(i + 1) / rate));
  }
  const auto c0 = Clock::now();
  log.close();
  const double drain_ms = std::chrono::duration<double, std::milli>(Clock::now() - c0).count();
  std::printf(
      "log: %u Hz x %zu columns for %.0f s: %llu rows written, %llu dropped, slowest push %.1f "
      "us, close (drain + fsync) %.1f ms, %.1f MB\n",
      rate, vsa::hw::bench_columns().size(), seconds,
      static_cast<unsigned long long>(log.rows_written()),
      static_cast<unsigned long long>(log.rows_dropped()), worst_push_us, drain_ms,
      static_cast<double>(std::filesystem::file_size(csv)) / 1e6);
  std::filesystem::remove(csv);
  std::filesystem::remove(std::filesystem::path(csv.string() + ".json"));
}

void codec_bench() {
  vsa::proto::Telemetry t;
  t.theta = 123456;
  t.omega_pm = -98765;
  const auto m = vsa::proto::make_message(t);
  std::uint8_t wire[vsa::proto::kMaxWireFrame];
  vsa::proto::StreamDecoder<vsa::hw::BoostCrc16> dec;
  std::uint64_t got = 0;
  const int n = 2'000'000;
  const auto a = Clock::now();
  for (int i = 0; i < n; ++i) {
    t.seq = static_cast<std::uint16_t>(i);
    const std::size_t k = vsa::proto::encode_frame<vsa::hw::BoostCrc16>(vsa::proto::make_message(t),
                                                                        wire, sizeof wire);
    dec.feed(wire, k, [&](const vsa::proto::Message&) { ++got; });
  }
  const double s = std::chrono::duration<double>(Clock::now() - a).count();
  (void)m;
  std::printf("codec: %llu telemetry frames encoded + decoded in %.3f s: %.0f ns per frame\n",
              static_cast<unsigned long long>(got), s, 1e9 * s / n);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vsa-hw-bench — bench-mode performance numbers"};
  app.require_subcommand(1);
  unsigned rate = 1000;
  double seconds = 60;
  int rt = 50;
  bool lockstep = false;
  auto* loop = app.add_subcommand("loop", "bench loop vs. virtual rig over a pty");
  loop->add_option("--rate", rate);
  loop->add_option("--seconds", seconds);
  loop->add_option("--rt-priority", rt);
  loop->add_flag("--lockstep", lockstep);
  auto* maxrate = app.add_subcommand("maxrate", "highest rate without misses");
  double per_rate = 10;
  maxrate->add_option("--seconds", per_rate, "seconds per rate");
  maxrate->add_option("--rt-priority", rt);
  auto* machine = app.add_subcommand("machine", "bare SCHED_FIFO periodic loop (no rig, no pty)");
  machine->add_option("--rate", rate);
  machine->add_option("--seconds", seconds);
  machine->add_option("--rt-priority", rt);
  auto* logc = app.add_subcommand("log", "CSV logger throughput in real time");
  unsigned log_rate = 5000;
  double log_seconds = 5;
  logc->add_option("--rate", log_rate);
  logc->add_option("--seconds", log_seconds);
  app.add_subcommand("codec", "codec throughput");
  CLI11_PARSE(app, argc, argv);
  if (app.got_subcommand("loop")) {
    with_machine_report([&] { run_loop(rate, seconds, rt, lockstep, false); });
  }
  if (app.got_subcommand("machine")) {
    with_machine_report([&] {
      const auto w = vsa::hwbench::bare_loop(rate, seconds, rt);
      std::printf(
          "machine: bare loop %u Hz %.0f s at SCHED_FIFO %d: %llu wake-ups, %llu periods skipped, "
          "%llu wake-ups > 200 us late\n  lateness p50 %7.1f  p99 %7.1f  max %9.1f us\n",
          rate, seconds, rt, static_cast<unsigned long long>(w.wakes),
          static_cast<unsigned long long>(w.skipped), static_cast<unsigned long long>(w.late_200),
          w.p50, w.p99, w.max);
    });
  }
  if (app.got_subcommand("maxrate")) {
    unsigned best = 0;
    for (unsigned r : {1000u, 2000u, 4000u, 5000u, 8000u, 10000u, 16000u, 20000u}) {
      LoopResult res;
      with_machine_report([&] { res = run_loop(r, per_rate, rt, false, false); });
      const bool ok =
          res.st.link.missed_cycles == 0 && res.st.link.dropped == 0 && res.st.link.telemetry > 0;
      if (ok) best = r;
    }
    std::printf("highest rate with zero missed cycles and zero lost frames: %u Hz\n", best);
  }
  if (app.got_subcommand("log")) log_bench(log_rate, log_seconds);
  if (app.got_subcommand("codec")) codec_bench();
  return 0;
}
