// The rig identification (issue 15): records made in simulation with encoder quantisation and
// noise from parameters the fit does not start from, fitted back; bad records and requests refused
// with the reason; the warnings for what a record cannot identify; the Table 2 inertia.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "../identify_expect.hpp"
#include "test_util.hpp"
#include "vsa/core/identify.hpp"
#include "vsa/core/paper_table2.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

constexpr int kEncoderBits = 16;     // 2^16 counts per revolution: 96 µrad per count
constexpr double kNoise_rad = 2e-5;  // angle noise on top of the quantisation

// The truth the records are made from: not the fit's starting values (issue 15).
Scenario perturbed(Scenario s) {
  s.plant.J *= 1.3;
  s.plant.C *= 2.0;
  s.friction.T_c *= 0.6;
  return s;
}

// A record of `s` as a rig's encoders would give it: θ and θ_pm quantised to 2^bits counts per
// revolution plus Gaussian noise; T_pm as commanded.
IdentRecord encoder_record(const Scenario& s, unsigned seed) {
  const double q = 2.0 * std::numbers::pi / std::ldexp(1.0, kEncoderBits);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, kNoise_rad);
  IdentRecord r;
  r.origin = "simulated record";
  for (const Sample& x : run(s)) {
    r.t_s.push_back(x.t);
    r.theta_rad.push_back(q * std::round(x.theta / q) + noise(rng));
    r.theta_pm_rad.push_back(q * std::round(x.theta_pm / q) + noise(rng));
    r.T_pm_Nm.push_back(x.T_pm);
  }
  return r;
}

Scenario study_variant(std::size_t i) {
  return load_study(test::study_path("identification.json")).variants.at(i).scenario;
}

std::string identify_error_of_csv(const std::string& text) {
  try {
    parse_run_csv(text, "run.csv");
  } catch (const IdentifyError& e) {
    return e.what();
  }
  return "";
}

using test::expect_recovered;
using test::param;

// Open loop, the identification study's multisine logged at 2 kHz (a continuous input sampled at
// 1 kHz biases K_a by the interpolation: docs/model.md).
TEST(Identify, OpenLoopStudyRecordRecoversJCKaAndCoulombFriction) {
  Scenario truth = perturbed(study_variant(0));
  truth.sim.duration = 3.0;
  truth.sim.output_dt = 5e-4;
  IdentifyRequest q;
  q.record = encoder_record(truth, 1);
  q.base = study_variant(0);  // starts from the defaults, not the truth
  q.keys = {"plant.J", "plant.C", "plant.K_a", "friction.T_c"};
  q.options.hold = InputHold::kSmooth;  // the open-loop multisine is continuous
  q.options.segment_s = 0.25;
  const IdentifyResult r = identify(q);
  expect_recovered(r, "plant.J", truth.plant.J, 0.03);
  expect_recovered(r, "plant.C", truth.plant.C, 0.03);
  expect_recovered(r, "plant.K_a", truth.plant.K_a, 0.03);
  expect_recovered(r, "friction.T_c", truth.friction.T_c, 0.10);
  EXPECT_EQ(param(r, "plant.J").initial, q.base.plant.J);
  EXPECT_DOUBLE_EQ(r.fitted.plant.J, param(r, "plant.J").value);
  EXPECT_LT(r.final_cost, 1e-3 * r.initial_cost);
  ASSERT_EQ(r.channels.size(), 2u);
  for (const ChannelFit& c : r.channels) {
    EXPECT_LT(c.nrmse, 1e-3) << c.channel;
    EXPECT_EQ(c.residual.size(), q.record.size());
  }
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// Closed loop: the Figure 7 controller sampled at 1 kHz on encoder counts; its logged command is
// the input (held over each period, as the rig holds it).
TEST(Identify, ClosedLoopFigure7RecordRecoversJKaCpmAndCoulombFriction) {
  Scenario truth = perturbed(study_variant(1));
  truth.plant.C = study_variant(1).plant.C;  // C is not fitted here: C_pm is
  truth.plant.C_pm *= 1.2;
  truth.sim.duration = 3.0;
  IdentifyRequest q;
  q.record = encoder_record(truth, 2);
  q.base = study_variant(1);
  q.keys = {"plant.J", "plant.K_a", "plant.C_pm", "friction.T_c"};
  const IdentifyResult r = identify(q);
  expect_recovered(r, "plant.J", truth.plant.J, 0.03);
  expect_recovered(r, "plant.K_a", truth.plant.K_a, 0.03);
  expect_recovered(r, "plant.C_pm", truth.plant.C_pm, 0.03);
  expect_recovered(r, "friction.T_c", truth.friction.T_c, 0.10);
}

// A measurement, not a check (run by hand: vsa_core_tests --gtest_also_run_disabled_tests
// --gtest_filter='*StandardErrors*'; 35 s): are the standard errors of the right size? The
// closed-loop record above with 24 noise seeds, with and without the encoders' quantisation
// (docs/model.md, "Are the standard errors of the right size?").
TEST(Identify, DISABLED_StandardErrorsOverNoiseSeedsOfTheClosedLoopRecord) {
  Scenario truth = perturbed(study_variant(1));
  truth.plant.C = study_variant(1).plant.C;
  truth.plant.C_pm *= 1.2;
  truth.sim.duration = 3.0;
  const std::vector<Sample> run_samples = run(truth);
  const double q = 2.0 * std::numbers::pi / std::ldexp(1.0, kEncoderBits);
  for (const bool quantised : {false, true}) {
    std::printf("%s\n", quantised ? "quantised to 16 bits, plus noise" : "noise alone");
    test::ZScores z;
    for (unsigned seed = 100; seed < 124; ++seed) {
      std::mt19937 rng(seed);
      std::normal_distribution<double> noise(0.0, kNoise_rad);
      const auto measured = [&](double x) {
        return (quantised ? q * std::round(x / q) : x) + noise(rng);
      };
      IdentifyRequest r;
      r.record.origin = "simulated record";
      for (const Sample& x : run_samples) {
        r.record.t_s.push_back(x.t);
        r.record.theta_rad.push_back(measured(x.theta));
        r.record.theta_pm_rad.push_back(measured(x.theta_pm));
        r.record.T_pm_Nm.push_back(x.T_pm);
      }
      r.base = study_variant(1);
      r.keys = {"plant.J", "plant.K_a", "plant.C_pm", "friction.T_c"};
      z.add(identify(r), truth);
    }
    z.print();
  }
}

IdentRecord small_record() {
  Scenario s = study_variant(0);
  s.sim.duration = 0.3;
  return encoder_record(s, 3);
}

std::string identify_error(const IdentifyRequest& q) {
  try {
    identify(q);
  } catch (const IdentifyError& e) {
    return e.what();
  }
  return "";
}

TEST(Identify, RefusesKeysThatAreNotScenarioKeysOrNotIdentifiable) {
  IdentifyRequest q;
  q.record = small_record();
  q.base = study_variant(0);
  q.keys = {"plant.Jx"};
  EXPECT_NE(identify_error(q).find("unknown scenario key \"plant.Jx\""), std::string::npos);
  q.keys = {"sim.dt"};
  EXPECT_NE(identify_error(q).find("\"sim.dt\" cannot be fitted"), std::string::npos);
  q.keys = {"plant.J", "plant.J"};
  EXPECT_NE(identify_error(q).find("named twice"), std::string::npos);
  q.keys = {};
  EXPECT_NE(identify_error(q).find("no parameters"), std::string::npos);
  q.keys = {"plant.m", "plant.L1"};
  EXPECT_NE(identify_error(q).find("only as the gravity torque"), std::string::npos);
  q.keys = {"friction.T_c"};
  q.base.friction.enabled = false;
  EXPECT_NE(identify_error(q).find("not in use"), std::string::npos);
  q.base = study_variant(0);
  q.base.plant.C = 0.0;
  q.keys = {"plant.C"};
  EXPECT_NE(identify_error(q).find("positive starting value"), std::string::npos);
}

TEST(Identify, RefusesBadRecordsNamingTheRowAndColumn) {
  IdentifyRequest q;
  q.base = study_variant(0);
  q.keys = {"plant.J"};
  q.record = small_record();
  q.record.theta_pm_rad[7] = std::nan("");
  EXPECT_NE(identify_error(q).find("row 8, column theta_pm: not a finite number"),
            std::string::npos);
  q.record = small_record();
  q.record.t_s[10] = q.record.t_s[9];
  EXPECT_NE(identify_error(q).find("row 11, column t: time"), std::string::npos);
  q.record = small_record();
  q.record.T_pm_Nm.pop_back();
  EXPECT_NE(identify_error(q).find("column T_pm has"), std::string::npos);
  q.record = small_record();
  q.record.t_s.resize(20);
  q.record.theta_rad.resize(20);
  q.record.theta_pm_rad.resize(20);
  q.record.T_pm_Nm.resize(20);
  EXPECT_NE(identify_error(q).find("20 rows are too short"), std::string::npos);
}

TEST(Identify, RunCsvReaderMapsColumnsByNameAndRefusesMissingOnes) {
  const std::string good =
      "t,theta,omega,theta_pm,omega_pm,K,T_pm\n"
      "0,0.1,1,0.2,2,100,3\n"
      "0.001,0.11,1.1,0.21,2.1,100,3.1\n";
  EXPECT_NE(identify_error_of_csv(good).find("2 rows are too short"), std::string::npos);
  EXPECT_NE(identify_error_of_csv("t,theta,theta_pm\n0,0,0\n").find("no column \"T_pm\""),
            std::string::npos);
  EXPECT_NE(identify_error_of_csv("t,theta,theta_pm,T_pm\n0,0,x,1\n")
                .find("line 2, column theta_pm: \"x\" is not a number"),
            std::string::npos);
  std::ostringstream csv;
  csv << "variant,t,theta,theta_pm,T_pm\n";
  for (int i = 0; i < 60; ++i) csv << "\"a, b\"," << i * 1e-3 << "," << i << "," << 2 * i << ",1\n";
  const IdentRecord r = parse_run_csv(csv.str(), "run.csv");
  ASSERT_EQ(r.size(), 60u);
  EXPECT_EQ(r.theta_pm_rad[5], 10.0);
  EXPECT_FALSE(r.has_velocities());
  EXPECT_NE(identify_error_of_csv(csv.str() + "\"c\",1,1,1,1\n").find("a second variant \"c\""),
            std::string::npos);
}

TEST(Identify, WarnsAboutParametersTheRecordCannotTellApart) {
  // C and δ2 are both viscous torques on the load: a record sees only their sum.
  IdentifyRequest q;
  Scenario s = study_variant(0);
  s.sim.duration = 1.0;
  q.record = encoder_record(s, 4);
  q.base = study_variant(0);
  q.keys = {"plant.C", "friction.delta2"};
  q.options.hold = InputHold::kSmooth;
  const IdentifyResult r = identify(q);
  ASSERT_FALSE(r.warnings.empty());
  const std::string& w = r.warnings.front();
  EXPECT_NE(w.find("plant.C"), std::string::npos) << w;
  EXPECT_NE(w.find("friction.delta2"), std::string::npos) << w;
}

TEST(Identify, WarnsWhenFrictionIsFittedFromARecordThatNeverReverses) {
  Scenario s = study_variant(0);
  s.gravity = false;
  s.stiffness = StiffnessProfile::constant(1.0);
  s.input = Signal{Signal::Type::kConstant, 0.0, 1.0};  // 1 N·m: θ̇ grows, never reverses
  s.sim.duration = 0.5;
  IdentifyRequest q;
  q.record = encoder_record(s, 5);
  q.base = s;
  q.keys = {"plant.J", "friction.T_c"};
  const IdentifyResult r = identify(q);
  bool warned = false;
  for (const std::string& w : r.warnings) warned = warned || w.find("never changes sign") != w.npos;
  EXPECT_TRUE(warned);
}

// fit_velocities: θ̇ and θ̇_pm become residual channels of their own (a record with a velocity
// sensor); a record without them is refused naming the columns.
TEST(Identify, FitVelocitiesAddsTheVelocityChannelsAndNeedsTheirColumns) {
  Scenario truth = study_variant(0);
  truth.plant.J *= 1.3;  // only J: the one key fitted
  truth.sim.duration = 0.3;
  IdentifyRequest q;
  for (const Sample& x : run(truth)) {
    q.record.t_s.push_back(x.t);
    q.record.theta_rad.push_back(x.theta);
    q.record.theta_pm_rad.push_back(x.theta_pm);
    q.record.T_pm_Nm.push_back(x.T_pm);
    q.record.omega_rad_s.push_back(x.omega);
    q.record.omega_pm_rad_s.push_back(x.omega_pm);
  }
  q.record.origin = "record with velocities";
  q.base = study_variant(0);
  q.keys = {"plant.J"};
  q.options.hold = InputHold::kSmooth;
  q.options.fit_velocities = true;
  const IdentifyResult r = identify(q);
  ASSERT_EQ(r.channels.size(), 4u);
  EXPECT_EQ(r.channels[2].channel, "omega");
  EXPECT_EQ(r.channels[3].channel, "omega_pm");
  // The smooth input between 1 kHz rows leaves about 0.5 % in θ̇ (the transmission's ringing).
  for (const ChannelFit& c : r.channels) {
    EXPECT_LT(c.nrmse, 1e-2) << c.channel;
    EXPECT_EQ(c.residual.size(), q.record.size());
  }
  EXPECT_NEAR(param(r, "plant.J").value, truth.plant.J, 0.03 * truth.plant.J);
  q.record.omega_rad_s.clear();
  q.record.omega_pm_rad_s.clear();
  EXPECT_NE(identify_error(q).find("fitting velocities needs the columns omega and omega_pm"),
            std::string::npos);
}

TEST(Identify, ProgressIsReportedAndCanCancel) {
  IdentifyRequest q;
  q.record = small_record();
  q.base = perturbed(study_variant(0));
  q.keys = {"plant.J"};
  q.options.hold = InputHold::kSmooth;
  int calls = 0;
  q.progress = [&calls](const IdentifyProgress& p) {
    EXPECT_GE(p.cost, 0.0);
    ++calls;
    return false;  // cancel after the first report
  };
  const IdentifyResult r = identify(q);
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(calls, 1);
  std::atomic<bool> cancel{true};
  q.progress = {};
  q.cancel = &cancel;
  EXPECT_TRUE(identify(q).cancelled);
}

TEST(Identify, ReportHasValueStdErrorInitialAndNrmse) {
  IdentifyRequest q;
  q.record = small_record();
  q.base = study_variant(0);
  q.keys = {"plant.J"};
  q.options.hold = InputHold::kSmooth;
  const IdentifyResult r = identify(q);
  const nlohmann::json j = identify_report_json(r, q.record);
  EXPECT_EQ(j.at("parameters").at("plant.J").at("initial").get<double>(), q.base.plant.J);
  EXPECT_EQ(j.at("parameters").at("plant.J").at("value").get<double>(), r.parameters[0].value);
  EXPECT_EQ(j.at("parameters").at("plant.J").at("std_error").get<double>(),
            r.parameters[0].std_error);
  EXPECT_EQ(j.at("nrmse").at("theta").get<double>(), r.channels[0].nrmse);
  EXPECT_EQ(j.at("record").at("rows").get<std::size_t>(), q.record.size());
}

// Item 5: the load inertia at which the model's Table 2 response time is the paper's 4.15 ms.
TEST(Identify, Table2InertiaGivesThePapersResponseTime) {
  const Study t2 = load_study(test::study_path("table2_step_response.json"));
  const double target = kPaperTable2[0].response_time_s;
  const InertiaFromResponse f = load_inertia_for_response_time(t2, target, 0.02, 0.5, 2e-5);
  Scenario s = t2.variants.front().scenario;
  s.plant.J = f.J_kgm2;
  RunSummary acc(s);
  run_streamed(s, [&acc](const Sample& x) { acc.add(x); });
  const double measured = acc.result().at("step").at("response_time_s").get<double>();
  EXPECT_NEAR(measured, target, 2e-5);
  EXPECT_EQ(measured, f.response_time_s);
}

// Item 5: the shipped Table 2 study at that inertia (J = 0.0375 kg·m², the default J is not
// changed: docs/model.md) has the paper's response time in all four conditions, and the paper's
// gains stay stable there: every step settles into its 2 % band with a stationary error well
// below the paper's.
TEST(Identify, Table2StudyAtTheMatchedInertiaHasThePapersResponseTimeAndIsStable) {
  const Study t2 = load_study(test::study_path("table2_step_response_table2_J.json"));
  ASSERT_EQ(t2.variants.size(), std::size(kPaperTable2));
  for (std::size_t i = 0; i < t2.variants.size(); ++i) {
    const Scenario& s = t2.variants[i].scenario;
    SCOPED_TRACE(t2.variants[i].label);
    EXPECT_EQ(s.plant.J, 0.0375);
    RunSummary acc(s);
    run_streamed(s, [&acc](const Sample& x) { acc.add(x); });
    const nlohmann::json step = acc.result().at("step");
    EXPECT_NEAR(step.at("response_time_s").get<double>(), kPaperTable2[i].response_time_s,
                s.sim.output_dt);
    EXPECT_LT(std::abs(step.at("stationary_error_pct").get<double>()),
              kPaperTable2[i].stationary_error_pct);
  }
}

}  // namespace
}  // namespace vsa
