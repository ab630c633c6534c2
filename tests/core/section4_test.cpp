// The paper's Section 4 claims, each measured on the shipped studies at the paper's setting.
// Where the model disagrees with the paper, the test asserts what the model does and
// docs/model.md ("Section 4: measured against the paper") explains why, with these numbers.
#include <gtest/gtest.h>

#include <map>

#include "test_util.hpp"
#include "vsa/core/metrics.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {
namespace {

constexpr const char* kDob = "LMIDOB+SMC";
constexpr const char* kSmc = "SMC";
constexpr const char* kSmcRobust = "SMC, eta1 = 0.5 > T_s";

struct StudyRun {
  Scenario scenario;
  std::vector<Sample> samples;
};
using Runs = std::map<std::string, StudyRun>;

const Runs& runs_of(const std::string& file) {
  static std::map<std::string, Runs> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  Runs r;
  for (const Variant& v : load_study(test::study_path(file)).variants) {
    r[v.label] = StudyRun{v.scenario, run(v.scenario)};
  }
  return cache[file] = std::move(r);
}

TrackingMetrics tracking(const StudyRun& r) {
  return tracking_metrics(r.samples, transient_skip_s(r.scenario));
}

double rms_e1_where(const StudyRun& r, bool stiff) {
  double sum = 0;
  int n = 0;
  for (const Sample& s : r.samples) {
    if (s.t < 0.4 || (s.K > 100.0) != stiff) continue;
    sum += s.e1 * s.e1;
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(Section4, TheObserverReducesTheTrackingError) {
  for (const char* file : {"fig7_tracking_constant_k.json", "fig9_tracking_variable_k.json"}) {
    const Runs& r = runs_of(file);
    EXPECT_LT(tracking(r.at(kDob)).rms_e1, 0.7 * tracking(r.at(kSmc)).rms_e1) << file;
    EXPECT_LT(tracking(r.at(kDob)).rms_e1, 0.7 * tracking(r.at(kSmcRobust)).rms_e1) << file;
  }
}

TEST(Section4, BothSmcVariantsTrackWithBoundedError) {
  for (const char* file : {"fig7_tracking_constant_k.json", "fig9_tracking_variable_k.json"}) {
    for (const auto& [label, run] : runs_of(file)) {
      EXPECT_LT(tracking(run).max_abs_e1, 1e-4) << file << " " << label;  // rad
    }
  }
}

// Paper: the observer "substantially improves the buffeting" of T_pm. The model: only against an
// SMC whose switching gain dominates the disturbance (η1 = 0.5 > T_s). With the paper's η1 = 0.1,
// below the 0.28 N·m Coulomb friction, plain SMC never reaches the sliding surface's switching
// regime, so its torque is smoother than the observer-based law, which does reach it.
TEST(Section4, ObserverTorqueIsCalmerThanRobustSmcButBusierThanPlainSmc) {
  for (const char* file :
       {"fig8_motor_torque_constant_k.json", "fig10_motor_torque_variable_k.json"}) {
    const Runs& r = runs_of(file);
    const double dob = tracking(r.at(kDob)).chattering_Nm_per_s;
    EXPECT_LT(dob, 0.3 * tracking(r.at(kSmcRobust)).chattering_Nm_per_s) << file;
    EXPECT_GT(dob, tracking(r.at(kSmc)).chattering_Nm_per_s) << file << " (model disagrees)";
  }
}

// Paper: a short burst of buffeting at start-up that the observer then removes. The model shows
// no such burst: the torque is no busier in the first 0.2 s than later.
TEST(Section4, NoStartUpBurstOfChatteringInTheModel) {
  const StudyRun& r = runs_of("fig8_motor_torque_constant_k.json").at(kDob);
  std::vector<Sample> early, late;
  for (const Sample& s : r.samples) (s.t < 0.2 ? early : late).push_back(s);
  EXPECT_LT(chattering_index(early, 0.0), chattering_index(late, 2.0));
}

// Paper (Figure 9): e1 is larger at high stiffness. The model-based law compensates T_vs with the
// exact stiffness, so in the model e1 hardly depends on K (within 10 %).
TEST(Section4, ErrorBarelyDependsOnStiffnessWhenTheModelIsExact) {
  const StudyRun& r = runs_of("fig9_tracking_variable_k.json").at(kDob);
  const double stiff = rms_e1_where(r, true), soft = rms_e1_where(r, false);
  EXPECT_NEAR(stiff / soft, 1.0, 0.1);
}

TEST(Section4, Table2StepResponses) {
  const Runs& r = runs_of("table2_step_response.json");
  auto step = [&](const std::string& label) {
    return summarize(r.at(label).scenario, r.at(label).samples).at("step");
  };
  for (const char* condition : {"constant stiffness", "variable stiffness"}) {
    const auto dob = step(std::string(condition) + ", LMIDOB+SMC");
    const auto smc = step(std::string(condition) + ", SMC");
    EXPECT_TRUE(dob.at("settled").get<bool>());
    // Equal response times, as in the paper (ours 3.15 ms against the paper's 4.15 ms).
    EXPECT_NEAR(dob.at("response_time_s").get<double>(), smc.at("response_time_s").get<double>(),
                2e-5);
    EXPECT_LT(dob.at("response_time_s").get<double>(), 0.005);
    // The observer lowers the stationary error, as in the paper.
    EXPECT_LT(dob.at("stationary_error_pct").get<double>(),
              0.2 * smc.at("stationary_error_pct").get<double>());
    // Overshoot: the paper reports 1.55 % / 1.6 %; the model overshoots by less than 0.01 %.
    EXPECT_LT(dob.at("overshoot_pct").get<double>(), 0.01);
    EXPECT_LT(smc.at("overshoot_pct").get<double>(), 0.01);
  }
}

TEST(Section4, ExperimentErrorStaysBelowFivePercent) {
  for (const auto& [label, run] : runs_of("fig12_experiment.json")) {
    EXPECT_LT(tracking(run).max_rel_e1_pct, 5.0) << label;
  }
  // The rig-like loop (sampled, quantised, noisy) fluctuates more than the theory, as in Figure 12.
  const Runs& r = runs_of("fig12_experiment.json");
  EXPECT_GT(tracking(r.at("rig-like (10 kHz, 17-bit encoder, noise)")).rms_e1,
            3.0 * tracking(r.at("theory")).rms_e1);
}

}  // namespace
}  // namespace vsa
