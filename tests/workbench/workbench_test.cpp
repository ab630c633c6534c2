// The workbench model driven as the window drives it: edits, studies, the live run, sessions.
#include "vsa/workbench/workbench.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../scratch.hpp"
#include "support.hpp"
#include "vsa/workbench/session.hpp"

namespace vsa::workbench {
namespace {

using test::Inbox;
using test::Recorder;

Edit duration_edit(double duration_s) {
  return {"duration", [duration_s](Scenario& s) { s.sim.duration = duration_s; }, true};
}

// Opens `file` shortened to `duration_s` and waits for the study's first complete results.
void open_short(Workbench& wb, Inbox& inbox, Recorder& seen, const char* file, double duration_s) {
  ASSERT_TRUE(wb.open_study(test::study_file(file))) << seen.last();
  ASSERT_TRUE(wb.apply_edit(duration_edit(duration_s)).applied) << seen.last();
  const auto& doc = wb.document();
  ASSERT_TRUE(test::wait_until(
      [&] {
        return doc.results().size() == doc.study().variants.size() &&
               std::all_of(doc.results().begin(), doc.results().end(), [&](const RunResult& r) {
                 return r.error.empty() && !r.samples.empty() &&
                        std::abs(r.samples.back().t - duration_s) < 1e-9;
               });
      },
      20000, &inbox));
}

TEST(Workbench, ABadValueChangesNothingAndSaysWhy) {
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_TRUE(wb.open_study(test::study_file("fig7_tracking_constant_k.json")));
  const nlohmann::json live = vsa::to_json(wb.scenario());
  std::vector<nlohmann::json> variants;
  for (const Variant& v : wb.document().study().variants)
    variants.push_back(vsa::to_json(v.scenario));
  const int restarts = seen.restarts;

  const EditResult r = wb.apply_edit({"X = 100", [](Scenario& s) { s.controller.X = 100.0; }});
  EXPECT_FALSE(r.applied);
  EXPECT_NE(r.why.find("controller.X"), std::string::npos) << r.why;  // names the key
  EXPECT_EQ(seen.last().rfind("Not applied (X = 100): ", 0), 0u) << seen.last();
  EXPECT_EQ(vsa::to_json(wb.scenario()), live);
  for (std::size_t i = 0; i < variants.size(); ++i)
    EXPECT_EQ(vsa::to_json(wb.document().study().variants[i].scenario), variants[i]);
  EXPECT_EQ(seen.restarts, restarts);  // the live run was left alone
  EXPECT_EQ(seen.edits, 0);

  EXPECT_FALSE(wb.apply_edit({"J", [](Scenario& s) { s.plant.J = -1.0; }}).applied);
  EXPECT_NE(seen.last().find("plant.J"), std::string::npos) << seen.last();
}

TEST(Workbench, AnEditReachesTheLiveScenarioAndEveryVariantKeepingTheirDifferences) {
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_TRUE(wb.open_study(test::study_file("fig2_friction_constant_k.json")));
  const auto& variants = wb.document().study().variants;
  ASSERT_EQ(variants.size(), 2u);
  ASSERT_NE(variants[0].scenario.friction.enabled, variants[1].scenario.friction.enabled);
  ASSERT_TRUE(wb.apply_edit({"K0 = 30",
                             [](Scenario& s) { s.stiffness = StiffnessProfile::constant(30.0); }})
                  .applied);
  EXPECT_EQ(wb.scenario().stiffness.K0(), 30.0);
  for (const Variant& v : variants) EXPECT_EQ(v.scenario.stiffness.K0(), 30.0) << v.label;
  EXPECT_NE(variants[0].scenario.friction.enabled, variants[1].scenario.friction.enabled);
  EXPECT_EQ(seen.edits, 1);
  EXPECT_EQ(seen.last(), "K0 = 30");
}

TEST(Workbench, AnEditIsValidatedOnceOnTheWayToTheRunningSimulation) {
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_NO_FATAL_FAILURE(open_short(wb, inbox, seen, "fig2_friction_constant_k.json", 0.01));
  const std::size_t variants = wb.document().study().variants.size();
  for (const bool restart : {false, true}) {
    SCOPED_TRACE(restart ? "restart edit" : "live tuning");
    const int results = seen.results;
    const double K = restart ? 70.0 : 80.0;
    const std::uint64_t before = ValidatedScenario::checks_made();
    ASSERT_TRUE(
        wb.apply_edit(
              {"K0", [K](Scenario& s) { s.stiffness = StiffnessProfile::constant(K); }, restart})
            .applied);
    // The simulation thread runs with it (a step shows the new K) …
    wb.step();
    ASSERT_TRUE(test::wait_until(
        [&] { return !wb.live_samples().empty() && wb.live_samples().back().K == K; }, 10000,
        &inbox, [&] { wb.drain(); }));
    ASSERT_TRUE(test::wait_until([&] { return seen.results > results; }, 20000, &inbox));
    // … checked once on the way (apply_edit; not again in the worker's tune or load), and each
    // variant once by its own study run.
    EXPECT_EQ(ValidatedScenario::checks_made() - before, 1 + variants);
  }
}

TEST(ValidatedScenario, ATunedScenarioIsCheckedAgainOnlyWhenItsRunSettingsDiffer) {
  const Scenario s = test::short_closed_loop();
  Simulation sim(ValidatedScenario::check(s, "test"));
  Scenario tuned = s;
  tuned.stiffness = StiffnessProfile::constant(60.0);
  const ValidatedScenario same = ValidatedScenario::check(tuned, "test");
  tuned.sim.dt = 2e-6;  // ignored by update_scenario: the run keeps its step
  const ValidatedScenario other = ValidatedScenario::check(tuned, "test");
  const std::uint64_t before = ValidatedScenario::checks_made();
  sim.update_scenario(same);
  EXPECT_EQ(ValidatedScenario::checks_made(), before);
  // The run's step with the new values is a combination nobody checked yet.
  sim.update_scenario(other);
  EXPECT_EQ(ValidatedScenario::checks_made(), before + 1);
  EXPECT_EQ(sim.scenario().sim.dt, 1e-6);
  EXPECT_EQ(sim.advance().K, 60.0);
}

TEST(Workbench, TheStudyReRunsAfterAnEditAndThePreviousResultIsTheGhost) {
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_NO_FATAL_FAILURE(open_short(wb, inbox, seen, "fig2_friction_constant_k.json", 0.02));
  const double theta_before = wb.document().results().front().samples.back().theta;
  const int results = seen.results;
  ASSERT_TRUE(
      wb.apply_edit({"K0", [](Scenario& s) { s.stiffness = StiffnessProfile::constant(30.0); }})
          .applied);
  ASSERT_TRUE(test::wait_until([&] { return seen.results > results; }, 20000, &inbox));
  const auto& doc = wb.document();
  ASSERT_EQ(doc.ghost().size(), 2u);
  EXPECT_EQ(doc.ghost().front().samples.back().theta, theta_before);
  EXPECT_NE(doc.results().front().samples.back().theta, theta_before);
  EXPECT_EQ(doc.results().front().samples.back().K, 30.0);
  EXPECT_TRUE(doc.results().front().summary.contains("theta"));  // summarised on the study thread
}

TEST(StudyRun, ANewRequestCancelsTheOneInFlightAndOnlyTheNewestIsDelivered) {
  std::atomic<int> done{0};
  StudyRun runs([&] { ++done; }, 1);
  Scenario slow = test::short_closed_loop(2.0);  // seconds of work: still running when replaced
  slow.name = "slow";
  runs.start({{"slow", slow}});
  runs.start({{"quick", test::short_closed_loop(0.01)}});
  ASSERT_TRUE(test::wait_until([&] { return done.load() > 0; }, 20000));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(done.load(), 1);
  auto results = runs.take();
  ASSERT_TRUE(results.has_value());
  ASSERT_EQ(results->size(), 1u);
  EXPECT_EQ(results->front().label, "quick");
  EXPECT_TRUE(results->front().error.empty()) << results->front().error;
  EXPECT_FALSE(runs.take().has_value());  // once
}

TEST(Workbench, TheLiveRunStreamsFinishesAndRunsAgainFromTheStart) {
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  ASSERT_TRUE(wb.apply_edit(duration_edit(0.02)).applied);
  EXPECT_EQ(wb.run_state(), RunState::kReady);
  EXPECT_FALSE(wb.pin_reference());  // nothing to pin yet
  // Started at 1/100 of real time so that it is still running when looked at (unthrottled, a
  // 0.02 s run can finish before run_pause() returns), then let run as fast as it can.
  wb.set_speed(0.01);
  wb.run_pause();
  EXPECT_EQ(wb.run_state(), RunState::kRunning);
  wb.set_speed(0.0);
  ASSERT_TRUE(
      test::wait_until([&] { return seen.finished == 1; }, 10000, &inbox, [&] { wb.drain(); }));
  test::wait_until([&] { return wb.live_samples().back().t >= 0.02 - 1e-12; }, 5000, &inbox,
                   [&] { wb.drain(); });
  const std::size_t n = wb.live_samples().size();
  EXPECT_EQ(n, std::llround(0.02 / wb.scenario().sim.output_dt) + 1u);  // t = 0 … 0.02
  EXPECT_EQ(wb.run_state(), RunState::kReady);
  const auto metrics = wb.metrics();
  ASSERT_FALSE(metrics.empty());
  EXPECT_EQ(metrics.back().label, "live");
  EXPECT_TRUE(wb.pin_reference());
  EXPECT_EQ(wb.document().reference()->samples.size(), n);
  // Slowed again, so that the second run too is still running when looked at.
  wb.set_speed(0.01);
  wb.run_pause();  // finished: back to t = 0, the reference stays
  EXPECT_LE(wb.live_samples().size(), 1u);
  EXPECT_TRUE(wb.document().reference().has_value());
  EXPECT_EQ(wb.run_state(), RunState::kRunning);
}

TEST(Session, WrittenAndReadBackIsEqual) {
  const auto path = vsa::test::unique_temp("vsa_workbench_test", ".vsa.json");
  Inbox inbox;
  nlohmann::json saved;
  {
    Recorder seen;
    Workbench wb(&seen, inbox.post());
    ASSERT_TRUE(wb.open_study(test::study_file("fig2_friction_constant_k.json")));
    wb.select_variant(1);
    ASSERT_TRUE(wb.apply_edit({"J = 0.07", [](Scenario& s) { s.plant.J = 0.07; }}).applied);
    wb.set_speed(0.1);
    wb.set_tab(2);
    ASSERT_TRUE(wb.save_session(path)) << seen.last();
    saved = vsa::to_json(wb.scenario());
  }
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  ASSERT_TRUE(wb.open_session(path)) << seen.last();
  EXPECT_EQ(vsa::to_json(wb.scenario()), saved);
  EXPECT_EQ(wb.scenario().plant.J, 0.07);
  EXPECT_EQ(wb.document().variant(), 1);
  EXPECT_EQ(wb.document().path(), test::study_file("fig2_friction_constant_k.json").string());
  EXPECT_DOUBLE_EQ(wb.worker().speed(), 0.1);
  EXPECT_EQ(wb.tab(), 2);
  EXPECT_EQ(wb.session_path(), path.string());
  // And the file itself reads back to the same session.
  const Session s = load_session(path);
  EXPECT_EQ(to_json(s), to_json(load_session(path)));
  EXPECT_EQ(vsa::to_json(s.scenario), saved);
  std::filesystem::remove(path);
}

TEST(Session, ABadFileChangesNothingAndSaysWhy) {
  const auto path = vsa::test::unique_temp("vsa_workbench_bad", ".vsa.json");
  Inbox inbox;
  Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  Session bad;
  bad.scenario = wb.scenario();
  nlohmann::json j = to_json(bad);
  j["scenario"]["plant"]["J"] = -1.0;
  std::ofstream(path) << j.dump();
  const nlohmann::json before = vsa::to_json(wb.scenario());
  const std::string study = wb.document().path();
  EXPECT_FALSE(wb.open_session(path));
  EXPECT_EQ(seen.last().rfind("Session not opened: ", 0), 0u) << seen.last();
  EXPECT_NE(seen.last().find("plant.J"), std::string::npos) << seen.last();
  EXPECT_EQ(vsa::to_json(wb.scenario()), before);
  EXPECT_EQ(wb.document().path(), study);
  std::filesystem::remove(path);
}

TEST(Lessons, AtLeastFourShipAndEachNamesAShippedStudyAndVariant) {
  const std::vector<Lesson> lessons = load_lessons(resource_dir() / "lessons");
  ASSERT_GE(lessons.size(), 4u);
  for (const Lesson& l : lessons) {
    SCOPED_TRACE(l.file);
    EXPECT_FALSE(l.title.empty());
    EXPECT_FALSE(l.predict.empty());
    EXPECT_FALSE(l.explain.empty());
    Inbox inbox;
    Workbench wb(nullptr, inbox.post());
    ASSERT_TRUE(wb.start_lesson(l));
    EXPECT_EQ(wb.document().variant(), l.variant);
    EXPECT_TRUE(wb.worker().running());
  }
}

TEST(Lessons, AMissingKeyIsNamed) {
  const auto path = vsa::test::unique_temp("vsa_workbench_lesson", ".json");
  std::ofstream(path) << R"({"title": "t", "study": "fig2_friction_constant_k.json"})";
  try {
    load_lesson(path);
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("intro"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vsa::workbench
