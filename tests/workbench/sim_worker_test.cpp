// The live run's thread: streaming, pause and step, live tuning, generations, errors.
#include "vsa/workbench/sim_worker.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "support.hpp"
#include "vsa/core/mailbox.hpp"

namespace vsa::workbench {
namespace {

ValidatedScenario checked(const Scenario& s) {
  return ValidatedScenario::check(s, "test");
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

std::vector<Sample> drain_until_finished(SimWorker& w, int timeout_ms = 10000) {
  std::vector<Sample> out;
  test::wait_until(
      [&] {
        w.drain([&](const Sample& s) { out.push_back(s); });
        return w.finished();
      },
      timeout_ms);
  w.drain([&](const Sample& s) { out.push_back(s); });
  return out;
}

TEST(Mailbox, KeepsOnlyTheLatestValue) {
  Mailbox<int> box;
  EXPECT_FALSE(box.take().has_value());
  box.post(1);
  box.post(2);
  EXPECT_EQ(box.take(), 2);
  EXPECT_FALSE(box.take().has_value());
}

TEST(SimWorker, StreamsEverySampleInOrderAndFinishes) {
  SimWorker w;
  w.set_speed(0.0);
  w.load(checked(test::short_closed_loop(0.1)));
  w.run();
  const std::vector<Sample> samples = drain_until_finished(w);
  ASSERT_TRUE(w.finished());
  ASSERT_EQ(samples.size(), 101u);  // t = 0 … 0.1 every 1 ms
  for (std::size_t i = 1; i < samples.size(); ++i) EXPECT_GT(samples[i].t, samples[i - 1].t);
  EXPECT_NEAR(samples.back().t, 0.1, 1e-9);
  EXPECT_FALSE(w.running());
}

TEST(SimWorker, PausedRunDoesNotAdvanceAndStepGivesOneSample) {
  SimWorker w;
  w.load(checked(test::short_closed_loop()));
  std::vector<Sample> got;
  test::wait_until([&] {
    w.drain([&](const Sample& s) { got.push_back(s); });
    return !got.empty();
  });
  ASSERT_EQ(got.size(), 1u);  // the t = 0 sample of the loaded run
  sleep_ms(50);
  w.drain([&](const Sample& s) { got.push_back(s); });
  EXPECT_EQ(got.size(), 1u);
  w.step();
  test::wait_until([&] {
    w.drain([&](const Sample& s) { got.push_back(s); });
    return got.size() >= 2;
  });
  sleep_ms(30);
  w.drain([&](const Sample& s) { got.push_back(s); });
  EXPECT_EQ(got.size(), 2u);
}

// A step asked for right after a load is the new run's, however the worker's thread is placed
// against the calls: it must neither be lost (the worker cleared the requests it had not seen
// while idle) nor taken by the run the load replaced (then dropped as an old generation's). 300
// tries, each a load, a wait of 0–300 µs (the worker builds that run meanwhile, or is idle
// again), a second load and at once a step: each gives the t = 0 sample and the one after it.
TEST(SimWorker, AStepRightAfterALoadIsNeverLostOrTakenByThePreviousRun) {
  SimWorker w;
  const ValidatedScenario s = checked(test::short_closed_loop());
  for (int attempt = 0; attempt < 300; ++attempt) {
    w.load(s);
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(attempt);
    while (std::chrono::steady_clock::now() < until) {
    }
    w.load(s);
    w.step();
    std::vector<Sample> got;
    ASSERT_TRUE(test::wait_until(
        [&] {
          w.drain([&](const Sample& x) { got.push_back(x); });
          return got.size() >= 2;
        },
        5000))
        << "attempt " << attempt << ": " << got.size() << " samples";
    EXPECT_EQ(got[0].t, 0.0) << "attempt " << attempt;
    EXPECT_NEAR(got[1].t, 1e-3, 1e-12) << "attempt " << attempt;
  }
}

TEST(SimWorker, TuneReachesTheRunningSimulation) {
  SimWorker w;
  w.set_speed(0.5);  // slow enough that the change lands mid-run
  Scenario s = test::short_closed_loop(1.0);
  w.load(checked(s));
  w.run();
  std::vector<Sample> got;
  test::wait_until([&] {
    w.drain([&](const Sample& x) { got.push_back(x); });
    return got.size() > 20;
  });
  s.stiffness = StiffnessProfile::constant(60.0);
  w.tune(checked(s));
  test::wait_until([&] {
    w.drain([&](const Sample& x) { got.push_back(x); });
    return !got.empty() && got.back().K == 60.0;
  });
  ASSERT_EQ(got.front().K, 100.0);
  EXPECT_EQ(got.back().K, 60.0);
  EXPECT_LT(got.back().t, 1.0);  // changed while running, not at a restart
}

TEST(SimWorker, LoadDropsTheSamplesOfTheEarlierRun) {
  SimWorker w;
  w.set_speed(0.0);
  w.load(checked(test::short_closed_loop(0.5)));
  w.run();
  sleep_ms(30);
  Scenario other = test::short_closed_loop(0.05);
  other.stiffness = StiffnessProfile::constant(42.0);
  w.load(checked(other));
  w.run();
  const std::vector<Sample> samples = drain_until_finished(w);
  ASSERT_FALSE(samples.empty());
  EXPECT_EQ(samples.front().t, 0.0);
  for (const Sample& x : samples) EXPECT_EQ(x.K, 42.0);
  EXPECT_EQ(samples.size(), 51u);
}

TEST(SimWorker, DivergenceGivesAMessageAndStopsTheRun) {
  SimWorker w;
  w.set_speed(0.0);
  Scenario s = test::short_closed_loop();
  // h = 1 ms is far too coarse for the stiff transmission (K_a/J_pm): the run diverges at once.
  s.sim.dt = 1e-3;
  w.load(checked(s));
  w.run();
  std::optional<std::string> error;
  test::wait_until([&] { return (error = w.take_error()).has_value(); });
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("diverged"), std::string::npos) << *error;
  EXPECT_TRUE(test::wait_until([&] { return !w.running(); }));
}

TEST(SimWorker, AnInvalidScenarioCannotReachTheThread) {
  // The worker takes only checked scenarios: the check refuses, naming the key.
  Scenario s = test::short_closed_loop();
  s.plant.J = -1.0;
  try {
    (void)checked(s);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.J"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsa::workbench
