// Identification against the virtual rig (issue 15): the bench loop records the identification
// study's excitation from a rig whose plant is not the fit's starting point (J + 30 %, C × 2,
// T_c × 0.6), with the rig's 16-bit encoders and angle noise, through a socket pair in lockstep;
// the bench log's armed rows are read back as the fit reads a log (hw::record_from_bench_log)
// and fitted from the study's values. The estimates within 3 % (plant) and 10 % (friction) of the
// rig's truth, and the truth within 3 standard errors (docs/model.md, "Identification"; the
// open-loop record leaves K_a out, the closed-loop one fits the motor's damping C_pm with the
// load's C known: why is stated there).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <utility>

#include "../identify_expect.hpp"
#include "../scratch.hpp"
#include "socket_link.hpp"
#include "vsa/core/identify.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/identify_log.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/protocol.hpp"
#include "vsa/hardware/virtual_rig.hpp"

using namespace std::chrono_literals;
using vsa::hw::BenchLoop;
using vsa::hw::BenchState;

namespace vsa {
namespace {

constexpr double kRecord_s = 3.0;  // rig time armed
constexpr int kEncoderBits = 16;   // 96 µrad per count
constexpr double kNoise_rad = 2e-5;

Scenario study_variant(std::size_t i) {
  return load_study(resource_dir() / "studies" / "identification.json").variants.at(i).scenario;
}

// The rig's plant: not what the fit starts from.
Scenario rig_truth(Scenario s) {
  s.plant.J *= 1.3;
  s.plant.C *= 2.0;
  s.friction.T_c *= 0.6;
  return s;
}

// The open-loop excitation as a bench controller: the study's multisine T_pm from the arm (the
// loop resets its law there), whatever the measurement.
class OpenLoopInput : public Controller {
 public:
  explicit OpenLoopInput(Signal input) : input_(std::move(input)) {}
  // The time since the arm is the sum of the loop's dt (exact µs steps of the rig's clock), not
  // y.t − y.t at the arm: that difference of two rounded rig times rounded with how long the rig
  // ran before the arm, and now and then a command crossed a 4 mN·m step of the wire differently
  // (a second realisation of the record under load, 2 runs in 8).
  Command update(const Measurement&, const ReferenceSample&, double dt) override {
    t_ = started_ ? t_ + dt : 0.0;
    started_ = true;
    Command c;
    c.T_pm = input_.value(t_);
    return c;
  }
  void reset() override { started_ = false; }
  void set_gains(const ControllerGains&) override {}
  void set_model(const ControllerModel&) override {}

 private:
  Signal input_;
  bool started_ = false;
  double t_ = 0.0;  // s since the arm
};

// The armed rows of a bench log that the rig measured enabled, kRecord_s of them at 1 kHz. With the
// rig's noise restarting at the enable and lockstep, these rows are the same however loaded the
// machine was: the test fits one realisation, not one that changes with the frames streamed before
// the arm (an outlier of those failed 2 runs in 20 under two CPU hogs, T_c at 3.0 standard errors).
IdentRecord armed_record(const std::filesystem::path& csv) {
  hw::BenchLog log = hw::read_bench_csv(csv);
  const std::size_t armed = hw::column_index(log, "armed");
  const std::size_t status = hw::column_index(log, "status");
  const auto rows = static_cast<std::size_t>(std::lround(kRecord_s * 1000.0));
  hw::BenchLog cut{log.columns, {}};
  for (const std::vector<double>& row : log.rows) {
    // The rows the rig measured enabled: the cycle the host arms on carries a frame measured
    // before the enable or, on a loaded machine, the first one after; skipping one armed row
    // gave a record one sample off now and then (three outcomes in 20 runs under load).
    const auto bits = static_cast<unsigned>(row.at(status));
    if (row.at(armed) == 0.0 || (bits & proto::kStatusEnabled) == 0) continue;
    if (cut.rows.size() < rows) cut.rows.push_back(row);
  }
  EXPECT_EQ(cut.rows.size(), rows) << "armed rows in " << csv;
  // The rig's clock read something else at the arm in each run (the frames it sent before the
  // host's first one), and the fit's time steps, differences of those rig times, rounded with it:
  // the same rows then fitted 0.1 standard errors apart now and then (2 runs in 8). The record's
  // clock starts at its first row, in the whole µs the rig stamps.
  if (!cut.rows.empty()) {
    const std::size_t clock = hw::column_index(log, "rig_time");
    const double first_us = std::round(cut.rows.front().at(clock) * 1e6);
    for (std::vector<double>& row : cut.rows) {
      row.at(clock) = (std::round(row.at(clock) * 1e6) - first_us) * 1e-6;
    }
  }
  return hw::record_from_bench_log(cut, csv.string());
}

// Runs `controller` on the virtual rig of `truth` for kRecord_s of armed rig time in lockstep
// (the rig waits for each command: the same sampled loop however loaded the machine is) and
// returns the bench log's armed rows as an identification record.
IdentRecord record_on_rig(const Scenario& truth, std::unique_ptr<Controller> controller,
                          hw::BenchConfig cfg, const std::string& name) {
  hw::RigOptions opt;
  opt.lockstep = true;
  opt.watchdog_s = 0.5;
  opt.encoder_bits = kEncoderBits;
  opt.noise_rad = kNoise_rad;
  opt.noise_rad_s = 0.0;
  opt.torque_limit_Nm = 100.0;
  // A socket pair, not a pty: this records a run, it does not test a tty (socket_link.hpp).
  vsa::test::SocketLink link = vsa::test::socket_link();
  hw::VirtualRig rig(truth, std::move(link.rig), opt);
  rig.start();
  // A recording, not a test of the watchdog (BenchSafety.* test that): the host's limits on silence
  // and frame age are 2 s of wall time. With 400 ms the closed-loop record failed twice in the
  // local CI runs of 2026-12-17, alone on the machine too ("a frame 410.908 ms old (bound
  // 400 ms)"): the lockstep rig's clock lags the wall clock while the host is late.
  cfg.watchdog_periods = 2000;
  const std::filesystem::path csv = vsa::test::unique_temp("vsa_identify_rig_" + name, ".csv");
  std::filesystem::path sidecar;
  {
    BenchLoop bench(std::move(link.host), std::move(controller), cfg);
    hw::CsvLogger log(csv, {{"scenario", to_json(truth)}});
    sidecar = log.sidecar_path();
    bench.set_sink(&log);
    bench.start();
    EXPECT_EQ(bench.wait_for({BenchState::kDisarmed, BenchState::kError}, 5), BenchState::kDisarmed)
        << bench.status().message;
    EXPECT_TRUE(bench.arm());
    EXPECT_EQ(bench.wait_for({BenchState::kArmed}, 2), BenchState::kArmed);
    const double armed_at_s = rig.status().rig_time;
    const auto end = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < end && bench.state() == BenchState::kArmed &&
           rig.status().rig_time < armed_at_s + kRecord_s + 0.1) {
      std::this_thread::sleep_for(20ms);
    }
    const auto st = bench.status();
    bench.stop();
    log.close();
    EXPECT_EQ(st.state, BenchState::kArmed) << st.message;
    EXPECT_EQ(st.link.dropped, 0u);
  }
  EXPECT_EQ(rig.status().lockstep_misses, 0u) << "the rig ran on without the host's command";
  rig.stop();
  IdentRecord r = armed_record(csv);
  std::filesystem::remove(csv);
  std::filesystem::remove(sidecar);
  return r;
}

using test::expect_recovered;
using test::param;

void expect_recovers_the_rig(const IdentifyResult& r, const Scenario& truth) {
  expect_recovered(r, "plant.J", truth.plant.J, 0.03);
  expect_recovered(r, "plant.C", truth.plant.C, 0.03);
  expect_recovered(r, "friction.T_c", truth.friction.T_c, 0.10);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST(IdentifyOnRig, OpenLoopMultisineRecordRecoversTheRigsPlant) {
  const Scenario base = study_variant(0);
  const Scenario truth = rig_truth(base);
  hw::BenchConfig cfg;
  cfg.model = controller_model(base);
  cfg.limits.torque_Nm = 100.0;
  cfg.allow_unverified_gains = true;  // an excitation, not a control law
  IdentifyRequest q;
  q.record = record_on_rig(truth, std::make_unique<OpenLoopInput>(base.input), cfg, "open");
  q.base = base;
  // Not K_a: the multisine's few N·m deflect the transmission by a few encoder counts, and with
  // the segments' starting angles fitted its information nearly coincides with theirs
  // (docs/model.md); the closed-loop record gives K_a.
  q.keys = {"plant.J", "plant.C", "friction.T_c"};
  q.options.hold = InputHold::kZeroOrder;  // the rig holds each command for its period
  const IdentifyResult r = identify(q);
  std::printf("open loop on the rig: %zu rows, %zu segments, %d iterations\n", q.record.size(),
              r.segments, r.iterations);
  expect_recovers_the_rig(r, truth);
}

TEST(IdentifyOnRig, ClosedLoopFigure7RecordRecoversTheRigsPlantWithItsMotorDamping) {
  // The Figure 7 law (DOB-SMC) at a tenth of its surface gains: the bench's check before arming
  // refuses kp1 = 1500, kp2 = 50 at 1 kHz (81.5 % of the instants at the 100 N·m limit; the
  // simulated study accepts that), and a tenth is what the bench arms (as Bench.DobSmc…).
  Scenario base = study_variant(1);
  base.controller.kp1 /= 10.0;
  base.controller.kp2 /= 10.0;
  Scenario truth = rig_truth(base);
  truth.plant.C_pm *= 1.2;  // and a motor damping that is not Table 1's
  hw::BenchConfig cfg;
  cfg.model = controller_model(base);
  cfg.reference = base.reference;
  cfg.limits.torque_Nm = base.controller.torque_limit_Nm;
  cfg.scenario = base;  // the Figure 7 law, its gains checked at the rig's rate before arming
  IdentifyRequest q;
  q.record =
      record_on_rig(truth, make_controller(base.controller, controller_model(base)), cfg, "closed");
  q.base = base;
  q.options.hold = InputHold::kZeroOrder;
  // θ̇_pm follows θ̇ through the stiff transmission, so the load's and the motor's damping act as
  // one: fitted together they correlate by −0.99998 and the fit says so. With the load's C known
  // (the open-loop record fits it), the record gives the motor's.
  IdentifyRequest both = q;
  both.keys = {"plant.J", "plant.C", "plant.K_a", "plant.C_pm", "friction.T_c"};
  const IdentifyResult together = identify(both);
  const auto told =
      std::find_if(together.warnings.begin(), together.warnings.end(), [](const std::string& w) {
        return w.find("plant.C and plant.C_pm are correlated") != std::string::npos &&
               w.find("does not tell them apart") != std::string::npos;
      });
  EXPECT_NE(told, together.warnings.end()) << "no warning that C and C_pm are one damping here";
  q.base.plant.C = truth.plant.C;
  q.keys = {"plant.J", "plant.K_a", "plant.C_pm", "friction.T_c"};
  const IdentifyResult r = identify(q);
  std::printf("closed loop on the rig: %zu rows, %zu segments, %d iterations\n", q.record.size(),
              r.segments, r.iterations);
  expect_recovered(r, "plant.J", truth.plant.J, 0.03);
  expect_recovered(r, "plant.K_a", truth.plant.K_a, 0.03);
  expect_recovered(r, "plant.C_pm", truth.plant.C_pm, 0.03);
  expect_recovered(r, "friction.T_c", truth.friction.T_c, 0.10);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// A measurement, not a check (run by hand: vsa_hardware_tests --gtest_also_run_disabled_tests
// --gtest_filter='*StandardErrors*'; about a minute): the open-loop rig record above with the
// rig's noise from 16 seeds, each fitted; are the standard errors of the right size
// (docs/model.md)?
TEST(IdentifyOnRig, DISABLED_StandardErrorsOverTheRigsNoiseSeedsOfTheOpenLoopRecord) {
  const Scenario base = study_variant(0);
  test::ZScores z;
  for (unsigned seed = 1; seed <= 16; ++seed) {
    Scenario truth = rig_truth(base);
    truth.loop.seed = seed;  // the rig's noise (RigOptions::noise_rad) is drawn from it
    hw::BenchConfig cfg;
    cfg.model = controller_model(base);
    cfg.limits.torque_Nm = 100.0;
    cfg.allow_unverified_gains = true;
    IdentifyRequest q;
    q.record = record_on_rig(truth, std::make_unique<OpenLoopInput>(base.input), cfg, "open");
    q.base = base;
    q.keys = {"plant.J", "plant.C", "friction.T_c"};
    q.options.hold = InputHold::kZeroOrder;
    z.add(identify(q), truth);
  }
  z.print();
}

// A bench log kept from a run of the test above on a loaded machine (ASan, two CPU hogs): the
// loop waited 194 frames before arming, so its first segment is all zeros, at rest. The segment's
// starting friction state flipped sign with the fitted starting velocity at 0, its Jacobian
// column was 10⁵ times any other, Ceres refused the covariance (reciprocal condition 4.5·10⁻¹⁵)
// and the fit was pulled (on the whole log C 4.2 and T_c 3.6 standard errors off). The first 799
// rows, seven columns at nine digits (37 kB).
TEST(IdentifyFromRigLog, ALogThatStartsAtRestHasStandardErrorsAndTheTruthWithinThem) {
  Scenario base = study_variant(1);
  base.controller.kp1 /= 10.0;
  base.controller.kp2 /= 10.0;
  const Scenario truth = rig_truth(base);
  IdentifyRequest q;
  q.record =
      hw::read_identification_record(VSA_HW_TEST_DATA "/closed_loop_rig_log_resting_start.csv");
  ASSERT_EQ(q.record.size(), 799u);
  EXPECT_EQ(q.record.theta_rad.front(), 0.0) << "the log starts at rest";
  q.base = base;
  q.keys = {"plant.J", "plant.C", "plant.K_a", "friction.T_c"};
  q.options.hold = InputHold::kZeroOrder;
  const IdentifyResult r = identify(q);
  expect_recovers_the_rig(r, truth);
  expect_recovered(r, "plant.K_a", truth.plant.K_a, 0.03);
}

}  // namespace
}  // namespace vsa
