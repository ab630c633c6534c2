// The bench session's envelope against brute force on random data: every bucket holds the min
// and max of exactly the samples it covers after any number of merges, a one-sample spike
// anywhere survives them, and the memory is fixed however long the session runs.
#include "vsa/workbench/session_envelope.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace vsa::workbench {
namespace {

using Bin = SessionEnvelope::Bin;

const std::vector<double Sample::*> kColumns = {&Sample::theta, &Sample::e1, &Sample::T_pm};

// n samples 1 ms apart with independent normal columns (a NaN now and then in T_pm).
std::vector<Sample> random_samples(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> value(0.0, 10.0);
  std::uniform_int_distribution<int> nan(0, 99);
  std::vector<Sample> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i].t = 1e-3 * static_cast<double>(i);
    v[i].theta = value(rng);
    v[i].e1 = value(rng);
    v[i].T_pm = nan(rng) == 0 ? std::numeric_limits<double>::quiet_NaN() : value(rng);
  }
  return v;
}

Bin brute(const std::vector<Sample>& v, double Sample::*column, std::size_t first,
          std::size_t count) {
  Bin b;
  for (std::size_t i = first; i < first + count; ++i) {
    const double x = v[i].*column;
    if (std::isfinite(x)) b.merge({static_cast<float>(x), static_cast<float>(x)});
  }
  return b;
}

// Every bucket covers the samples after the one before it and holds their exact min and max.
void expect_exact(const SessionEnvelope& env, const std::vector<Sample>& v) {
  ASSERT_EQ(env.samples(), v.size());
  ASSERT_LE(env.size(), env.capacity());
  std::size_t next = 0;
  for (std::size_t i = 0; i < env.size(); ++i) {
    const SessionEnvelope::Bucket& b = env.bucket(i);
    ASSERT_EQ(b.first, next) << "bucket " << i;
    ASSERT_EQ(b.count, i + 1 < env.size() ? env.width() : v.size() - next) << "bucket " << i;
    ASSERT_EQ(b.t0, v[b.first].t);
    ASSERT_EQ(b.t1, v[b.first + b.count - 1].t);
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const Bin want = brute(v, kColumns[c], b.first, b.count);
      ASSERT_EQ(env.bin(i, c).lo, want.lo) << "bucket " << i << " column " << c;
      ASSERT_EQ(env.bin(i, c).hi, want.hi) << "bucket " << i << " column " << c;
    }
    next += b.count;
  }
  ASSERT_EQ(next, v.size());
}

TEST(SessionEnvelope, EveryBucketIsTheMinAndMaxOfItsSamplesAfterAnyNumberOfMerges) {
  // 64 buckets: lengths from none to 12 merges, on and off the merge boundaries.
  const std::vector<Sample> v = random_samples(64 * 4096 + 1, 1);
  std::mt19937 rng(2);
  std::vector<std::size_t> lengths = {0, 1, 63, 64, 65, 128, 129, 64 * 4096, 64 * 4096 + 1};
  for (int k = 0; k < 20; ++k)
    lengths.push_back(std::uniform_int_distribution<std::size_t>(1, v.size())(rng));
  for (const std::size_t n : lengths) {
    SessionEnvelope env(kColumns, 64);
    env.append(std::span<const Sample>(v.data(), n));
    SCOPED_TRACE(testing::Message() << n << " samples, width " << env.width());
    ASSERT_NO_FATAL_FAILURE(expect_exact(env, std::vector<Sample>(v.begin(), v.begin() + n)));
  }
}

TEST(SessionEnvelope, TheBandHasEachBucketsMinThenMaxAtItsMidTime) {
  const std::vector<Sample> v = random_samples(10000, 3);
  SessionEnvelope env(kColumns, 16);
  env.append(v);
  const std::vector<Sample> all = env.band(v.back().t + 1.0);
  ASSERT_EQ(all.size(), 2 * env.size());
  for (std::size_t i = 0; i < env.size(); ++i) {
    const double mid = 0.5 * (env.bucket(i).t0 + env.bucket(i).t1);
    EXPECT_EQ(all[2 * i].t, mid);
    EXPECT_EQ(all[2 * i + 1].t, mid);
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const Bin& b = env.bin(i, c);
      ASSERT_FALSE(b.empty()) << "1024 samples per bucket: some finite";
      EXPECT_EQ(all[2 * i].*kColumns[c], b.lo);
      EXPECT_EQ(all[2 * i + 1].*kColumns[c], b.hi);
    }
    EXPECT_TRUE(std::isnan(all[2 * i].K)) << "an untracked column draws nothing";
  }
  // Only the buckets that start before the given time: the older part of the session.
  const double before = env.bucket(5).t0 + 1e-4;
  EXPECT_EQ(env.band(before).size(), 2 * 6u);
  EXPECT_TRUE(env.band(0.0).empty());

  // A bucket without a finite value of a column draws a gap there, not ±inf.
  SessionEnvelope sparse(kColumns, 4);
  Sample s;
  s.T_pm = std::numeric_limits<double>::quiet_NaN();
  sparse.append(s);
  const std::vector<Sample> gap = sparse.band(1.0);
  ASSERT_EQ(gap.size(), 2u);
  EXPECT_TRUE(std::isnan(gap[0].T_pm));
  EXPECT_TRUE(std::isnan(gap[1].T_pm));
  EXPECT_EQ(gap[1].theta, 0.0);
}

TEST(SessionEnvelope, AOneSampleSpikeAnywhereSurvivesEveryMerge) {
  // Small noise and one spike of 1000 at index p: after any number of merges the bucket holding
  // p has 1000 as its max, and the band drawn from the envelope shows it.
  std::mt19937 rng(4);
  for (const std::size_t n : {std::size_t{7}, std::size_t{1000}, std::size_t{123457}}) {
    std::vector<std::size_t> at = {0, n / 2, n - 1};
    for (int k = 0; k < 10; ++k)
      at.push_back(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
    for (const std::size_t p : at) {
      std::vector<Sample> v = random_samples(n, static_cast<unsigned>(p));
      for (Sample& s : v) s.T_pm = std::fmod(s.theta, 1.0);
      v[p].T_pm = 1000.0;
      SessionEnvelope env(kColumns, 8);
      env.append(v);
      SCOPED_TRACE(testing::Message()
                   << n << " samples, spike at " << p << ", width " << env.width());
      std::size_t holder = 0;
      while (env.bucket(holder).first + env.bucket(holder).count <= p) ++holder;
      EXPECT_EQ(env.bin(holder, 2).hi, 1000.0f);
      const std::vector<Sample> band = env.band(v.back().t + 1.0);
      EXPECT_EQ(band[2 * holder + 1].T_pm, 1000.0);
      EXPECT_LE(std::abs(band[2 * holder + 1].t - v[p].t), 1e-3 * static_cast<double>(env.width()))
          << "drawn within its bucket's span";
    }
  }
}

TEST(SessionEnvelope, MemoryDoesNotGrowOverTenMillionSamples) {
  SessionEnvelope env(kColumns);  // the bench plot's bucket count
  Sample s;
  env.append(s);
  const std::size_t bytes = env.bytes();
  std::size_t most = 0;
  for (std::uint64_t i = 1; i < 10'000'000; ++i) {
    s.t = 1e-3 * static_cast<double>(i);
    s.theta = static_cast<double>(i % 1000);
    env.append(s);
    most = std::max(most, env.size());
    if (i % 1'000'000 == 0) {
      ASSERT_EQ(env.bytes(), bytes) << "after " << i << " samples";
    }
  }
  EXPECT_EQ(env.bytes(), bytes);
  EXPECT_EQ(env.capacity(), SessionEnvelope::kDefaultBuckets);
  EXPECT_EQ(most, env.capacity());
  EXPECT_GT(env.size(), env.capacity() / 2);
  EXPECT_EQ(env.width(), 8192u);  // 10^7 / 8192 = 1221 buckets, ≤ 2048 < 10^7 / 4096
  EXPECT_EQ(env.bucket(0).t0, 0.0);
  EXPECT_EQ(env.bucket(env.size() - 1).t1, s.t);
}

TEST(SessionEnvelope, ClearStartsANewSessionAndRefusesAnOddBucketCount) {
  SessionEnvelope env(kColumns, 4);
  env.append(random_samples(100, 5));
  env.clear();
  EXPECT_TRUE(env.empty());
  EXPECT_EQ(env.size(), 0u);
  EXPECT_EQ(env.width(), 1u);
  const std::vector<Sample> v = random_samples(9, 6);
  env.append(v);
  EXPECT_NO_FATAL_FAILURE(expect_exact(env, v));
  EXPECT_THROW(SessionEnvelope(kColumns, 3), std::invalid_argument);
  EXPECT_THROW(SessionEnvelope(kColumns, 0), std::invalid_argument);
}

}  // namespace
}  // namespace vsa::workbench
