// The record an identification fits: checked row by row, and read from a `vsa-sim run` CSV.
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "vsa/core/csv_fields.hpp"
#include "vsa/core/identify.hpp"

namespace vsa {

namespace {

void check_column(const IdentRecord& r, const std::vector<double>& v, std::string_view name) {
  if (v.size() != r.t_s.size()) {
    throw IdentifyError(r.origin + ": column " + std::string(name) + " has " +
                        std::to_string(v.size()) + " rows, t has " + std::to_string(r.t_s.size()));
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw IdentifyError(r.origin + ": row " + std::to_string(i + 1) + ", column " +
                          std::string(name) + ": not a finite number");
    }
  }
}

double parse_number(const std::string& field, const std::string& origin, std::size_t line,
                    const std::string& column) {
  double v = 0.0;  // from_chars reads "nan" and "inf": validate_record names their row
  const char* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end) {
    throw IdentifyError(origin + ": line " + std::to_string(line) + ", column " + column + ": \"" +
                        field + "\" is not a number");
  }
  return v;
}

}  // namespace

void validate_record(const IdentRecord& r) {
  const std::string& o = r.origin;
  check_column(r, r.theta_rad, "theta");
  check_column(r, r.theta_pm_rad, "theta_pm");
  check_column(r, r.T_pm_Nm, "T_pm");
  if (r.omega_rad_s.empty() != r.omega_pm_rad_s.empty()) {
    throw IdentifyError(o + ": a record has both omega and omega_pm or neither");
  }
  if (r.has_velocities()) {
    check_column(r, r.omega_rad_s, "omega");
    check_column(r, r.omega_pm_rad_s, "omega_pm");
  }
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    if (!std::isfinite(r.t_s[i])) {
      throw IdentifyError(o + ": row " + std::to_string(i + 1) + ", column t: not a finite number");
    }
    if (i > 0 && !(r.t_s[i] > r.t_s[i - 1])) {
      throw IdentifyError(o + ": row " + std::to_string(i + 1) + ", column t: time " +
                          std::to_string(r.t_s[i]) + " s does not increase (previous row " +
                          std::to_string(r.t_s[i - 1]) + " s)");
    }
  }
  if (r.size() < kMinIdentRows) {
    throw IdentifyError(o + ": " + std::to_string(r.size()) + " rows are too short to identify " +
                        "anything (at least " + std::to_string(kMinIdentRows) + ")");
  }
}

IdentRecord parse_run_csv(std::string_view text, const std::string& origin,
                          const std::string& variant) {
  std::istringstream in{std::string(text)};
  std::string line;
  if (!std::getline(in, line)) throw IdentifyError(origin + ": empty file, no header row");
  const std::vector<std::string> header = split_csv(line);
  const auto find = [&header](std::string_view name) -> long {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<long>(i);
    }
    return -1;
  };
  const long c_variant = find("variant");
  const long c_t = find("t"), c_th = find("theta"), c_pm = find("theta_pm"), c_T = find("T_pm");
  const long c_w = find("omega"), c_wpm = find("omega_pm");
  for (const auto& [col, name] : {std::pair{c_t, "t"}, std::pair{c_th, "theta"},
                                  std::pair{c_pm, "theta_pm"}, std::pair{c_T, "T_pm"}}) {
    if (col < 0) {
      throw IdentifyError(origin + ": no column \"" + name +
                          "\" (a record needs t, theta, theta_pm and T_pm)");
    }
  }
  const bool velocities = c_w >= 0 && c_wpm >= 0;

  IdentRecord r;
  r.origin = origin;
  std::string chosen = variant;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != header.size()) {
      throw IdentifyError(origin + ": line " + std::to_string(line_no) + " has " +
                          std::to_string(f.size()) + " fields, the header " +
                          std::to_string(header.size()));
    }
    if (c_variant >= 0) {
      const std::string& v = f[static_cast<std::size_t>(c_variant)];
      if (chosen.empty()) chosen = v;
      if (v != chosen) {
        if (!variant.empty()) continue;
        throw IdentifyError(origin + ": line " + std::to_string(line_no) + ": a second variant \"" +
                            v + "\" (choose one of the variants to fit)");
      }
    }
    const auto num = [&](long c) {
      const auto i = static_cast<std::size_t>(c);
      return parse_number(f[i], origin, line_no, header[i]);
    };
    r.t_s.push_back(num(c_t));
    r.theta_rad.push_back(num(c_th));
    r.theta_pm_rad.push_back(num(c_pm));
    r.T_pm_Nm.push_back(num(c_T));
    if (velocities) {
      r.omega_rad_s.push_back(num(c_w));
      r.omega_pm_rad_s.push_back(num(c_wpm));
    }
  }
  if (!variant.empty() && r.t_s.empty()) {
    throw IdentifyError(origin + ": no rows of variant \"" + variant + "\"");
  }
  validate_record(r);
  return r;
}

IdentRecord read_run_csv(const std::filesystem::path& csv, const std::string& variant) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw IdentifyError("cannot read " + csv.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_run_csv(text.str(), csv.string(), variant);
}

}  // namespace vsa
