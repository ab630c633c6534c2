#pragma once
// The identification tests' verdict on one fitted parameter, shared by the simulated records
// (tests/core/identify_test.cpp) and the virtual-rig records
// (tests/hardware/identify_rig_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsa/core/identify.hpp"
#include "vsa/core/keys.hpp"
#include "vsa/core/scenario.hpp"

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

// The standardised errors (estimate − truth)/SE of every fitted parameter over many records, the
// truth read from the true scenario by the parameter's key: with standard errors of the right
// size their spread is about 1, and |z| > 3 in about 0.3 % of them.
class ZScores {
 public:
  void add(const IdentifyResult& r, const Scenario& truth) {
    for (const FittedParameter& p : r.parameters) {
      const double t = key_value_json(scenario_key(p.key), truth).get<double>();
      std::vector<double>& z = z_[p.key];
      if (z.empty()) order_.push_back(p.key);
      z.push_back((p.value - t) / p.std_error);
    }
  }
  // A line per parameter, in the order fitted: "plant.J z mean +0.26, spread 1.31, |z| > 3 in 1
  // of 24".
  void print() const {
    for (const std::string& key : order_) {
      const std::vector<double>& z = z_.at(key);
      double sum = 0.0, sum2 = 0.0;
      int beyond = 0;
      for (const double v : z) {
        sum += v;
        sum2 += v * v;
        beyond += std::abs(v) > 3.0 ? 1 : 0;
      }
      const double n = static_cast<double>(z.size());
      const double mean = sum / n;
      std::printf("%-14s z mean %+.2f, spread %.2f, |z| > 3 in %d of %zu\n", key.c_str(), mean,
                  std::sqrt(sum2 / n - mean * mean), beyond, z.size());
    }
  }

 private:
  std::map<std::string, std::vector<double>> z_;
  std::vector<std::string> order_;
};

}  // namespace vsa::test
