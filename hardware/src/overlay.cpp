#include "vsa/hardware/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vsa/core/simulation.hpp"

namespace vsa::hw {

Overlay overlay_simulation(const BenchLog& log, const Scenario& scenario) {
  const std::size_t ct = column_index(log, "t"), carmed = column_index(log, "armed"),
                    ctheta = column_index(log, "theta"), crig = column_index(log, "rig_time");
  Overlay o;
  double first_rig = 0.0, last_rig = 0.0;
  for (const auto& row : log.rows) {
    if (row[carmed] == 0.0) continue;
    if (o.t.empty()) first_rig = row[crig];
    last_rig = row[crig];
    o.t.push_back(row[ct]);
    o.theta_rig.push_back(row[ctheta]);
  }
  if (o.t.size() < 2) throw std::runtime_error("bench log has fewer than two armed rows");
  const double period = (last_rig - first_rig) / static_cast<double>(o.t.size() - 1);
  Scenario s = scenario;
  s.loop.sample_period = period;
  s.sim.duration = o.t.back();
  s.sim.output_dt = period;
  const std::vector<Sample> sim = run(s);
  o.theta_sim.resize(o.t.size());
  o.residual.resize(o.t.size());
  double sum2 = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < o.t.size(); ++i) {
    // Linear interpolation of the simulation at the log's instant.
    while (j + 1 < sim.size() && sim[j + 1].t < o.t[i]) ++j;
    double th = sim[j].theta;
    if (j + 1 < sim.size() && sim[j + 1].t > sim[j].t) {
      const double a = std::clamp((o.t[i] - sim[j].t) / (sim[j + 1].t - sim[j].t), 0.0, 1.0);
      th = sim[j].theta + a * (sim[j + 1].theta - sim[j].theta);
    }
    o.theta_sim[i] = th;
    o.residual[i] = o.theta_rig[i] - th;
    sum2 += o.residual[i] * o.residual[i];
    o.max_abs = std::max(o.max_abs, std::abs(o.residual[i]));
  }
  o.rms = std::sqrt(sum2 / static_cast<double>(o.t.size()));
  return o;
}

}  // namespace vsa::hw
