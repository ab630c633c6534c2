// The model's live samples as the window takes them: each drain returns exactly the new samples,
// the history is never moved while the run grows (no copy of it on the GUI thread), and the live
// metrics are those of the whole run.
#include <gtest/gtest.h>

#include <vector>

#include "support.hpp"
#include "vsa/core/report.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::workbench {
namespace {

TEST(LiveSamples, DrainsReturnTheNewSamplesAndTheHistoryNeverMoves) {
  test::Inbox inbox;
  test::Recorder seen;
  Workbench wb(&seen, inbox.post());
  wb.open_default();
  // 0.5 s at the default 1e-4 s output step: 5 001 samples, more than one chunk.
  ASSERT_TRUE(wb.apply_edit({"duration", [](Scenario& s) { s.sim.duration = 0.5; }, true}).applied);
  wb.set_speed(0.0);
  wb.run_pause();
  std::vector<Sample> drained;
  const Sample* first = nullptr;
  bool moved = false;
  ASSERT_TRUE(test::wait_until([&] { return seen.finished == 1; }, 20000, &inbox,
                               [&] {
                                 for (const Sample& s : wb.drain()) drained.push_back(s);
                                 if (first == nullptr && !wb.live_samples().empty())
                                   first = &wb.live_samples().front();
                                 if (first != nullptr && &wb.live_samples().front() != first)
                                   moved = true;
                               }));
  for (const Sample& s : wb.drain()) drained.push_back(s);
  ASSERT_GT(wb.live_samples().size(), SampleLog::kChunkSamples);
  EXPECT_FALSE(moved);
  ASSERT_EQ(drained.size(), wb.live_samples().size());
  for (std::size_t i = 0; i < drained.size(); ++i) {
    ASSERT_EQ(drained[i].t, wb.live_samples()[i].t) << i;
    ASSERT_EQ(drained[i].theta, wb.live_samples()[i].theta) << i;
  }
  const auto metrics = wb.metrics();
  ASSERT_FALSE(metrics.empty());
  EXPECT_EQ(metrics.back().label, "live");
  EXPECT_EQ(metrics.back().summary, summarize(wb.scenario(), drained));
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
