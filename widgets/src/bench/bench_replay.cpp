#include "vsa/widgets/bench/bench_replay.hpp"

#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "vsa/core/keys.hpp"
#include "vsa/hardware/log.hpp"

namespace vsa::widgets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

BenchReplay load_bench_replay(const std::string& csv, const std::vector<FittedValue>& fitted) {
  const hw::BenchLog log = hw::read_bench_csv(csv);
  std::ifstream sidecar(csv + ".json");
  if (!sidecar) throw std::runtime_error("no sidecar " + csv + ".json");
  const nlohmann::json meta = nlohmann::json::parse(sidecar);
  Scenario sc = parse_scenario(meta.at("scenario"), csv + ".json");
  for (const FittedValue& f : fitted) scenario_key(f.key).set(sc, f.value);
  BenchReplay r;
  r.overlay = hw::overlay_simulation(log, sc);

  const std::size_t t = hw::column_index(log, "t"), armed = hw::column_index(log, "armed"),
                    theta = hw::column_index(log, "theta"),
                    theta_d = hw::column_index(log, "theta_d"), e1 = hw::column_index(log, "e1"),
                    T_cmd = hw::column_index(log, "T_cmd"),
                    T_meas = hw::column_index(log, "T_meas"),
                    T_d_hat = hw::column_index(log, "T_d_hat");
  for (const std::vector<double>& row : log.rows) {
    if (row[armed] == 0.0) continue;
    Sample s;
    s.t = row[t];
    s.theta = row[theta];
    s.theta_d = row[theta_d];
    s.e1 = row[e1];
    s.T_pm = row[T_cmd];
    s.T_a = row[T_meas];
    s.T_d_hat = row[T_d_hat];
    r.rig.push_back(s);
  }
  // The simulation at the log's instants: θ, and its tracking error against the same θd.
  const hw::Overlay& o = r.overlay;
  for (std::size_t i = 0, j = 0; i < o.t.size(); ++i) {
    while (j + 1 < r.rig.size() && r.rig[j].t < o.t[i]) ++j;
    Sample s;
    s.t = o.t[i];
    s.theta = o.theta_sim[i];
    s.theta_d = kNaN;
    s.e1 = j < r.rig.size() ? o.theta_sim[i] - r.rig[j].theta_d : kNaN;
    s.T_pm = s.T_a = s.T_d_hat = kNaN;
    r.sim.push_back(s);
  }
  return r;
}

}  // namespace vsa::widgets
