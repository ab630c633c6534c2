// Item 5 of issue 15, the paper as data: the load inertia at which the model's Table 2 response
// time equals the paper's (docs/model.md, "Table 2 as data").
#include <nlohmann/json.hpp>

#include "vsa/core/identify.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa {

namespace {

double response_time_s(const Scenario& base, double J_kgm2) {
  Scenario s = base;
  s.plant.J = J_kgm2;
  RunSummary acc(s);
  try {
    run_streamed(s, [&acc](const Sample& x) { acc.add(x); });
  } catch (const DivergenceError& e) {
    throw IdentifyError("the Table 2 step diverges at J = " + std::to_string(J_kgm2) +
                        " kg·m²: " + e.what());
  }
  return acc.result().at("step").at("response_time_s").get<double>();
}

}  // namespace

InertiaFromResponse load_inertia_for_response_time(const Study& table2, double target_s,
                                                   double lo_kgm2, double hi_kgm2,
                                                   double tolerance_s) {
  if (table2.variants.empty()) throw IdentifyError("the Table 2 study has no variants");
  if (!(lo_kgm2 > 0.0) || !(hi_kgm2 > lo_kgm2) || !(tolerance_s > 0.0)) {
    throw IdentifyError("load inertia search: needs 0 < lo < hi and a positive tolerance");
  }
  const Scenario& base = table2.variants.front().scenario;
  InertiaFromResponse out;
  double lo = lo_kgm2, hi = hi_kgm2;
  const double f_lo = response_time_s(base, lo) - target_s;
  const double f_hi = response_time_s(base, hi) - target_s;
  out.evaluations = 2;
  if (f_lo * f_hi > 0.0) {
    throw IdentifyError("the response time is " + std::to_string(f_lo + target_s) +
                        " s at J = " + std::to_string(lo) + " and " +
                        std::to_string(f_hi + target_s) + " s at J = " + std::to_string(hi) +
                        ": it does not bracket " + std::to_string(target_s) + " s");
  }
  // Bisection: the response time is a step function of J at the output spacing, so a secant step
  // gains nothing over halving.
  const bool rising = f_hi > f_lo;
  double J = 0.5 * (lo + hi), f = 0.0;
  for (int i = 0; i < 60; ++i) {
    J = 0.5 * (lo + hi);
    f = response_time_s(base, J) - target_s;
    ++out.evaluations;
    if (std::abs(f) <= tolerance_s && hi - lo < 1e-4 * J) break;
    if ((f < 0.0) == rising) {
      lo = J;
    } else {
      hi = J;
    }
  }
  out.J_kgm2 = J;
  out.response_time_s = f + target_s;
  return out;
}

}  // namespace vsa
