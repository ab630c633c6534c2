// vsa-sim bench: throughput of the paper setting and of the fast setting, with the fast setting's
// error against the paper setting.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "variant_choice.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa::cli {

namespace {

struct BenchOptions {
  std::string study = (resource_dir() / "studies" / "fig2_friction_constant_k.json").string();
  std::size_t variant = 0;
  int repeat = 3;
  std::vector<std::string> fast = {"sim.integrator=dopri5", "sim.rtol=1e-5", "sim.atol=1e-7",
                                   "sim.max_dt=2e-4"};
};

struct Timing {
  std::vector<Sample> samples;
  std::size_t steps = 0;
  double best_s = 1e300;      // wall clock
  double best_cpu_s = 1e300;  // this thread's CPU time: fair on a machine that is busy elsewhere
};

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Timing time_runs(const Scenario& s, int repeat) {
  Timing t;
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_s();
    Simulation sim(s);
    std::vector<Sample> out;
    out.push_back(sim.current());
    while (!sim.finished()) out.push_back(sim.advance());
    t.best_cpu_s = std::min(t.best_cpu_s, thread_cpu_s() - cpu0);
    t.best_s = std::min(
        t.best_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    t.steps = sim.steps();
    t.samples = std::move(out);
  }
  return t;
}

// A divergence names the variant and the setting.
Timing timed(const Scenario& s, int repeat, const std::string& what) {
  try {
    return time_runs(s, repeat);
  } catch (const DivergenceError& e) {
    throw DivergenceError("variant \"" + what + ": " + e.what());
  }
}

void report(const char* label, const Scenario& s, const Timing& t) {
  const double steps = static_cast<double>(t.steps);
  std::printf(
      "%-6s %-6s dt=%-7.2g steps=%-8zu wall %8.2f ms (%6.1f ns/step, %6.1fx real time)  "
      "cpu %8.2f ms (%6.1f ns/step, %6.1fx real time, %5.1f M steps/s)\n",
      label, s.sim.integrator == IntegratorType::kRk4 ? "rk4" : "dopri5", s.sim.dt, t.steps,
      1e3 * t.best_s, 1e9 * t.best_s / steps, s.sim.duration / t.best_s, 1e3 * t.best_cpu_s,
      1e9 * t.best_cpu_s / steps, s.sim.duration / t.best_cpu_s, 1e-6 * steps / t.best_cpu_s);
}

void bench_command(const BenchOptions& o) {
  const Study study = load_study(o.study);
  choose_variant(study, o.variant, o.study);  // in range, or a message listing the variants
  const Scenario paper = study.variants[o.variant].scenario;
  // Checked before the first (seconds long) run: a bad override is refused at once.
  const Scenario fast = parse_scenario(to_json(paper), "fast setting", o.fast);
  std::printf("study %s, variant \"%s\", %.3g s simulated, best of %d\n", study.name.c_str(),
              study.variants[o.variant].label.c_str(), paper.sim.duration, o.repeat);
  const std::string& label = study.variants[o.variant].label;
  const Timing ref = timed(paper, o.repeat, label + "\", paper setting");
  report("paper", paper, ref);
  const Timing quick = timed(fast, o.repeat, label + "\", fast setting");
  report("fast", fast, quick);
  double err = 0.0;
  const std::size_t n = std::min(ref.samples.size(), quick.samples.size());
  for (std::size_t i = 0; i < n; ++i)
    err = std::max(err, std::abs(ref.samples[i].theta - quick.samples[i].theta));
  std::printf("fast setting: max |dtheta| against the paper setting = %.3g rad over %zu samples\n",
              err, n);
}

}  // namespace

void register_bench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "throughput of the paper setting and the fast setting");
  cmd->add_option("--study", opts->study, "study or scenario JSON")->check(CLI::ExistingFile);
  cmd->add_option("--variant", opts->variant, "index of the study variant to time");
  cmd->add_option("--repeat", opts->repeat, "runs per setting (the best is reported)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--fast", opts->fast, "overrides that make the fast setting");
  cmd->callback([opts] { bench_command(*opts); });
}

}  // namespace vsa::cli
