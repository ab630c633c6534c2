// The rig core's work per 10 kHz period on the host (issue 12), Google Benchmark:
//   host loop (v1): one command frame decoded and applied, the watchdog, the encoders read, θ̇
//                   estimated, the limits checked and one telemetry frame encoded;
//   on-rig (v2):    one heartbeat frame decoded, the watchdog, the encoders, θ̇, the limits, one
//                   DOB-SMC update (the paper's gains) and the torque, and every second period a
//                   Samples frame encoded (decimation 1: the most the rig ever sends).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "vsa/hardware/protocol.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/serial_link.hpp"
#include "vsa/rig/wire_control.hpp"

namespace {

class MemoryPort final : public vsa::rig::SerialRigPort {
 public:
  vsa::rig::EncoderSample read_encoders() override {
    // A small oscillation: the estimator works, the limits are never reached.
    s.theta_counts = s.theta_counts == 0 ? 3 : 0;
    s.theta_pm_counts = s.theta_pm_counts == 0 ? -5 : 0;
    return s;
  }
  void apply_torque(double T_pm_Nm, double) override { T_pm = T_pm_Nm; }
  std::uint32_t now_us() override { return now; }
  bool write_bytes(const std::uint8_t*, std::size_t n) override {
    tx_bytes += n;
    return true;
  }
  std::size_t read_bytes(std::uint8_t* out, std::size_t cap) override {
    std::size_t n = 0;
    while (n < cap && pos < rx_len) out[n++] = rx[pos++];
    return n;
  }

  vsa::rig::EncoderSample s{};
  double T_pm = 0.0;
  std::uint32_t now = 0;
  std::uint64_t tx_bytes = 0;
  std::uint8_t rx[vsa::proto::kMaxWireFrame] = {};
  std::size_t rx_len = 0, pos = 0;
};

void BM_RigCorePeriodAt10kHz(benchmark::State& state) {
  MemoryPort port;
  vsa::rig::RigConfig cfg;
  cfg.telemetry_rate_hz = 10000;
  cfg.encoder_bits = 17;
  cfg.angle_limit_rad = 10.0;
  cfg.velocity_limit_rad_s = 100.0;
  vsa::rig::RigCore core(port, cfg);
  vsa::rig::SerialLink link(core, port);
  link.poll();
  vsa::proto::Hello h;
  h.telemetry_rate_hz = 10000;
  port.rx_len = vsa::proto::encode_frame(vsa::proto::make_message(h), port.rx, sizeof port.rx);
  link.poll();
  vsa::proto::Command c;
  c.flags = vsa::proto::kCmdEnable;
  c.torque_pm = 250;
  for (auto _ : state) {
    ++c.seq;
    port.rx_len = vsa::proto::encode_frame(vsa::proto::make_message(c), port.rx, sizeof port.rx);
    port.pos = 0;
    port.now += 100;
    link.poll();
    benchmark::DoNotOptimize(port.tx_bytes);
  }
  if (!core.enabled() || port.tx_bytes == 0) state.SkipWithError("the rig did not run");
  state.counters["telemetry_bytes_per_period"] =
      static_cast<double>(port.tx_bytes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RigCorePeriodAt10kHz);

void send(MemoryPort& port, vsa::rig::SerialLink& link, const vsa::proto::Message& m) {
  port.rx_len = vsa::proto::encode_frame(m, port.rx, sizeof port.rx);
  port.pos = 0;
  link.poll();
}

void BM_RigCoreOnRigControlPeriodAt10kHz(benchmark::State& state) {
  MemoryPort port;
  vsa::rig::RigConfig cfg;
  cfg.encoder_bits = 17;
  cfg.angle_limit_rad = 10.0;
  cfg.velocity_limit_rad_s = 100.0;
  vsa::rig::RigCore core(port, cfg);
  vsa::rig::SerialLink link(core, port);
  link.poll();
  vsa::proto::Hello h;
  h.version = vsa::proto::kProtocolVersion2;
  send(port, link, vsa::proto::make_message(h));
  vsa::proto::Mode mode;
  mode.mode = static_cast<std::uint8_t>(vsa::proto::ControlMode::kOnRig);
  mode.control_rate_hz = 10000;
  mode.decimation = 1;
  send(port, link, vsa::proto::make_message(mode));
  send(port, link, vsa::proto::make_message(vsa::rig::gains_to_wire(vsa::ControllerGains{}, 1)));
  port.now += 100;
  link.poll();  // the gains take effect at this boundary
  vsa::proto::Command arm;
  arm.flags = vsa::proto::kCmdEnable;
  send(port, link, vsa::proto::make_message(arm));
  vsa::proto::Heartbeat hb;
  const std::uint64_t steps_before = core.control_steps();
  for (auto _ : state) {
    ++hb.seq;
    port.rx_len = vsa::proto::encode_frame(vsa::proto::make_message(hb), port.rx, sizeof port.rx);
    port.pos = 0;
    port.now += 100;
    link.poll();
    benchmark::DoNotOptimize(port.T_pm);
  }
  if (!core.enabled() ||
      core.control_steps() - steps_before != static_cast<std::uint64_t>(state.iterations())) {
    state.SkipWithError("the on-rig loop did not run once per period");
  }
  state.counters["samples_bytes_per_period"] =
      static_cast<double>(port.tx_bytes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RigCoreOnRigControlPeriodAt10kHz);

}  // namespace

BENCHMARK_MAIN();
