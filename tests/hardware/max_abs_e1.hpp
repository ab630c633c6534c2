#pragma once
// The largest |e1| of a run (or of a bench session's armed cycles) over t0 < t ≤ t1.
#include <algorithm>
#include <cmath>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/hardware/bench.hpp"

namespace vsa::test {

inline double max_abs_e1(const std::vector<Sample>& run, double t0, double t1) {
  double m = 0.0;
  for (const auto& s : run)
    if (s.t > t0 && s.t <= t1) m = std::max(m, std::abs(s.e1));
  return m;
}

inline double max_abs_e1(const std::vector<hw::BenchSample>& run, double t0, double t1) {
  double m = 0.0;
  for (const auto& s : run)
    if (s.armed && s.t > t0 && s.t <= t1) m = std::max(m, std::abs(s.e1));
  return m;
}

}  // namespace vsa::test
