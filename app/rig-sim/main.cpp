// vsa-rig-sim: the virtual VSA rig. Runs the core plant (Eq. 1, RK4 at h = 1 µs) in real time
// behind the rig protocol on a pseudo-terminal and prints the device path for the host to open.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "vsa/core/scenario.hpp"
#include "vsa/core/version.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/virtual_rig.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vsa-rig-sim — the virtual VSA test rig on a pseudo-terminal"};
  app.set_version_flag("--version", vsa::version_text("vsa-rig-sim"));
  std::string study;
  std::size_t variant = 0;
  std::vector<std::string> overrides;
  bool slcan = false;
  std::string link;
  double duration = 0.0;
  bool verbose = false;
  vsa::hw::RigOptions o;
  o.realtime_priority = 0;
  double watchdog_ms = o.watchdog_s * 1e3, latency_ms = 0.0;
  app.add_option("--study", study, "study or scenario JSON whose plant the rig runs")
      ->check(CLI::ExistingFile);
  app.add_option("--variant", variant, "variant of the study (index)");
  app.add_option("--set", overrides, "scenario override key=value (repeatable)");
  app.add_flag("--slcan", slcan, "speak SLCAN (a USB–CAN adapter with the rig on its bus)");
  std::string can;
  app.add_option("--can", can,
                 "be a rig on this SocketCAN interface (e.g. vcan0) instead of a pty");
  app.add_option("--link", link, "also make this path a symlink to the pty (stable name)");
  app.add_option("--rate", o.telemetry_rate_hz, "telemetry rate in Hz (the host may ask another)");
  app.add_option("--watchdog-ms", watchdog_ms, "rig command watchdog in ms of rig time");
  app.add_option("--latency-ms", latency_ms, "extra telemetry latency in ms");
  app.add_option("--noise-rad", o.noise_rad, "angle noise sigma in rad (default: scenario)");
  app.add_option("--noise-rad-s", o.noise_rad_s, "velocity noise sigma in rad/s");
  app.add_option("--encoder-bits", o.encoder_bits, "encoder resolution (default: scenario)");
  app.add_option("--torque-limit", o.torque_limit_Nm, "drive torque limit in N·m (0 = none)");
  app.add_option("--angle-limit", o.angle_limit_rad, "fault above this |theta| in rad");
  app.add_option("--velocity-limit", o.velocity_limit_rad_s, "fault above this |omega| in rad/s");
  app.add_option("--drop", o.impairments.drop_probability, "probability a telemetry frame is lost")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--corrupt", o.impairments.corrupt_probability,
                 "probability a telemetry frame is corrupted on the wire")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--seed", o.impairments.seed, "seed of the injected faults");
  app.add_flag("--lockstep", o.lockstep,
               "hardware-in-the-loop lockstep: wait for each command (deterministic loop)");
  app.add_option("--rt-priority", o.realtime_priority, "SCHED_FIFO priority (0 = normal)");
  app.add_option("--duration", duration, "exit after this many seconds (0 = until Ctrl+C)");
  app.add_flag("-v,--verbose", verbose, "print the rig status every second");
  CLI11_PARSE(app, argc, argv);
  o.watchdog_s = watchdog_ms * 1e-3;
  o.latency_s = latency_ms * 1e-3;

  try {
    vsa::Scenario sc;
    if (!study.empty()) {
      const vsa::Study st = vsa::load_study(study, overrides);
      if (variant >= st.variants.size()) throw std::runtime_error("--variant out of range");
      sc = st.variants[variant].scenario;
    } else if (!overrides.empty()) {
      sc = vsa::parse_scenario(vsa::to_json(sc), "defaults", overrides);
    }
    vsa::hw::PtyPair pty;
    const std::string path = can.empty() ? pty.slave_path() : "can:" + can;
    std::unique_ptr<vsa::hw::Transport> transport;
    if (!can.empty()) {
      transport = vsa::hw::make_socketcan_transport(can);
    } else if (slcan) {
      transport = vsa::hw::make_slcan_fd_transport(pty.release_master(), "virtual-rig",
                                                   vsa::hw::SlcanRole::kAdapter);
    } else {
      transport = vsa::hw::make_fd_transport(pty.release_master(), "virtual-rig");
    }
    vsa::hw::VirtualRig rig(sc, std::move(transport), o);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    rig.start();
    if (!link.empty() && can.empty()) {
      std::error_code ec;
      std::filesystem::remove(link, ec);
      std::filesystem::create_symlink(path, link);
    }
    std::printf("%s\n", path.c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "vsa-rig-sim: %s rig on %s (%u Hz, watchdog %.0f ms)%s\n",
                 !can.empty() ? "SocketCAN"
                 : slcan      ? "SLCAN"
                              : "serial",
                 path.c_str(), o.telemetry_rate_hz, watchdog_ms, o.lockstep ? ", lockstep" : "");
    const auto t0 = std::chrono::steady_clock::now();
    auto last_print = t0;
    while (g_stop == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const auto now = std::chrono::steady_clock::now();
      const auto st = rig.status();
      if (!st.error.empty()) {
        std::fprintf(stderr, "vsa-rig-sim: %s\n", st.error.c_str());
        break;
      }
      if (verbose && now - last_print > std::chrono::seconds(1)) {
        last_print = now;
        std::fprintf(stderr,
                     "t=%.3f s  %s  T_pm=%+.3f N·m  theta=%+.4f rad  commands=%llu  "
                     "telemetry=%llu  watchdog trips=%llu  skipped periods=%llu  rejected=%u\n",
                     st.rig_time, st.enabled ? "ENABLED " : "disabled", st.T_pm, st.theta,
                     static_cast<unsigned long long>(st.commands),
                     static_cast<unsigned long long>(st.telemetry_sent),
                     static_cast<unsigned long long>(st.watchdog_trips),
                     static_cast<unsigned long long>(st.overruns), st.link.decode.rejected());
      }
      if (duration > 0 && now - t0 > std::chrono::duration<double>(duration)) break;
    }
    rig.stop();
    if (!link.empty()) {
      std::error_code ec;
      std::filesystem::remove(link, ec);
    }
  } catch (const std::exception& e) {
    std::cerr << "vsa-rig-sim: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
