#pragma once
// What a parameter sweep varies (docs/sweeps.md): grid axes (KEY=FROM:TO:N) and Monte Carlo axes
// (KEY=normal:MEAN:SD | uniform:LO:HI), and the values of point i. Points are never held in a
// list: point i is computed from i alone, so a shard, a thread or a rerun sees the same point.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/keys.hpp"

namespace vsa::sweep {

// A sweep specification that is refused as a whole (bad syntax, unknown key, NaN, too many
// points); what() names the option and the offending text.
class SpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GridAxis {
  const ScenarioKey* key = nullptr;
  double from = 0.0;
  double to = 0.0;
  std::size_t n = 1;                  // values from, …, to evenly spaced, both ends included
  double value(std::size_t k) const;  // the k-th value, k < n (the last is exactly `to`)
};

enum class Distribution { kNormal, kUniform };

struct RandomAxis {
  const ScenarioKey* key = nullptr;
  Distribution distribution = Distribution::kNormal;
  double a = 0.0;  // normal: mean; uniform: lo
  double b = 0.0;  // normal: standard deviation (≥ 0); uniform: hi (≥ lo)
};

// The most points a sweep may have unless --max-points raises it.
inline constexpr std::size_t kDefaultMaxPoints = 100000;
// The most grid values on one axis and the most Monte Carlo samples.
inline constexpr std::size_t kMaxAxisCount = 100000000;

struct SweepSpec {
  std::vector<GridAxis> grid;      // the first axis varies slowest (nested loops, in order)
  std::vector<RandomAxis> random;  // drawn for every sample of every grid point
  std::size_t samples = 1;         // Monte Carlo samples per grid point
  std::uint64_t seed = 1;

  std::size_t points() const;  // (Π grid n) · samples; the spec's constructor checked it fits
  // The values of point i (i < points()), grid axes first, then random axes, in option order.
  std::vector<double> values(std::size_t i) const;
  // The swept keys' paths in the order of values().
  std::vector<std::string> keys() const;
};

// "controller.kp1=1000:2000:11" (N ≥ 1; N = 1 needs FROM = TO; an integer key needs integer
// values). Throws SpecError.
GridAxis parse_grid_axis(std::string_view text);
// "controller.X=normal:3.9:0.1" or "plant.J=uniform:0.01:0.02". Throws SpecError.
RandomAxis parse_random_axis(std::string_view text);

// The whole spec: checks that a key is swept once, that --random comes with --samples and that
// the point count is at most max_points. Throws SpecError.
SweepSpec make_spec(const std::vector<std::string>& grid, const std::vector<std::string>& random,
                    std::size_t samples, std::uint64_t seed, std::size_t max_points);

// The canonical text of a number (shortest round-trip form): every value, metric and spec number
// the sweep writes goes through this, so sharded and unsharded runs format alike.
std::string number_text(double v);

// The u-th uniform variate in [0, 1) of point i's stream: a counter-based hash of (seed, i, u),
// independent of the thread count, the shard and the order in which points run.
double uniform01(std::uint64_t seed, std::uint64_t point, std::uint64_t u);

}  // namespace vsa::sweep
