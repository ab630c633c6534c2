#include "vsa/hardware/gain_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vsa/core/simulation.hpp"
#include "vsa/hardware/bench.hpp"

namespace vsa::hw {

namespace {

std::string figures(const GainCheck& c) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%.0f Hz over %.3g s: saturated in %.1f %% of the control instants, max |e1| = "
                "%.3g rad",
                c.rate_hz, c.simulated_s, 100.0 * c.saturated_fraction, c.max_abs_e1_rad);
  return buf;
}

}  // namespace

GainCheck check_gains_at_rate(const Scenario& scenario, double rate_hz, const BenchLimits& limits) {
  GainCheck c;
  c.rate_hz = rate_hz;
  if (!scenario.closed_loop()) {
    c.verdict = "the scenario has no controller";
    return c;
  }
  if (!(rate_hz >= 1.0)) {
    c.verdict = "no control rate to check the gains at";
    return c;
  }
  Scenario s = scenario;
  const double period = 1.0 / rate_hz;
  s.loop.sample_period = period;
  s.controller.torque_limit_Nm = limits.torque_Nm;
  // The fast setting (docs/model.md): DOPRI5 lands on every control instant.
  s.sim.integrator = IntegratorType::kDopri5;
  s.sim.rtol = 1e-5;
  s.sim.atol = 1e-7;
  s.sim.max_dt = std::min(2e-4, period);
  s.sim.dt = std::min(1e-5, period);
  s.sim.duration = std::min(scenario.sim.duration, kGainCheckSeconds);
  s.sim.output_dt = period;
  std::size_t instants = 0, saturated = 0;
  try {
    Simulation sim(s);
    while (!sim.finished()) {
      const Sample x = sim.advance();
      ++instants;
      c.simulated_s = x.t;
      c.max_abs_e1_rad = std::max(c.max_abs_e1_rad, std::abs(x.e1));
      if (std::abs(x.T_pm) >= limits.torque_Nm * (1.0 - 1e-9)) ++saturated;
    }
  } catch (const DivergenceError& e) {
    c.verdict = "at " + std::to_string(static_cast<long>(std::lround(rate_hz))) +
                " Hz the simulated loop diverges: " + e.what();
    return c;
  } catch (const ScenarioError& e) {
    c.verdict = std::string("the scenario cannot be simulated at the bench rate: ") + e.what();
    return c;
  }
  c.saturated_fraction = instants > 0 ? static_cast<double>(saturated) / instants : 0.0;
  if (c.saturated_fraction > kMaxSaturatedFraction) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.4g", limits.torque_Nm);
    c.verdict = std::string("the gains saturate the torque limit (") + limit + " N·m) at " +
                figures(c) + "; the bound is " +
                std::to_string(static_cast<int>(100 * kMaxSaturatedFraction)) + " %";
    return c;
  }
  c.passed = true;
  c.verdict = "gains verified at " + figures(c);
  return c;
}

}  // namespace vsa::hw
