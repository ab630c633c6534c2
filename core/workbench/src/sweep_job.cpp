#include "vsa/workbench/sweep_job.hpp"

#include <charconv>
#include <limits>
#include <utility>

namespace vsa::workbench {

namespace {

// A metric's text as a number: number_text's shortest form, or a flag's "true"/"false".
double metric_value(const std::string& text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  double v = std::numeric_limits<double>::quiet_NaN();
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

PointStatus status_of(const std::string& status) {
  if (status == "ok") return PointStatus::kOk;
  return status.starts_with("invalid") ? PointStatus::kInvalid : PointStatus::kDiverged;
}

}  // namespace

SweepPoint sweep_point(const sweep::Sweep& sweep, std::size_t i, sweep::PointResult result) {
  SweepPoint p;
  p.index = i;
  p.values = sweep.spec.values(i);
  p.status = status_of(result.status);
  for (const std::string& m : result.metrics) p.metrics.push_back(metric_value(m));
  p.result = std::move(result);
  return p;
}

SweepJob::SweepJob(sweep::Sweep sweep, unsigned threads)
    : sweep_(std::move(sweep)), results_(sweep_.spec.points()) {
  progress_.total = results_.size();
  thread_ = std::jthread([this, threads] {
    sweep::run_points(sweep_, threads, cancel_, [this](std::size_t i, sweep::PointResult r) {
      SweepPoint p = sweep_point(sweep_, i, r);
      const std::lock_guard lock(mutex_);
      ++progress_.done;
      progress_.invalid += p.status == PointStatus::kInvalid;
      progress_.diverged += p.status == PointStatus::kDiverged;
      results_[i] = std::move(r);
      fresh_.push_back(std::move(p));
    });
    finished_ = true;
  });
}

SweepJob::~SweepJob() {
  cancel_ = true;
}

sweep::Progress SweepJob::progress() const {
  const std::lock_guard lock(mutex_);
  return progress_;
}

std::vector<SweepPoint> SweepJob::take_finished() {
  const std::lock_guard lock(mutex_);
  return std::exchange(fresh_, {});
}

std::string SweepJob::csv_text() const {
  std::string text = sweep::header_text(sweep_, std::nullopt);
  const std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < results_.size(); ++i) {
    if (results_[i]) text += sweep::row_text(sweep_, i, *results_[i]);
  }
  return text;
}

}  // namespace vsa::workbench
