#include "vsa/workbench/session_envelope.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace vsa::workbench {

SessionEnvelope::SessionEnvelope(std::vector<double Sample::*> columns, std::size_t buckets)
    : columns_(std::move(columns)), capacity_(buckets) {
  if (capacity_ < 2 || capacity_ % 2 != 0) {
    throw std::invalid_argument("SessionEnvelope: the bucket count must be even and at least 2");
  }
  // All the memory now: appending never allocates, merging reuses the first half in place.
  buckets_.reserve(capacity_);
  bins_.reserve(capacity_ * columns_.size());
}

void SessionEnvelope::append(const Sample& s) {
  if (buckets_.empty() || buckets_.back().count == width_) {
    if (buckets_.size() == capacity_) merge_pairs();
    buckets_.push_back({s.t, s.t, samples_, 0});
    bins_.resize(bins_.size() + columns_.size());
  }
  Bucket& b = buckets_.back();
  b.t1 = s.t;
  ++b.count;
  Bin* bins = bins_.data() + (buckets_.size() - 1) * columns_.size();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const double v = s.*columns_[c];
    if (!std::isfinite(v)) continue;
    const auto f = static_cast<float>(v);
    bins[c].merge({f, f});
  }
  ++samples_;
}

void SessionEnvelope::append(std::span<const Sample> samples) {
  for (const Sample& s : samples) append(s);
}

void SessionEnvelope::merge_pairs() {
  // Called with every bucket full: each merged bucket holds exactly twice the old width.
  const std::size_t nc = columns_.size();
  const std::size_t half = buckets_.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    const Bucket& a = buckets_[2 * i];
    const Bucket& b = buckets_[2 * i + 1];
    buckets_[i] = {a.t0, b.t1, a.first, a.count + b.count};
    for (std::size_t c = 0; c < nc; ++c) {
      Bin merged = bins_[2 * i * nc + c];
      merged.merge(bins_[(2 * i + 1) * nc + c]);
      bins_[i * nc + c] = merged;
    }
  }
  buckets_.resize(half);
  bins_.resize(half * nc);
  width_ *= 2;
}

void SessionEnvelope::clear() {
  buckets_.clear();
  bins_.clear();
  width_ = 1;
  samples_ = 0;
}

std::vector<Sample> SessionEnvelope::band(double before_s) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Sample blank;
  for (const SampleColumn& c : kSampleColumns) blank.*c.member = kNaN;
  std::vector<Sample> out;
  for (std::size_t i = 0; i < buckets_.size() && buckets_[i].t0 < before_s; ++i) {
    Sample lo = blank, hi = blank;
    lo.t = hi.t = 0.5 * (buckets_[i].t0 + buckets_[i].t1);
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const Bin& b = bin(i, c);
      if (b.empty()) continue;  // no finite value: a gap
      lo.*columns_[c] = b.lo;
      hi.*columns_[c] = b.hi;
    }
    out.push_back(lo);
    out.push_back(hi);
  }
  return out;
}

std::size_t SessionEnvelope::bytes() const {
  return sizeof(*this) + columns_.capacity() * sizeof(double Sample::*) +
         buckets_.capacity() * sizeof(Bucket) + bins_.capacity() * sizeof(Bin);
}

}  // namespace vsa::workbench
