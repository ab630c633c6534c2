// The rig core's protocol work per telemetry period on the host (issue 12): one command frame
// decoded and applied, the watchdog, the encoders read, θ̇ estimated, the limits checked and one
// telemetry frame encoded, at 10 kHz of the fake port's clock. Google Benchmark.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "vsa/hardware/protocol.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/serial_link.hpp"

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

}  // namespace

BENCHMARK_MAIN();
