// The report of an identification as JSON (`vsa-sim identify --report`, the GUI's export).
#include <cmath>
#include <nlohmann/json.hpp>

#include "vsa/core/identify.hpp"

namespace vsa {

namespace {

// NaN (not identifiable) as JSON null: JSON has no NaN.
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json identify_report_json(const IdentifyResult& result, const IdentRecord& record) {
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json order = nlohmann::json::array();
  for (const FittedParameter& p : result.parameters) {
    params[p.key] = {{"value", number(p.value)},
                     {"std_error", number(p.std_error)},
                     {"initial", number(p.initial)},
                     {"at_bound", p.at_bound}};
    order.push_back(p.key);
  }
  nlohmann::json corr = nlohmann::json::array();
  for (const std::vector<double>& row : result.correlation) {
    nlohmann::json r = nlohmann::json::array();
    for (const double v : row) r.push_back(number(v));
    corr.push_back(r);
  }
  nlohmann::json nrmse = nlohmann::json::object();
  for (const ChannelFit& c : result.channels) nrmse[c.channel] = number(c.nrmse);
  return {
      {"parameters", params},
      {"order", order},
      {"correlation", corr},
      {"nrmse", nrmse},
      {"warnings", result.warnings},
      {"cost", {{"initial", number(result.initial_cost)}, {"final", number(result.final_cost)}}},
      {"iterations", result.iterations},
      {"segments", result.segments},
      {"cancelled", result.cancelled},
      {"record",
       {{"origin", record.origin},
        {"rows", record.size()},
        {"duration_s", record.size() > 1 ? record.t_s.back() - record.t_s.front() : 0.0}}}};
}

}  // namespace vsa
