// Google Benchmark: the core's throughput at the paper setting and the fast settings.
// Run: build/tests/bench/vsa_core_benchmarks  (not part of CTest: speed is not a unit test).
#include <benchmark/benchmark.h>

#include <cmath>

#include "vsa/control/controller.hpp"
#include "vsa/control/reference.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/core/identify.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/core/sweep.hpp"

namespace {

vsa::Scenario study_variant(const char* file, std::size_t variant,
                            const std::vector<std::string>& sets = {}) {
  return vsa::load_study(vsa::resource_dir() / "studies" / file, sets)
      .variants.at(variant)
      .scenario;
}

// Leaves the upper halves of the AVX registers dirty, as Qt's or libm's AVX code can leave a
// thread that then runs the simulation (see core/include/vsa/core/simd_state.hpp).
void dirty_upper_avx_state() {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx")) asm volatile("vpcmpeqd %%ymm9, %%ymm9, %%ymm9" ::: "xmm9");
#endif
}

// Integrates `duration` simulated seconds per iteration; reports integration steps per second.
void run_scenario(benchmark::State& state, const vsa::Scenario& s, bool dirty_avx = false) {
  std::size_t steps = 0;
  for (auto _ : state) {
    if (dirty_avx) dirty_upper_avx_state();
    vsa::Simulation sim(s);
    while (!sim.finished()) benchmark::DoNotOptimize(sim.advance());
    steps += sim.steps();
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["sim_s/s"] = benchmark::Counter(
      s.sim.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Fig2PaperSetting(benchmark::State& state) {
  run_scenario(state, study_variant("fig2_friction_constant_k.json", 0, {"sim.duration=0.5"}));
}
void BM_Fig2FastSetting(benchmark::State& state) {
  run_scenario(state, study_variant("fig2_friction_constant_k.json", 0,
                                    {"sim.integrator=dopri5", "sim.rtol=1e-5", "sim.atol=1e-7",
                                     "sim.max_dt=2e-4"}));
}
// The same after AVX code left the registers dirty: as fast as BM_Fig2FastSetting, because the
// core clears the state before integrating (without that, 5–9x slower on this machine's Xeon).
void BM_Fig2FastSettingAfterAvxCode(benchmark::State& state) {
  run_scenario(
      state,
      study_variant("fig2_friction_constant_k.json", 0,
                    {"sim.integrator=dopri5", "sim.rtol=1e-5", "sim.atol=1e-7", "sim.max_dt=2e-4"}),
      true);
}
void BM_Fig7ClosedLoopPaperSetting(benchmark::State& state) {
  run_scenario(state, study_variant("fig7_tracking_constant_k.json", 0, {"sim.duration=0.5"}));
}
void BM_Fig7ClosedLoopFastSetting(benchmark::State& state) {
  run_scenario(state, study_variant("fig7_tracking_constant_k.json", 0, {"sim.dt=2e-5"}));
}

// One control period of the portable core at the rig's 10 kHz (issue 12: the rig core's whole
// period under 5 µs on the host): a DOB-SMC update (Eqs. 9–29), optionally with the reference
// sample and K from the mechanism of Eq. 2 instead of a constant.
void control_period(benchmark::State& state, const vsa::control::StiffnessProfile& k,
                    bool with_reference) {
  vsa::control::ControllerModel model;
  model.stiffness = k;
  vsa::control::Controller c(model);
  if (!c.set_gains(vsa::ControllerGains{}).ok()) state.SkipWithError("default gains refused");
  const vsa::control::Reference reference;
  const double dt = 1e-4;  // s
  vsa::control::ReferenceSample r = reference.sample(0.25);
  vsa::control::Measurement y;
  double t = 0.0;
  for (auto _ : state) {
    t += dt;
    y.t = t;
    y.theta = 0.5 + 1e-3 * std::sin(t);
    y.omega = 0.2;
    y.theta_pm = y.theta + 2e-3;
    if (with_reference) r = reference.sample(t);
    benchmark::DoNotOptimize(c.update(y, r, dt));
  }
}
void BM_ControlCoreDobSmcUpdate(benchmark::State& state) {
  control_period(state, vsa::control::StiffnessProfile::constant(100.0), false);
}
void BM_ControlCoreReferenceAndDobSmcUpdate(benchmark::State& state) {
  control_period(state, vsa::control::StiffnessProfile::constant(100.0), true);
}
void BM_ControlCoreReferenceAndDobSmcUpdateMechanismK(benchmark::State& state) {
  control_period(state,
                 vsa::control::StiffnessProfile::mechanism(
                     vsa::control::MechanismGeometry{}, vsa::control::StiffnessDrive::kLoadAngle),
                 true);
}

BENCHMARK(BM_Fig2PaperSetting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig2FastSetting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig2FastSettingAfterAvxCode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig7ClosedLoopPaperSetting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig7ClosedLoopFastSetting)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ControlCoreDobSmcUpdate);
BENCHMARK(BM_ControlCoreReferenceAndDobSmcUpdate);
BENCHMARK(BM_ControlCoreReferenceAndDobSmcUpdateMechanismK);

// Issue 13: 100 fast-setting closed-loop runs of Figure 7 (RK4 at 20 µs, as
// BM_Fig7ClosedLoopFastSetting; a grid of 100 kp1 values) through the sweep engine on 1 and on 2
// threads. The speed-up is the ratio of the two wall times (docs/sweeps.md has the measured ones).
void BM_Sweep100Fig7FastSetting(benchmark::State& state) {
  const vsa::Scenario base = study_variant("fig7_tracking_constant_k.json", 0, {"sim.dt=2e-5"});
  const vsa::sweep::Sweep sweep = vsa::sweep::make_sweep(
      base, vsa::sweep::make_spec({"controller.kp1=1000:2000:100"}, {}, 0, 1, 100),
      {"rms_e1", "max_abs_e1", "chattering_Nm_per_s"}, {});
  const auto threads = static_cast<unsigned>(state.range(0));
  std::size_t rows = 0;
  for (auto _ : state) {
    vsa::sweep::run_sweep(sweep, std::nullopt, threads, [&](std::string_view) { ++rows; });
  }
  state.counters["runs/s"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep100Fig7FastSetting)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// Issue 14: the closed-loop Bode of Figure 7's DOB-SMC loop sampled at 0.5 ms on 1000 points,
// linearisation and matrix exponential included (target < 5 ms).
void BM_ClosedLoopBode1000Points(benchmark::State& state) {
  vsa::Scenario s = study_variant("fig7_tracking_constant_k.json", 0);
  s.loop.sample_period = 5e-4;
  const std::vector<double> f = vsa::log_grid(0.1, 999.0, 1000);
  for (auto _ : state) {
    const vsa::SampledLoop loop = vsa::sampled_loop(s, vsa::start_point(s));
    benchmark::DoNotOptimize(vsa::loop_bode(loop, f));
  }
}
BENCHMARK(BM_ClosedLoopBode1000Points)->Unit(benchmark::kMillisecond);

// Issue 14: the H1 estimate of a 10 s log at 10 kHz (100 000 samples, 8 Welch segments of
// 22 222 samples; target < 100 ms).
void BM_Frf10sLogAt10kHz(benchmark::State& state) {
  std::vector<double> u(100000), y(100000);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double t = static_cast<double>(i) * 1e-4;
    u[i] = std::sin(2.0 * 3.14159265358979 * 37.0 * t) + std::sin(1234.5 * t * t);
    y[i] = i > 0 ? 0.9 * y[i - 1] + 0.1 * u[i] : 0.0;
  }
  for (auto _ : state) benchmark::DoNotOptimize(vsa::estimate_frf(u, y, 1e-4, 8));
}
BENCHMARK(BM_Frf10sLogAt10kHz)->Unit(benchmark::kMillisecond);

// Issue 15: four parameters (J, C, K_a, T_c) fitted to a 10 s record at 1 kHz of the
// identification study's closed-loop variant (the Figure 7 controller, held commands), on 2
// threads; target < 30 s.
void BM_Identify4Params10sAt1kHz(benchmark::State& state) {
  vsa::Scenario truth = study_variant("identification.json", 1);
  truth.plant.J *= 1.3;
  truth.plant.C *= 2.0;
  truth.friction.T_c *= 0.6;
  vsa::IdentifyRequest q;
  q.base = study_variant("identification.json", 1);
  q.keys = {"plant.J", "plant.C", "plant.K_a", "friction.T_c"};
  q.options.threads = 2;
  for (const vsa::Sample& x : vsa::run(truth)) {
    q.record.t_s.push_back(x.t);
    q.record.theta_rad.push_back(x.theta);
    q.record.theta_pm_rad.push_back(x.theta_pm);
    q.record.T_pm_Nm.push_back(x.T_pm);
  }
  q.record.origin = "closed-loop record";
  int iterations = 0;
  for (auto _ : state) {
    const vsa::IdentifyResult r = vsa::identify(q);
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.final_cost);
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_Identify4Params10sAt1kHz)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
