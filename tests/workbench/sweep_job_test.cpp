// The Sweep tab's background job (vsa/workbench/sweep_job.hpp): the points of the CLI's engine,
// typed, with progress and Cancel.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "support.hpp"
#include "vsa/core/sweep.hpp"
#include "vsa/workbench/sweep_job.hpp"

namespace vsa::workbench {
namespace {

// Figure 7's DOB-SMC, short and coarse (RK4 at 20 µs for 20 ms): a point costs about 1 ms.
Scenario short_fig7() {
  return load_study(test::study_file("fig7_tracking_constant_k.json"),
                    {"sim.dt=2e-5", "sim.duration=0.02", "sim.output_dt=1e-3"})
      .variants.at(0)
      .scenario;
}

sweep::Sweep make(const std::vector<std::string>& grid) {
  return sweep::make_sweep(short_fig7(), sweep::make_spec(grid, {}, 0, 1, 100000),
                           {"rms_e1", "max_abs_e1"}, {{"file", "test"}});
}

// Waits (on the job's state, not a fixed time) until it has finished.
bool wait_finished(const SweepJob& job) {
  for (int k = 0; k < 60000 && !job.finished(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return job.finished();
}

TEST(SweepJob, AGridGivesEveryPointWithTheClisRowsAndValues) {
  const sweep::Sweep sw = make({"controller.kp1=1000:2000:3", "controller.eta1=0.1:0.3:3"});
  SweepJob job(sw, 2);
  ASSERT_TRUE(wait_finished(job));
  // The CLI's output of the same sweep (run_sweep in point order), byte for byte.
  std::string cli = sweep::header_text(sw, std::nullopt);
  sweep::run_sweep(sw, std::nullopt, 1, [&](std::string_view row) { cli += row; });
  EXPECT_EQ(job.csv_text(), cli);

  std::vector<SweepPoint> points = job.take_finished();
  ASSERT_EQ(points.size(), 9u);
  std::ranges::sort(points, {}, &SweepPoint::index);
  for (std::size_t i = 0; i < 9; ++i) {
    const SweepPoint& p = points[i];
    EXPECT_EQ(p.index, i);
    EXPECT_EQ(p.values, sw.spec.values(i));
    EXPECT_EQ(p.status, PointStatus::kOk);
    const sweep::PointResult direct = sweep::run_point(sw, i);
    EXPECT_EQ(p.result.metrics, direct.metrics);
    ASSERT_EQ(p.metrics.size(), 2u);
    EXPECT_EQ(p.metrics[1], std::stod(direct.metrics[1]));
  }
  // Nested loops, the first key slowest: point 1 is kp1 = 1000, eta1 = 0.2.
  EXPECT_EQ(points[1].values, (std::vector<double>{1000.0, 0.2}));
  EXPECT_TRUE(job.take_finished().empty());  // taken once
  const sweep::Progress p = job.progress();
  EXPECT_EQ(p.done, 9u);
  EXPECT_EQ(p.total, 9u);
  EXPECT_EQ(p.invalid, 0u);
}

TEST(SweepJob, CancelStopsEarlyAndKeepsTheFinishedPoints) {
  SweepJob job(make({"controller.kp1=1000:2000:50", "controller.eta1=0.1:0.3:40"}), 1);
  for (int k = 0; k < 60000 && job.progress().done == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  job.cancel();
  ASSERT_TRUE(wait_finished(job));
  const sweep::Progress p = job.progress();
  EXPECT_TRUE(job.cancelled());
  EXPECT_GE(p.done, 1u);
  EXPECT_LT(p.done, p.total);
  EXPECT_EQ(job.take_finished().size(), p.done);
  // The CSV has the header's two lines and one row per finished point.
  const std::string csv = job.csv_text();
  EXPECT_EQ(static_cast<std::size_t>(std::ranges::count(csv, '\n')), 2 + p.done);
}

TEST(SweepJob, ARefusedPointIsAResultWithItsReason) {
  SweepJob job(make({"controller.eta1=-1:1:3"}), 2);
  ASSERT_TRUE(wait_finished(job));
  std::vector<SweepPoint> points = job.take_finished();
  ASSERT_EQ(points.size(), 3u);
  std::ranges::sort(points, {}, &SweepPoint::index);
  EXPECT_EQ(points[0].status, PointStatus::kInvalid);
  EXPECT_TRUE(points[0].result.status.starts_with("invalid: key 'controller.eta1'"))
      << points[0].result.status;
  EXPECT_TRUE(points[0].metrics.empty());
  EXPECT_EQ(points[1].status, PointStatus::kOk);
  EXPECT_EQ(job.progress().invalid, 1u);
}

}  // namespace
}  // namespace vsa::workbench
