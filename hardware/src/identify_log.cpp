// A bench log as a record to identify (issue 15).
#include "vsa/hardware/identify_log.hpp"

#include <fstream>

namespace vsa::hw {

namespace {

std::vector<double> column_of(const BenchLog& log, std::string_view name,
                              const std::string& origin) {
  std::size_t c = 0;
  try {
    c = column_index(log, name);
  } catch (const std::runtime_error&) {
    throw IdentifyError(origin + ": no column \"" + std::string(name) + "\" in the bench log");
  }
  std::vector<double> v;
  v.reserve(log.rows.size());
  for (const std::vector<double>& row : log.rows) v.push_back(row.at(c));
  return v;
}

}  // namespace

IdentRecord record_from_bench_log(const BenchLog& log, const std::string& origin) {
  const std::vector<double> t = column_of(log, "rig_time", origin);
  const std::vector<double> seq = column_of(log, "seq", origin);
  const std::vector<double> theta = column_of(log, "theta", origin);
  const std::vector<double> theta_pm = column_of(log, "theta_pm", origin);
  const std::vector<double> T_meas = column_of(log, "T_meas", origin);
  IdentRecord r;
  r.origin = origin;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // The loop logs its last telemetry frame a second time when it disarms or stops (same seq
    // and rig time, the command zeroed): one measurement, one row.
    if (i > 0 && seq[i] == seq[i - 1] && t[i] == t[i - 1]) continue;
    r.t_s.push_back(t[i]);
    r.theta_rad.push_back(theta[i]);
    r.theta_pm_rad.push_back(theta_pm[i]);
    r.T_pm_Nm.push_back(T_meas[i]);
  }
  validate_record(r);
  return r;
}

bool is_bench_log(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  return header.find("T_meas") != std::string::npos && header.find("rig_time") != std::string::npos;
}

IdentRecord read_identification_record(const std::filesystem::path& csv,
                                       const std::string& variant) {
  if (!is_bench_log(csv)) return read_run_csv(csv, variant);
  BenchLog log;
  try {
    log = read_bench_csv(csv);
  } catch (const std::runtime_error& e) {
    throw IdentifyError(e.what());
  }
  return record_from_bench_log(log, csv.string());
}

}  // namespace vsa::hw
