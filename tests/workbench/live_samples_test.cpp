// The model's live samples as the window takes them: each drain returns exactly the new samples,
// the store holds them in order, a run past the store's memory part goes to its file (the
// process does not hold it), and the live metrics are those of the whole run.
#include <gtest/gtest.h>

#include <vector>

#include "support.hpp"
#include "vsa/core/report.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::workbench {
namespace {

// Runs the live scenario to its end at full speed and returns every sample the drains gave.
std::vector<Sample> run_to_the_end(Workbench& wb, test::Inbox& inbox, test::Recorder& seen) {
  wb.set_speed(0.0);
  wb.run_pause();
  std::vector<Sample> drained;
  EXPECT_TRUE(test::wait_until([&] { return seen.finished == 1; }, 60000, &inbox,
                               [&] {
                                 for (const Sample& s : wb.drain()) drained.push_back(s);
                               }));
  for (const Sample& s : wb.drain()) drained.push_back(s);
  return drained;
}

void expect_same(const std::vector<Sample>& drained, const TraceStore& stored) {
  ASSERT_EQ(drained.size(), stored.size());
  const std::vector<Sample> back = stored.read(0, stored.size());
  ASSERT_EQ(back.size(), drained.size());
  for (std::size_t i = 0; i < drained.size(); ++i) {
    ASSERT_EQ(drained[i].t, back[i].t) << i;
    ASSERT_EQ(drained[i].theta, back[i].theta) << i;
    ASSERT_EQ(drained[i].T_pm, back[i].T_pm) << i;
  }
}

TEST(LiveSamples, DrainsReturnTheNewSamplesAndTheStoreHoldsThemInOrder) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  // 0.5 s at the default 1e-4 s output step: 5 001 samples.
  ASSERT_TRUE(wb.apply_edit({"duration", [](Scenario& s) { s.sim.duration = 0.5; }, true}).applied);
  const std::vector<Sample> drained = run_to_the_end(wb, inbox, seen);
  EXPECT_EQ(drained.size(), 5001u);
  EXPECT_FALSE(wb.live_samples().spilled());
  ASSERT_NO_FATAL_FAILURE(expect_same(drained, wb.live_samples()));
  const auto metrics = wb.metrics();
  ASSERT_FALSE(metrics.empty());
  EXPECT_EQ(metrics.back().label, "live");
  EXPECT_EQ(metrics.back().summary, summarize(wb.scenario(), drained));
}

TEST(LiveSamples, ARunRecordedAtEveryStepGoesToTheFileNotToTheProcess) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  // 0.2 s at every other step (2 µs): 100 001 samples, past the 65 536 the store keeps in memory.
  ASSERT_TRUE(wb.apply_edit({"duration",
                             [](Scenario& s) {
                               s.sim.duration = 0.2;
                               s.sim.output_dt = 2e-6;
                             },
                             true})
                  .applied);
  const std::vector<Sample> drained = run_to_the_end(wb, inbox, seen);
  ASSERT_EQ(drained.size(), 100001u);
  EXPECT_TRUE(wb.live_samples().spilled());
  EXPECT_TRUE(wb.live_samples().raw_available()) << wb.live_samples().error();
  // In memory: the envelopes and a write buffer, not the 14.4 MB of raw samples.
  EXPECT_LT(wb.live_samples().bytes(), drained.size() * sizeof(Sample) / 4);
  ASSERT_NO_FATAL_FAILURE(expect_same(drained, wb.live_samples()));
  EXPECT_EQ(wb.metrics().back().summary, summarize(wb.scenario(), drained));
}

TEST(LiveSamples, ATuningEditSumsTheMetricsAgainWithTheScenarioAsItIsNow) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  ASSERT_TRUE(wb.apply_edit({"duration", [](Scenario& s) { s.sim.duration = 0.2; }, true}).applied);
  const std::vector<Sample> drained = run_to_the_end(wb, inbox, seen);
  // The scenario's name is read by the summary and renaming does not restart the run.
  ASSERT_TRUE(wb.apply_edit({"name", [](Scenario& s) { s.name = "renamed"; }, false}).applied);
  ASSERT_EQ(wb.live_samples().size(), drained.size());  // the run was kept
  EXPECT_EQ(wb.metrics().back().summary, summarize(wb.scenario(), drained));
  EXPECT_EQ(wb.metrics().back().summary.value("name", ""), "renamed");
}

TEST(LiveSamples, APinnedReferenceDoesNotGrowWithTheRunThatGoesOn) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  ASSERT_TRUE(wb.apply_edit({"duration", [](Scenario& s) { s.sim.duration = 0.2; }, true}).applied);
  wb.step();
  ASSERT_TRUE(test::wait_until([&] { return wb.live_samples().size() >= 2; }, 5000, &inbox,
                               [&] { wb.drain(); }));
  wb.drain();
  ASSERT_TRUE(wb.pin_reference());
  const std::size_t pinned = wb.document().reference()->samples.size();
  EXPECT_EQ(pinned, wb.live_samples().size());
  run_to_the_end(wb, inbox, seen);
  EXPECT_GT(wb.live_samples().size(), pinned);
  EXPECT_EQ(wb.document().reference()->samples.size(), pinned);
}

TEST(LiveSamples, TheStartSampleAloneIsNothingToPin) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  ASSERT_TRUE(test::wait_until([&] { return !wb.live_samples().empty(); }, 5000, &inbox,
                               [&] { wb.drain(); }));
  ASSERT_EQ(wb.live_samples().size(), 1u);  // paused at t = 0
  EXPECT_FALSE(wb.pin_reference());
  EXPECT_NE(seen.last().find("Nothing to pin yet"), std::string::npos) << seen.last();
  EXPECT_FALSE(wb.document().reference().has_value());
}

}  // namespace
}  // namespace vsa::workbench
