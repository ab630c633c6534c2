// The bench replay's Figure 12 overlay with an identified model: the fitted values replace the
// sidecar's, so a rig whose load is heavier than the logged scenario says is simulated right.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <fstream>
#include <nlohmann/json.hpp>

#include "vsa/core/simulation.hpp"
#include "vsa/widgets/bench/bench_replay.hpp"

namespace vsa::widgets {
namespace {

// DOB-SMC at a 2 kHz loop, 0.2 s, one output row per control period (a lockstep rig's log).
Scenario short_loop() {
  Scenario s;
  s.controller.type = ControllerType::kDobSmc;
  s.sim.dt = 1e-6;
  s.loop.sample_period = 5e-4;
  s.sim.output_dt = 5e-4;
  s.sim.duration = 0.2;
  return s;
}

// A bench log of `rig` (its columns as hardware/log.hpp names them, every row armed) with a
// sidecar that says `logged` ran.
void write_log(const std::string& csv, const Scenario& rig, const Scenario& logged) {
  std::ofstream out(csv);
  out << "rig_time,t,armed,theta,theta_d,e1,T_cmd,T_meas,T_d_hat\n";
  out.precision(17);
  for (const Sample& x : run(rig)) {
    out << x.t << ',' << x.t << ",1," << x.theta << ',' << x.theta_d << ',' << x.e1 << ',' << x.T_pm
        << ',' << x.T_pm << ',' << x.T_d_hat << '\n';
  }
  std::ofstream(csv + ".json") << nlohmann::json{{"scenario", to_json(logged)}}.dump();
}

TEST(BenchReplayFitted, TheFittedValuesReplaceTheSidecarsInTheOverlay) {
  const QTemporaryDir dir;
  const std::string csv = dir.filePath(QStringLiteral("rig.csv")).toStdString();
  const Scenario logged = short_loop();
  Scenario rig = logged;
  rig.plant.J *= 1.3;  // the rig's real load, which an identification found
  write_log(csv, rig, logged);

  const BenchReplay plain = load_bench_replay(csv);
  const BenchReplay fitted = load_bench_replay(csv, {{"plant.J", rig.plant.J}});
  ASSERT_EQ(fitted.overlay.t.size(), plain.overlay.t.size());
  EXPECT_GT(plain.overlay.max_abs, 0.0);
  EXPECT_LT(fitted.overlay.max_abs, 1e-3 * plain.overlay.max_abs)
      << "plain " << plain.overlay.max_abs << " rad, fitted " << fitted.overlay.max_abs << " rad";
}

TEST(BenchReplayFitted, AFittedValueOutOfRangeIsRefusedNamingTheKey) {
  const QTemporaryDir dir;
  const std::string csv = dir.filePath(QStringLiteral("rig.csv")).toStdString();
  write_log(csv, short_loop(), short_loop());
  try {
    (void)load_bench_replay(csv, {{"plant.J", -1.0}});
    FAIL() << "a negative inertia was simulated";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plant.J"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsa::widgets
