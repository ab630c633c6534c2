// The GUI's identification job without Qt: records from a run and from files, the fit on its
// thread, Cancel, and records the engine refuses.
#include "vsa/workbench/identify_job.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "vsa/core/simulation.hpp"

namespace vsa::workbench {
namespace {

// Open loop, 25·sin(2πt) N·m at K = 100 N·m/rad without friction: 0.2 s at 1 ms rows.
Scenario short_open_loop() {
  Scenario s;
  s.name = "ident";
  s.friction.enabled = false;
  s.sim.dt = 1e-6;
  s.sim.output_dt = 1e-3;
  s.sim.duration = 0.2;
  return s;
}

// Waits (bounded) for the job to leave kRunning.
IdentifyJobStatus wait_done(const IdentifyJob& job) {
  for (int i = 0; i < 6000 && !job.done(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return job.status();
}

IdentifyRequest request_for(const Scenario& truth, const Scenario& base) {
  const std::vector<Sample> run_samples = run(truth);
  IdentifySource src = record_from_samples(run_samples, truth, "run");
  IdentifyRequest q;
  q.record = std::move(src.record);
  q.base = base;
  q.keys = {"plant.J"};
  q.options.hold = src.hold;
  q.options.segment_s = 0.1;
  q.options.max_iterations = 20;
  return q;
}

TEST(IdentifyJob, ARunWithJTimes1_3IdentifiesJNearTheTruth) {
  const Scenario base = short_open_loop();
  Scenario truth = base;
  truth.plant.J *= 1.3;
  IdentifyJob job(request_for(truth, base));
  const IdentifyJobStatus st = wait_done(job);
  ASSERT_EQ(st.state, IdentifyJobState::kFinished) << st.error;
  const std::optional<IdentifyResult> r = job.result();
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->parameters.size(), 1u);
  EXPECT_FALSE(r->cancelled);
  EXPECT_EQ(r->parameters[0].initial, base.plant.J);
  EXPECT_NEAR(r->parameters[0].value, truth.plant.J, 0.01 * truth.plant.J);
  EXPECT_GT(st.progress.iteration, 0);  // the progress the dialog shows was reported
}

TEST(IdentifyJob, CancelStopsTheFitAndSaysCancelled) {
  const Scenario base = short_open_loop();
  Scenario truth = base;
  truth.plant.J *= 1.3;
  truth.plant.C *= 2.0;
  IdentifyRequest q = request_for(truth, base);
  q.keys = {"plant.J", "plant.C"};
  q.options.max_iterations = 200;
  IdentifyJob job(std::move(q));
  job.cancel();
  const IdentifyJobStatus st = wait_done(job);
  ASSERT_EQ(st.state, IdentifyJobState::kFinished) << st.error;
  ASSERT_TRUE(job.result().has_value());
  EXPECT_TRUE(job.result()->cancelled);
  EXPECT_LE(job.result()->iterations, 1);
}

TEST(IdentifyJob, ATooShortRecordIsRefusedBeforeAnyThread) {
  const Scenario s = short_open_loop();
  Scenario shorter = s;
  shorter.sim.duration = 0.02;  // 21 rows
  const std::vector<Sample> samples = run(shorter);
  try {
    (void)record_from_samples(samples, s, "run");
    FAIL() << "a record of 21 rows was accepted";
  } catch (const IdentifyError& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
  }
  // The same record handed to the job directly: refused by the constructor, no fit started.
  IdentifyRequest q;
  q.record.origin = "run";
  for (const Sample& x : samples) {
    q.record.t_s.push_back(x.t);
    q.record.theta_rad.push_back(x.theta);
    q.record.theta_pm_rad.push_back(x.theta_pm);
    q.record.T_pm_Nm.push_back(x.T_pm);
  }
  q.base = s;
  q.keys = {"plant.J"};
  EXPECT_THROW(IdentifyJob job(std::move(q)), IdentifyError);
}

TEST(IdentifyJob, ANaNInTheRecordIsRefusedNamingItsRowAndColumn) {
  const Scenario s = short_open_loop();
  std::vector<Sample> samples = run(s);
  samples[7].theta_pm = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)record_from_samples(samples, s, "run");
    FAIL() << "a NaN was accepted";
  } catch (const IdentifyError& e) {
    EXPECT_NE(std::string(e.what()).find("row 8, column theta_pm"), std::string::npos) << e.what();
  }
}

TEST(IdentifyJob, AnEngineRefusalOnTheThreadIsReportedAsFailed) {
  const Scenario s = short_open_loop();
  IdentifyRequest q = request_for(s, s);
  q.keys = {"controller.kp1"};  // a scenario key that no record of the plant identifies
  IdentifyJob job(std::move(q));
  const IdentifyJobStatus st = wait_done(job);
  EXPECT_EQ(st.state, IdentifyJobState::kFailed);
  EXPECT_NE(st.error.find("controller.kp1"), std::string::npos) << st.error;
  EXPECT_FALSE(job.result().has_value());
}

TEST(IdentifyJob, ABenchLogIsReadOverTheRigClockWithTheAppliedTorqueWithoutVelocities) {
  // The bench log's columns (hardware/log.hpp), t = 0 while disarmed; T_meas differs from T_cmd.
  std::string csv = "host_time,rig_time,t,theta,omega,theta_pm,omega_pm,T_cmd,T_meas,armed\n";
  for (int i = 0; i < 60; ++i) {
    const double t = 1e-3 * i;
    csv += std::to_string(t) + ',' + std::to_string(5.0 + t) + ",0," + std::to_string(0.1 * t) +
           ",0.1," + std::to_string(0.2 * t) + ",0.2,1.5,1.25,0\n";
  }
  const IdentifySource src = parse_identify_csv(csv, "bench.csv", InputHold::kSmooth);
  EXPECT_TRUE(src.bench_log);
  EXPECT_EQ(src.hold, InputHold::kZeroOrder);
  ASSERT_EQ(src.record.size(), 60u);
  EXPECT_DOUBLE_EQ(src.record.t_s[1], 5.001);
  EXPECT_DOUBLE_EQ(src.record.T_pm_Nm[0], 1.25);
  EXPECT_FALSE(src.record.has_velocities());  // the rig's filtered θ̇ lag: left out
}

TEST(IdentifyJob, ARunCsvKeepsItsColumnsAndTheGivenHold) {
  std::string csv = "variant,t,theta,omega,theta_pm,omega_pm,T_pm\n";
  for (int i = 0; i < 60; ++i) {
    csv += "a," + std::to_string(1e-3 * i) + ",0.1,0.2,0.3,0.4,2.5\n";
  }
  const IdentifySource src = parse_identify_csv(csv, "run.csv", InputHold::kSmooth);
  EXPECT_FALSE(src.bench_log);
  EXPECT_EQ(src.hold, InputHold::kSmooth);
  EXPECT_DOUBLE_EQ(src.record.T_pm_Nm[59], 2.5);
}

TEST(IdentifyJob, AFileWithoutTheColumnsNamesTheMissingOne) {
  try {
    (void)parse_identify_csv("t,theta,T_pm\n0,0,0\n", "x.csv", InputHold::kSmooth);
    FAIL();
  } catch (const IdentifyError& e) {
    EXPECT_NE(std::string(e.what()).find("theta_pm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsa::workbench
