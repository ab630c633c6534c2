// What one control period costs on the Cortex-M7 image, as far as QEMU can tell: under
// `-icount shift=0` QEMU's virtual clock advances one step per guest instruction, so the SysTick
// counter (running from the core clock) counts instructions. A loop of known length calibrates
// ticks to instructions. The figure is instructions executed per update, not M7 cycles (QEMU
// models no pipeline, caches or FPU latencies; the DWT cycle counter is not modelled).
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "vsa/control/controller.hpp"
#include "vsa/control/reference.hpp"
#include "vsa/control/velocity_estimator.hpp"

namespace {

using namespace vsa::control;

constexpr int kUpdates = 1000;
constexpr double kPeriod_s = 1e-4;

// SysTick's control/status, reload and current-value registers.
volatile std::uint32_t& reg(std::uint32_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
constexpr std::uint32_t kSysTickCsr = 0xE000E010u, kSysTickRvr = 0xE000E014u,
                        kSysTickCvr = 0xE000E018u;

void start_systick() {
  reg(kSysTickRvr) = 0x00FFFFFFu;
  reg(kSysTickCvr) = 0u;
  reg(kSysTickCsr) = 0x5u;  // enabled, core clock, no interrupt
}
std::uint32_t now() {
  return reg(kSysTickCvr);
}
// SysTick counts down through 24 bits (every interval here is far shorter).
std::uint32_t ticks_since(std::uint32_t start) {
  return (start - now()) & 0x00FFFFFFu;
}

// Instructions per SysTick tick: a loop of two instructions (subs, bne) per pass.
double instructions_per_tick() {
  std::uint32_t n = 200000;
  const std::uint32_t t0 = now();
  asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n));
  return 2.0 * 200000 / ticks_since(t0);
}

Measurement ys[kUpdates];
ReferenceSample rs[kUpdates];
std::int64_t counts[kUpdates];

void prepare() {
  const Reference reference;
  for (int k = 0; k < kUpdates; ++k) {
    const double t = k * kPeriod_s;
    rs[k] = reference.sample(t);
    ys[k].t = t;
    ys[k].theta = rs[k].theta_d + 1e-5 * std::sin(40.0 * t);
    ys[k].omega = rs[k].dtheta_d;
    ys[k].theta_pm = ys[k].theta + 5e-3;
    ys[k].omega_pm = ys[k].omega;
    counts[k] = std::llround(ys[k].theta / 4.79e-5);
  }
}

double per_update(const char* what, Controller& c, double per_tick) {
  double sink = 0.0;
  const std::uint32_t t0 = now();
  for (int k = 0; k < kUpdates; ++k) sink += c.update(ys[k], rs[k], kPeriod_s).T_pm;
  const double n = ticks_since(t0) * per_tick / kUpdates;
  std::printf("# %s: %.0f instructions per update (T_pm sum %.6g)\n", what, n, sink);
  return n;
}

}  // namespace

int main() {
  start_systick();
  const double per_tick = instructions_per_tick();
  std::printf("# %.3f instructions per SysTick tick (calibrated)\n", per_tick);
  std::printf("# state in RAM: control::Controller %u bytes, VelocityEstimator %u bytes\n",
              static_cast<unsigned>(sizeof(Controller)),
              static_cast<unsigned>(sizeof(VelocityEstimator)));
  prepare();
  ControllerModel constant_k;
  Controller dob(constant_k);
  dob.set_gains({});
  per_update("DOB-SMC, constant K", dob, per_tick);
  ControllerModel mechanism;
  mechanism.stiffness =
      StiffnessProfile::mechanism(MechanismGeometry{}, StiffnessDrive::kLoadAngle);
  Controller dob_mechanism(mechanism);
  dob_mechanism.set_gains({});
  per_update("DOB-SMC, K of Eq. 2", dob_mechanism, per_tick);
  VelocityEstimator e(4.79e-5, kDefaultVelocityCutoff_Hz);
  double sink = 0.0;
  const std::uint32_t t0 = now();
  for (int k = 0; k < kUpdates; ++k)
    sink += e.update(counts[k], static_cast<std::uint32_t>(k * 100));
  std::printf("# VelocityEstimator: %.0f instructions per update (sum %.6g)\n",
              ticks_since(t0) * per_tick / kUpdates, sink);
  return 0;
}
