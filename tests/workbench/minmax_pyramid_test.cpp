// The min/max pyramid against brute force on random data: every bin of every level holds the
// min and max of exactly the values it covers, and a query over any range of bins is exact.
#include "vsa/workbench/minmax_pyramid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vsa::workbench {
namespace {

using Bin = MinMaxPyramid::Bin;

std::vector<float> random_values(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> value(0.0f, 10.0f);
  std::vector<float> v(n);
  for (float& x : v) x = value(rng);
  return v;
}

Bin brute(const std::vector<float>& v, std::size_t first, std::size_t last) {
  Bin b;
  for (std::size_t i = first; i < std::min(last, v.size()); ++i) b.merge({v[i], v[i]});
  return b;
}

TEST(MinMaxPyramid, EveryBinOfEveryLevelIsTheMinAndMaxOfItsValues) {
  // Not a multiple of the block or of any level: the last bins are partial.
  const std::vector<float> v = random_values(MinMaxPyramid::kBlock * 1000 + 37, 1);
  MinMaxPyramid p;
  for (float x : v) p.add(x);
  ASSERT_EQ(p.size(), v.size());
  ASSERT_EQ(p.bins(), 1001u);
  ASSERT_GE(p.levels(), 5u);  // 1000 bins → 250 → 63 → 16 → 4 → 1
  EXPECT_EQ(p.level(p.levels() - 1).size(), 1u);
  std::size_t span = MinMaxPyramid::kBlock;
  for (std::size_t n = 0; n < p.levels(); ++n, span *= MinMaxPyramid::kFanIn) {
    const std::vector<Bin>& bins = p.level(n);
    for (std::size_t i = 0; i < bins.size(); ++i) {
      // A complete level-0 bin covers kBlock values; a bin above covers what has been completed.
      const Bin want = brute(v, i * span, std::min((i + 1) * span, 1000 * MinMaxPyramid::kBlock));
      ASSERT_EQ(bins[i].lo, want.lo) << "level " << n << " bin " << i;
      ASSERT_EQ(bins[i].hi, want.hi) << "level " << n << " bin " << i;
    }
  }
}

TEST(MinMaxPyramid, AQueryOverAnyRangeOfBinsIsExact) {
  const std::vector<float> v = random_values(MinMaxPyramid::kBlock * 3000 + 5, 2);
  MinMaxPyramid p;
  for (float x : v) p.add(x);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> bin(0, p.bins());
  for (int k = 0; k < 2000; ++k) {
    std::size_t a = bin(rng), b = bin(rng);
    if (a > b) std::swap(a, b);
    const Bin got = p.query_bins(a, b);
    const Bin want = brute(v, a * MinMaxPyramid::kBlock, b * MinMaxPyramid::kBlock);
    ASSERT_EQ(got.lo, want.lo) << "bins [" << a << ", " << b << ")";
    ASSERT_EQ(got.hi, want.hi) << "bins [" << a << ", " << b << ")";
  }
  EXPECT_TRUE(p.query_bins(7, 7).empty());
}

TEST(MinMaxPyramid, AQueryOverValuesCoversTheWholeBinsAtItsEnds) {
  const std::vector<float> v = random_values(10000, 4);
  MinMaxPyramid p;
  for (float x : v) p.add(x);
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::size_t> index(0, v.size());
  for (int k = 0; k < 1000; ++k) {
    std::size_t a = index(rng), b = index(rng);
    if (a > b) std::swap(a, b);
    if (a == b) continue;
    const std::size_t block = MinMaxPyramid::kBlock;
    const Bin got = p.query(a, b);
    const Bin want = brute(v, a / block * block, (b + block - 1) / block * block);
    ASSERT_EQ(got.lo, want.lo);
    ASSERT_EQ(got.hi, want.hi);
  }
}

TEST(MinMaxPyramid, NonFiniteValuesAreLeftOut) {
  MinMaxPyramid p;
  p.add(std::nan(""));
  p.add(2.0);
  p.add(INFINITY);
  p.add(-3.0);
  const Bin b = p.query(0, p.size());
  EXPECT_EQ(b.lo, -3.0f);
  EXPECT_EQ(b.hi, 2.0f);
  MinMaxPyramid only_nan;
  only_nan.add(std::nan(""));
  EXPECT_TRUE(only_nan.query(0, 1).empty());
}

}  // namespace
}  // namespace vsa::workbench
