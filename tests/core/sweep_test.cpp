// The sweep engine (docs/sweeps.md): point order, Monte Carlo seeding, per-point statuses, rows in
// point order from a pool of threads, and shards that merge into the unsharded output byte for
// byte.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/core/sweep.hpp"
#include "vsa/core/sweep_merge.hpp"
#include "vsa/core/sweep_metrics.hpp"

namespace vsa::sweep {
namespace {

// Figure 7's closed loop, short and coarse (RK4 at 20 µs for 20 ms): a point costs about 1 ms.
Scenario short_fig7() {
  return load_study(test::study_path("fig7_tracking_constant_k.json"),
                    {"sim.dt=2e-5", "sim.duration=0.02", "sim.output_dt=1e-3"})
      .variants.at(0)
      .scenario;
}

Sweep make(const Scenario& base, const std::vector<std::string>& grid,
           const std::vector<std::string>& random = {}, std::size_t samples = 0,
           std::vector<std::string> metrics = {"rms_e1", "max_abs_e1"}) {
  return make_sweep(base, make_spec(grid, random, samples, 7, kDefaultMaxPoints), metrics,
                    {{"file", "test"}});
}

// The whole output of a run_sweep, as `vsa-sim sweep` writes it.
std::string output(const Sweep& sw, const std::optional<Shard>& part, unsigned threads) {
  std::string text = header_text(sw, part);
  run_sweep(sw, part, threads, [&](std::string_view row) { text += row; });
  return text;
}

std::string error_of_spec(const std::vector<std::string>& grid,
                          const std::vector<std::string>& random = {}, std::size_t samples = 0,
                          std::size_t max_points = kDefaultMaxPoints) {
  try {
    make_spec(grid, random, samples, 1, max_points);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, GridIsTheCartesianProductWithTheFirstAxisSlowest) {
  const SweepSpec spec =
      make_spec({"controller.kp1=1000:2000:3", "controller.eta1=0:0.3:2"}, {}, 0, 1, 100);
  ASSERT_EQ(spec.points(), 6u);
  EXPECT_EQ(spec.keys(), (std::vector<std::string>{"controller.kp1", "controller.eta1"}));
  const std::vector<std::vector<double>> expected = {{1000, 0},   {1000, 0.3}, {1500, 0},
                                                     {1500, 0.3}, {2000, 0},   {2000, 0.3}};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(spec.values(i), expected[i]) << "point " << i;
}

TEST(SweepSpec, TheLastGridValueIsExactlyTo) {
  const GridAxis a = parse_grid_axis("plant.J=0.1:0.7:7");
  EXPECT_EQ(a.value(6), 0.7);
  EXPECT_EQ(a.value(0), 0.1);
}

TEST(SweepSpec, RefusesBadSpecsNamingThem) {
  EXPECT_NE(error_of_spec({"controller.kp1=1000:2000"}).find("expected KEY=FROM:TO:N"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1"}).find("expected KEY=FROM:TO:N"), std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1=1:2:0"}).find("'0' must be an integer from 1"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1=1:2:2.5"}).find("must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1=nan:2:3"}).find("'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1=1:inf:3"}).find("'inf' is not finite"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.kp1=1x:2:3"}).find("'1x' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"controller.nope=1:2:3"}).find("unknown key 'controller.nope'"),
            std::string::npos);
  EXPECT_NE(error_of_spec({"friction.enabled=0:1:2"}).find("a sweep varies number and integer"),
            std::string::npos);
  EXPECT_EQ(error_of_spec({"loop.encoder_bits=8:12:3"}), "");  // spacing 2: fine
  EXPECT_NE(error_of_spec({"loop.encoder_bits=8:12:4"}).find("integer key"), std::string::npos);
  EXPECT_NE(error_of_spec({"plant.J=1:2:1"}).find("N = 1 needs FROM = TO"), std::string::npos);
  EXPECT_NE(error_of_spec({"plant.J=1:2:2", "plant.J=1:2:2"}).find("swept twice"),
            std::string::npos);
  EXPECT_NE(error_of_spec({}).find("nothing to sweep"), std::string::npos);
  EXPECT_NE(error_of_spec({}, {"plant.J=normal:1:-1"}, 3).find("SD must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of_spec({}, {"plant.J=uniform:2:1"}, 3).find("HI must be >= LO"),
            std::string::npos);
  EXPECT_NE(error_of_spec({}, {"plant.J=gamma:2:1"}, 3).find("expected KEY=normal"),
            std::string::npos);
  EXPECT_NE(error_of_spec({}, {"plant.J=uniform:1:2"}, 0).find("needs --samples"),
            std::string::npos);
  EXPECT_NE(error_of_spec({}, {"loop.seed=uniform:1:2"}, 3).find("integer key"), std::string::npos);
}

TEST(SweepSpec, RefusesMorePointsThanTheMaximumAndNeverOverflows) {
  EXPECT_EQ(error_of_spec({"plant.J=1:2:10", "plant.C=1:2:10"}, {}, 0, 100), "");
  EXPECT_NE(error_of_spec({"plant.J=1:2:10", "plant.C=1:2:11"}, {}, 0, 100)
                .find("110 points, more than the maximum of 100"),
            std::string::npos);
  // 10^8 cubed does not fit in 64 bits: refused, not wrapped around to a small count.
  EXPECT_NE(
      error_of_spec({"plant.J=1:2:100000000", "plant.C=1:2:100000000", "plant.K_a=1:2:100000000"},
                    {}, 0, static_cast<std::size_t>(-1) - 1)
          .find("too many points"),
      std::string::npos);
}

TEST(SweepSpec, MonteCarloPointIDependsOnlyOnTheSeedAndI) {
  const SweepSpec a =
      make_spec({}, {"plant.J=normal:0.5:0.1", "plant.C=uniform:1:3"}, 10000, 42, 100000);
  const SweepSpec b = a;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < a.points(); ++i) {
    const std::vector<double> v = a.values(i);
    EXPECT_EQ(v, b.values(i));
    ASSERT_GE(v[1], 1.0);
    ASSERT_LT(v[1], 3.0);
    sum += v[0];
    sum2 += v[0] * v[0];
  }
  // The normal draws have the asked mean and SD (bounds of 5 standard errors of the estimates).
  const double n = static_cast<double>(a.points());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.1, 5 * 0.1 / std::sqrt(2 * n));
  // Another seed, other points.
  const SweepSpec c = make_spec({}, {"plant.J=normal:0.5:0.1"}, 10, 43, 100);
  EXPECT_NE(c.values(0)[0], a.values(0)[0]);
}

TEST(Sweep, MonteCarloRowsAreTheSameForAnyThreadCountAndShard) {
  const Sweep sw = make(short_fig7(), {}, {"controller.kp1=normal:1500:100"}, 12);
  const std::string one = output(sw, std::nullopt, 1);
  EXPECT_EQ(output(sw, std::nullopt, 2), one);
  EXPECT_EQ(output(sw, std::nullopt, 5), one);
  // Every row of a shard is the unsharded run's row of that point.
  for (std::size_t k = 1; k <= 3; ++k) {
    const std::string part = output(sw, Shard{k, 3}, 2);
    std::size_t pos = part.find("\npoint,");
    pos = part.find('\n', pos + 1) + 1;
    std::size_t rows = 0;
    for (std::size_t end; (end = part.find('\n', pos)) != std::string::npos; pos = end + 1) {
      const std::string row = part.substr(pos, end + 1 - pos);
      EXPECT_NE(one.find("\n" + row), std::string::npos) << row;
      EXPECT_EQ(std::stoul(row) % 3, k - 1) << row;
      ++rows;
    }
    EXPECT_EQ(rows, 4u);
  }
}

TEST(Sweep, InvalidPointsCarryTheReasonNamingTheKey) {
  const Sweep sw = make(short_fig7(), {"controller.eta1=-1:0.5:4"});
  const PointResult bad = run_point(sw, 0);
  EXPECT_TRUE(bad.status.starts_with("invalid: key 'controller.eta1': must be >= 0")) << bad.status;
  EXPECT_TRUE(bad.metrics.empty());
  EXPECT_EQ(row_text(sw, 0, bad),
            "0,-1,,,\"" + bad.status + "\"\n");  // quoted: the reason has commas
  const PointResult good = run_point(sw, 2);
  EXPECT_EQ(good.status, "ok");
  EXPECT_EQ(good.metrics.size(), 2u);
}

TEST(Sweep, AnIntegerKeyOutOfItsRangeIsRefusedBeforeItIsSet) {
  // 1e12 does not fit in the int the registry's set casts to.
  const Sweep sw = make(short_fig7(), {"loop.delay_periods=0:1000000000000:2"});
  EXPECT_EQ(run_point(sw, 0).status, "ok");
  EXPECT_TRUE(run_point(sw, 1).status.starts_with("invalid: key 'loop.delay_periods'"))
      << run_point(sw, 1).status;
}

TEST(Sweep, DivergedRunsAreMarkedAndHaveNoMetrics) {
  // RK4 at 1 ms is unstable for the motor chain (the CLI's diverging study); at 1 µs it is not.
  Scenario s;
  s.friction.enabled = false;
  s.input = Signal{.type = Signal::Type::kConstant, .amplitude = 1.0};
  s.sim.duration = 0.05;
  s.sim.output_dt = 1e-3;
  const Sweep sw = make(s, {"sim.dt=1e-6:1e-3:2"}, {}, 0, {"theta.max"});
  const PointResult calm = run_point(sw, 0);
  EXPECT_EQ(calm.status, "ok");
  ASSERT_EQ(calm.metrics.size(), 1u);
  const PointResult runaway = run_point(sw, 1);
  EXPECT_EQ(runaway.status, "diverged");
  EXPECT_TRUE(runaway.metrics.empty());
  EXPECT_EQ(row_text(sw, 1, runaway), "1,0.001,,diverged\n");
}

TEST(Sweep, MetricsAreTheRunSummarysValues) {
  const Scenario base = short_fig7();
  const Sweep sw = make(base, {"controller.kp1=1200:1200:1"}, {}, 0,
                        {"rms_e1", "chattering_Nm_per_s", "T_pm.max"});
  Scenario s = base;
  s.controller.kp1 = 1200;
  const nlohmann::json summary = summarize(s, run(s));
  const PointResult r = run_point(sw, 0);
  EXPECT_EQ(r.metrics, (std::vector<std::string>{
                           number_text(summary["tracking"]["rms_e1"].get<double>()),
                           number_text(summary["tracking"]["chattering_Nm_per_s"].get<double>()),
                           number_text(summary["T_pm"]["max"].get<double>())}));
}

TEST(Sweep, UnknownOrUnavailableMetricsAreRefusedListingTheKnownOnes) {
  const SweepSpec spec = make_spec({"plant.J=1:1:1"}, {}, 0, 1, 10);
  try {
    make_sweep(short_fig7(), spec, {"rms_e2"}, {});
    FAIL() << "rms_e2 accepted";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown metric 'rms_e2' (known: rms_e1, max_abs_e1"),
              std::string::npos)
        << e.what();
  }
  Scenario open_loop;
  EXPECT_THROW(make_sweep(open_loop, spec, {"rms_e1"}, {}), SpecError);
  EXPECT_THROW(make_sweep(short_fig7(), spec, {"overshoot_pct"}, {}), SpecError);  // no step
  EXPECT_THROW(make_sweep(short_fig7(), spec, {"rms_e1", "rms_e1"}, {}), SpecError);
}

TEST(Sweep, RowsComeInPointOrderWhateverOrderTwoThreadsFinishIn) {
  // The first point runs 40 times longer than the others: the second thread finishes points 1…
  // before point 0; the rows still come 0, 1, 2, ….
  const Sweep sw = make(short_fig7(), {"sim.duration=0.4:0.01:40"});
  std::vector<std::string> rows;
  run_sweep(sw, std::nullopt, 2, [&](std::string_view row) { rows.emplace_back(row); });
  ASSERT_EQ(rows.size(), 40u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i], row_text(sw, i, run_point(sw, i))) << "row " << i;
  }
}

TEST(Sweep, ASinkThatThrowsStopsTheSweep) {
  const Sweep sw = make(short_fig7(), {"controller.kp1=1000:2000:50"});
  std::size_t seen = 0;
  EXPECT_THROW(run_sweep(sw, std::nullopt, 2,
                         [&](std::string_view) {
                           if (++seen == 3) throw std::runtime_error("disk full");
                         }),
               std::runtime_error);
  EXPECT_EQ(seen, 3u);
}

TEST(SweepShard, ParsesKOfNAndRefusesTheRest) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.k, 2u);
  EXPECT_EQ(s.n, 3u);
  EXPECT_TRUE(s.has(4));
  EXPECT_FALSE(s.has(3));
  EXPECT_EQ(s.count(10), 3u);  // 1, 4, 7
  EXPECT_EQ((Shard{1, 3}.count(10)), 4u);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "3", "1/3x", "-1/3", ""}) {
    EXPECT_THROW(parse_shard(bad), SpecError) << bad;
  }
}

TEST(SweepShard, ThreeMergedShardsAreTheUnshardedOutputByteForByte) {
  const Sweep sw = make(short_fig7(), {"controller.kp1=1000:2000:5", "controller.eta1=-0.5:0.5:3"},
                        {"controller.X=uniform:3:3.9"}, 2);
  const std::string whole = output(sw, std::nullopt, 2);
  std::vector<PartText> parts;
  for (std::size_t k : {3u, 1u, 2u}) {  // any order
    parts.push_back({"part" + std::to_string(k), output(sw, Shard{k, 3}, 1)});
  }
  EXPECT_EQ(merge_parts(parts), whole);
  EXPECT_NE(whole.find("invalid: "), std::string::npos);  // refused points merge too
}

TEST(SweepShard, MergeRefusesPartsThatDoNotMakeOneSweep) {
  const Sweep sw = make(short_fig7(), {"controller.kp1=1000:2000:5"});
  const Sweep other = make(short_fig7(), {"controller.kp1=1000:2000:6"});
  auto part = [](const Sweep& s, std::size_t k) {
    return PartText{"p" + std::to_string(k), output(s, Shard{k, 2}, 1)};
  };
  auto error = [](const std::vector<PartText>& parts) {
    try {
      merge_parts(parts);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({part(sw, 1), part(other, 2)}).find("from another sweep"), std::string::npos);
  EXPECT_NE(error({part(sw, 1)}).find("shard 2/2 is missing"), std::string::npos);
  EXPECT_NE(error({part(sw, 1), part(sw, 1)}).find("given twice"), std::string::npos);
  EXPECT_NE(error({part(sw, 1), {"p3", output(sw, Shard{1, 3}, 1)}}).find("shard of 3 parts"),
            std::string::npos);
  PartText truncated = part(sw, 2);
  truncated.text.pop_back();
  EXPECT_NE(error({part(sw, 1), truncated}).find("truncated"), std::string::npos);
  PartText short_part = part(sw, 2);
  short_part.text.erase(short_part.text.rfind('\n', short_part.text.size() - 2) + 1);
  EXPECT_NE(error({part(sw, 1), short_part}).find("incomplete: 1 of its 2 points"),
            std::string::npos);
  EXPECT_NE(error({part(sw, 1), {"whole", output(sw, std::nullopt, 1)}}).find("no '# shard"),
            std::string::npos);
  EXPECT_NE(error({part(sw, 1), {"csv", "t,theta\n0,0\n"}}).find("not the output of vsa-sim"),
            std::string::npos);
  // A row moved into the wrong part.
  PartText moved = part(sw, 2);
  const std::size_t at = moved.text.find("\n1,");
  moved.text.replace(at, 3, "\n0,");
  EXPECT_NE(error({part(sw, 1), moved}).find("point 0 does not belong in shard 2/2"),
            std::string::npos);
}

}  // namespace
}  // namespace vsa::sweep
