#pragma once
// The identification tests' verdict on one fitted parameter, shared by the simulated records
// (tests/core/identify_test.cpp) and the virtual-rig records
// (tests/hardware/identify_rig_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vsa/core/identify.hpp"

namespace vsa::test {

inline const FittedParameter& param(const IdentifyResult& r, std::string_view key) {
  for (const FittedParameter& p : r.parameters) {
    if (p.key == key) return p;
  }
  throw std::logic_error("no parameter " + std::string(key));
}

// The estimate within `rel` of the truth, and the truth within 3 standard errors; prints the row
// of docs/model.md's table.
inline void expect_recovered(const IdentifyResult& r, std::string_view key, double truth,
                             double rel) {
  const FittedParameter& p = param(r, key);
  const double error = std::abs(p.value - truth);
  std::printf("  %-14s estimate %.6g truth %.6g se %.3g |err|/se %.2f (%.3f %%)\n",
              std::string(key).c_str(), p.value, truth, p.std_error, error / p.std_error,
              100.0 * error / truth);
  SCOPED_TRACE(std::string(key) + ": " + std::to_string(p.value) + " ± " +
               std::to_string(p.std_error) + ", truth " + std::to_string(truth));
  EXPECT_NEAR(p.value, truth, rel * truth);
  EXPECT_LT(error, 3.0 * p.std_error);
  EXPECT_GT(p.std_error, 0.0);
}

}  // namespace vsa::test
