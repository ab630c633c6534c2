#include <gtest/gtest.h>

#include "vsa/core/simulation.hpp"

TEST(Smoke, DefaultScenarioRuns) {
  vsa::Scenario s;
  s.sim.duration = 0.01;
  const auto samples = vsa::run(s);
  EXPECT_EQ(samples.size(), 11u);
}
