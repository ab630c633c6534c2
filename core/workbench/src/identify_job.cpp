#include "vsa/workbench/identify_job.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

namespace vsa::workbench {

namespace {

std::vector<std::string> split_header(std::string_view line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool has(const std::vector<std::string>& header, std::string_view name) {
  return std::find(header.begin(), header.end(), name) != header.end();
}

void rename(std::vector<std::string>& header, std::string_view from, std::string_view to) {
  for (std::string& h : header) {
    if (h == from) h = to;
  }
}

void add_sample(IdentRecord& r, const Sample& x) {
  r.t_s.push_back(x.t);
  r.theta_rad.push_back(x.theta);
  r.theta_pm_rad.push_back(x.theta_pm);
  r.T_pm_Nm.push_back(x.T_pm);
  r.omega_rad_s.push_back(x.omega);
  r.omega_pm_rad_s.push_back(x.omega_pm);
}

}  // namespace

InputHold hold_for(const Scenario& s) {
  return s.closed_loop() ? InputHold::kZeroOrder : InputHold::kSmooth;
}

IdentifySource record_from_samples(const TraceStore& samples, const Scenario& s,
                                   const std::string& origin) {
  if (!samples.raw_available()) throw IdentifyError(origin + ": " + samples.error());
  IdentifySource src{IdentRecord{}, hold_for(s), false};
  src.record.origin = origin;
  samples.for_each_piece(0, samples.size(), [&](std::span<const Sample> piece) {
    for (const Sample& x : piece) add_sample(src.record, x);
  });
  validate_record(src.record);
  return src;
}

IdentifySource record_from_samples(std::span<const Sample> samples, const Scenario& s,
                                   const std::string& origin) {
  IdentifySource src{IdentRecord{}, hold_for(s), false};
  src.record.origin = origin;
  for (const Sample& x : samples) add_sample(src.record, x);
  validate_record(src.record);
  return src;
}

IdentifySource parse_identify_csv(std::string_view text, const std::string& origin,
                                  InputHold run_hold, const std::string& variant) {
  const std::size_t eol = text.find('\n');
  std::vector<std::string> header = split_header(text.substr(0, eol));
  const bool bench = !has(header, "T_pm") && (has(header, "T_meas") || has(header, "T_cmd"));
  if (!bench) return {parse_run_csv(text, origin, variant), run_hold, false};

  // A bench log's t is the time since arming (0 while disarmed, so it does not increase): the
  // rig's clock is the record's time. The input is the torque the rig reports applying; a log
  // without it falls back to the command.
  if (has(header, "rig_time")) {
    rename(header, "t", "t_since_arming");
    rename(header, "rig_time", "t");
  }
  rename(header, has(header, "T_meas") ? "T_meas" : "T_cmd", "T_pm");
  // The logged velocities are the rig's filtered estimates, which lag: as segment starts they
  // would bias the fit, so the record leaves them out (as hw::record_from_bench_log does).
  rename(header, "omega", "omega_estimated");
  rename(header, "omega_pm", "omega_pm_estimated");
  std::string renamed;
  for (const std::string& h : header) renamed += h + ',';
  renamed.back() = '\n';
  if (eol != std::string_view::npos) renamed += text.substr(eol + 1);
  return {parse_run_csv(renamed, origin, variant), InputHold::kZeroOrder, true};
}

IdentifySource read_identify_csv(const std::filesystem::path& csv, InputHold run_hold,
                                 const std::string& variant) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw IdentifyError("cannot read " + csv.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_identify_csv(text.str(), csv.string(), run_hold, variant);
}

IdentifyJob::IdentifyJob(IdentifyRequest request) : request_(std::move(request)) {
  validate_record(request_.record);
  thread_ = std::jthread([this] { fit(); });
}

IdentifyJob::~IdentifyJob() {
  cancel_ = true;
}

IdentifyJobStatus IdentifyJob::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::optional<IdentifyResult> IdentifyJob::result() const {
  std::lock_guard lock(mutex_);
  return result_;
}

void IdentifyJob::fit() {
  IdentifyRequest q = request_;  // the thread's own copy: request() stays readable meanwhile
  const IdentifyCallback user = q.progress;
  q.cancel = &cancel_;
  q.progress = [this, &user](const IdentifyProgress& p) {
    {
      std::lock_guard lock(mutex_);
      status_.progress = p;
    }
    return (!user || user(p)) && !cancel_;
  };
  try {
    IdentifyResult r = identify(q);
    std::lock_guard lock(mutex_);
    result_ = std::move(r);
    status_.state = IdentifyJobState::kFinished;
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    status_.error = e.what();
    status_.state = IdentifyJobState::kFailed;
  }
}

}  // namespace vsa::workbench
