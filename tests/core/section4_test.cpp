// The paper's Section 4 claims, each measured on the shipped studies at the paper's setting.
// Where the model disagrees with the paper, the test asserts what the model does and
// docs/model.md ("Section 4: measured against the paper") explains why, with these numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "test_util.hpp"
#include "vsa/core/metrics.hpp"
#include "vsa/core/paper_table2.hpp"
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

// Sign changes of s1 per second after the transient, counted on the output samples (10 kHz: at
// most 10 000 per second): how often the switching term η1·sgn(s1) actually switches.
double s1_sign_changes_per_s(const StudyRun& r) {
  const double skip = transient_skip_s(r.scenario);
  std::size_t changes = 0;
  const Sample* prev = nullptr;
  for (const Sample& s : r.samples) {
    if (s.t < skip) continue;
    if (prev != nullptr && (prev->s1 > 0.0) != (s.s1 > 0.0)) ++changes;
    prev = &s;
  }
  return static_cast<double>(changes) / (r.samples.back().t - skip);
}

// The time of the largest |e1| after the transient.
double time_of_max_e1(const StudyRun& r) {
  double worst = -1.0, when = 0.0;
  for (const Sample& s : r.samples) {
    if (s.t >= transient_skip_s(r.scenario) && std::abs(s.e1) > worst) {
      worst = std::abs(s.e1);
      when = s.t;
    }
  }
  return when;
}

// The observer halves the RMS error (1.48 against 2.76 µrad) but nearly doubles its peak (5.76
// against 2.98 µrad): the peak comes just after a velocity reversal of θd (every 0.5 s), where the
// observer (its error decays at 1/(XJ) = 13.9 s⁻¹, docs/model.md) still holds the friction of
// the previous direction.
TEST(Section4, TheObserverHalvesTheRmsErrorButNotItsPeak) {
  for (const char* file : {"fig7_tracking_constant_k.json", "fig9_tracking_variable_k.json"}) {
    const Runs& r = runs_of(file);
    const TrackingMetrics dob = tracking(r.at(kDob)), smc = tracking(r.at(kSmc));
    EXPECT_LT(dob.rms_e1, 0.7 * smc.rms_e1) << file;
    EXPECT_LT(dob.rms_e1, 0.7 * tracking(r.at(kSmcRobust)).rms_e1) << file;
    EXPECT_GT(dob.max_abs_e1, 1.5 * smc.max_abs_e1) << file;
    const double since_reversal = std::fmod(time_of_max_e1(r.at(kDob)), 0.5);
    EXPECT_LT(since_reversal, 0.02) << file << ": the peak is not just after a reversal";
  }
}

// The paper's claim (both track) as the model measures it, with a margin of 2 over the measured
// peaks (5.76 µrad with the observer, 2.98 and 3.32 µrad without).
TEST(Section4, BothSmcVariantsTrackWithinTwiceTheirMeasuredPeak) {
  const std::map<std::string, double> measured = {
      {kDob, 5.76e-6}, {kSmc, 2.98e-6}, {kSmcRobust, 3.32e-6}};
  for (const char* file : {"fig7_tracking_constant_k.json", "fig9_tracking_variable_k.json"}) {
    for (const auto& [label, run] : runs_of(file)) {
      EXPECT_LT(tracking(run).max_abs_e1, 2.0 * measured.at(label)) << file << " " << label;
    }
  }
}

// How often the switching term switches: plain SMC with η1 = 0.1 < T_c rarely (22 sign changes
// of s1 per second: it slides only near the reversals), the observer-based law often (≈ 3 900/s:
// sliding part of the time, as its RMS observer error 0.155 N·m exceeds η1), the robust SMC with
// η1 = 0.5 most (≈ 5 500/s).
TEST(Section4, TheSwitchingTermSwitchesMostInTheRobustSmcAndRarelyInPlainSmc) {
  const Runs& r = runs_of("fig7_tracking_constant_k.json");
  const double dob = s1_sign_changes_per_s(r.at(kDob)), smc = s1_sign_changes_per_s(r.at(kSmc)),
               robust = s1_sign_changes_per_s(r.at(kSmcRobust));
  EXPECT_LT(smc, 100.0);
  EXPECT_GT(dob, 20.0 * smc);
  EXPECT_LT(dob, 0.6 * 10000.0);  // not every sample: it slides only part of the time
  EXPECT_GT(robust, 1.2 * dob);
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

// The paper's claim is an error below 5 %; the model's error is 7000× smaller, so the test bounds
// it by three times what the model measures (0.0007 % in theory, 0.0057 % on the rig-like loop,
// 0.0085 % with the velocity estimated from the encoder).
TEST(Section4, ExperimentErrorStaysWithinThriceTheMeasured) {
  const std::map<std::string, double> measured_pct = {
      {"theory", 0.0007},
      {"rig-like (10 kHz, 17-bit encoder, noise)", 0.0057},
      {"rig-like, estimated velocity (10 kHz, 17-bit encoder, f_c = 500 Hz)", 0.0085}};
  for (const auto& [label, run] : runs_of("fig12_experiment.json")) {
    EXPECT_LT(tracking(run).max_rel_e1_pct, 3.0 * measured_pct.at(label)) << label;
  }
  // The rig-like loop (sampled, quantised, noisy) fluctuates more than the theory, as in Figure 12.
  const Runs& r = runs_of("fig12_experiment.json");
  EXPECT_GT(tracking(r.at("rig-like (10 kHz, 17-bit encoder, noise)")).rms_e1,
            3.0 * tracking(r.at("theory")).rms_e1);
}

// Eq. 29 is realised with θ̇_pmv ≈ ė2, θ̈_pmv ≈ ë2 (docs/model.md), which neglects the twist's
// derivatives: the twist θ_pm − θ reaches 5.7 mrad at K = 100 and 8.4 mrad at variable K, and the
// whole motor feedforward T_pm − T_a* is 0.14 % of the peak T_pm (0.09 % at variable K).
TEST(Section4, TheTwistAndTheMotorFeedforwardOfEq29AreSmall) {
  const std::map<std::string, std::pair<double, double>> twist_mrad = {
      {"fig7_tracking_constant_k.json", {5.0, 6.5}}, {"fig9_tracking_variable_k.json", {7.5, 9.5}}};
  for (const auto& [file, band] : twist_mrad) {
    const StudyRun& r = runs_of(file).at(kDob);
    double twist = 0.0, feedforward = 0.0, peak = 0.0;
    for (const Sample& s : r.samples) {
      twist = std::max(twist, std::abs(s.theta_pm - s.theta));
      feedforward = std::max(feedforward, std::abs(s.T_pm - s.T_a_star));
      peak = std::max(peak, std::abs(s.T_pm));
    }
    EXPECT_GT(twist * 1e3, band.first) << file;
    EXPECT_LT(twist * 1e3, band.second) << file;
    EXPECT_LT(feedforward / peak, 0.002) << file;
    EXPECT_GT(feedforward / peak, 0.0005) << file;  // present: the feedforward is computed
  }
}

// The 2 % response time of the ideal loop in closed form: s1 = ė1 + kp1·e1 decays at a = (kp2 +
// C)/J (Eq. 24 cancels the rest), and e1 follows at kp1, from s1(0) = kp1·e1(0), ė1(0) = 0:
// e1/e1(0) = (a·e^(−kp1·t) − kp1·e^(−a·t)) / (a − kp1).
double two_stage_response_time(const Scenario& s) {
  const double a = (s.controller.kp2 + s.plant.C) / s.plant.J, k = s.controller.kp1;
  const auto e = [&](double t) { return (a * std::exp(-k * t) - k * std::exp(-a * t)) / (a - k); };
  double lo = 0.0, hi = 0.1;
  for (int i = 0; i < 60; ++i) (e(0.5 * (lo + hi)) > 0.02 ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

// The model against the stored Table 2: the response time is the two first-order stages'
// (3.14 ms, the model measures 3.15 ms on its 10 µs samples), 1.00 ms shorter than the paper's
// 4.15 ms in every row, which is one period of a 1 kHz loop: the paper does not say how it timed
// the step, and a step seen one 1 ms sample late would explain it exactly (docs/model.md). The
// ideal loop's stationary errors are far below the paper's.
TEST(Section4, Table2AgainstThePaper) {
  const Runs& r = runs_of("table2_step_response.json");
  for (const PaperStepRow& paper : kPaperTable2) {
    const StudyRun& run = r.at(paper.condition);
    const auto step = summarize(run.scenario, run.samples).at("step");
    const double model_s = step.at("response_time_s").get<double>();
    std::printf(
        "%-32s response %.5f s (paper %.5f, two-stage %.5f), stationary %.4f %% (paper "
        "%.3f %%)\n",
        paper.condition, model_s, paper.response_time_s, two_stage_response_time(run.scenario),
        step.at("stationary_error_pct").get<double>(), paper.stationary_error_pct);
    EXPECT_NEAR(model_s, two_stage_response_time(run.scenario), 2e-5) << paper.condition;
    EXPECT_NEAR(paper.response_time_s - model_s, 1.0e-3, 5e-5) << paper.condition;
    EXPECT_LT(step.at("stationary_error_pct").get<double>(), 0.1 * paper.stationary_error_pct)
        << paper.condition;
  }
}

// Table 2's variable-stiffness rows step when K = 100 + 50 cos πt is at its peak (150 N·m/rad).
// The step at the other phases of K — falling through 100, at the trough 50, rising through 100 —
// gives the same response: the model-based law cancels T_vs with the exact K (within one 10 µs
// sample of response time, stationary error < 0.002 %), for both laws.
TEST(Section4, TheStepResponseIsTheSameAtEveryPhaseOfTheStiffness) {
  const Runs& r = runs_of("table2_step_response.json");
  for (const char* label : {"variable stiffness, LMIDOB+SMC", "variable stiffness, SMC"}) {
    const Scenario base = r.at(label).scenario;
    const double t_step = base.reference.t0;
    const double at_step = base.stiffness.stiffness(t_step, 0.0, 0.0);
    EXPECT_NEAR(at_step, 150.0, 0.1) << label;
    const double reference_time =
        summarize(base, r.at(label).samples).at("step").at("response_time_s").get<double>();
    constexpr double kPi = 3.141592653589793;
    struct Phase {
      const char* name;
      double phase_at_step;  // of 100 + 50 sin(·) at the step
      double K;              // N·m/rad at the step
    };
    for (const Phase& p : {Phase{"falling", kPi, 100.0}, Phase{"trough", 1.5 * kPi, 50.0},
                           Phase{"rising", 0.0, 100.0}}) {
      Scenario s = base;
      StiffnessSettings k = s.stiffness.settings();
      k.phase_rad = p.phase_at_step - kPi * t_step;
      s.stiffness = StiffnessProfile::from_settings(k);
      EXPECT_NEAR(s.stiffness.stiffness(t_step, 0.0, 0.0), p.K, 1e-6) << label << " " << p.name;
      const auto step = summarize(s, run(s)).at("step");
      EXPECT_NEAR(step.at("response_time_s").get<double>(), reference_time, 1e-5)
          << label << " " << p.name;
      EXPECT_LT(step.at("stationary_error_pct").get<double>(), 0.002) << label << " " << p.name;
    }
  }
}

}  // namespace
}  // namespace vsa
