#pragma once
// The min/max envelope of a whole bench session in a fixed number of buckets. Each bucket holds
// the min and max of every tracked column over width() consecutive samples; when every bucket is
// full, neighbours merge pairwise and the width doubles. Memory is O(buckets) however long the
// session runs (a 1 kHz bench adds 3.6 M samples an hour), and a plot drawn from the buckets'
// min and max shows every spike at any zoom: a merge keeps the extremes of both halves.
// MinMaxPyramid keeps every resolution of a run that is stored whole; this one forgets
// resolution instead: the older the session, the coarser its buckets, never a gap.
// Floats, as MinMaxPyramid's bins: the envelope is for display (≈ 1e-7 relative).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/workbench/minmax_pyramid.hpp"

namespace vsa::workbench {

class SessionEnvelope {
 public:
  using Bin = MinMaxPyramid::Bin;
  // 2048 buckets: a 2 h session at 1 kHz has 1024…2048 of them in use, 3.5…7 s each (one or
  // two per pixel column of a whole-session view), and 6 columns take 2048 × (32 + 6 × 8) B =
  // 160 kB.
  static constexpr std::size_t kDefaultBuckets = 2048;

  struct Bucket {
    double t0 = 0.0, t1 = 0.0;  // s, times of its first and last sample
    std::uint64_t first = 0;    // index of its first sample in the session
    std::uint64_t count = 0;    // samples in it: width(), fewer in the last bucket
  };

  // Tracks `columns` (e.g. &Sample::theta) in `buckets` buckets: even and at least 2, so that
  // a merge halves them exactly (std::invalid_argument otherwise).
  explicit SessionEnvelope(std::vector<double Sample::*> columns,
                           std::size_t buckets = kDefaultBuckets);

  // Samples in time order. NaN and ±inf are left out of the bins (the plot draws a gap for them).
  void append(const Sample& s);
  void append(std::span<const Sample> samples);
  void clear();  // a new session; keeps the memory

  std::uint64_t samples() const { return samples_; }
  bool empty() const { return samples_ == 0; }
  std::size_t size() const { return buckets_.size(); }  // buckets in use, at most capacity()
  std::size_t capacity() const { return capacity_; }
  std::uint64_t width() const { return width_; }  // samples per bucket
  const std::vector<double Sample::*>& columns() const { return columns_; }
  const Bucket& bucket(std::size_t i) const { return buckets_.at(i); }
  // Min and max of columns()[column] over the samples of bucket i.
  const Bin& bin(std::size_t i, std::size_t column) const {
    return bins_.at(i * columns_.size() + column);
  }

  // What a plot draws: two samples per bucket that starts before before_s, both at the bucket's
  // mid-time, the first with every tracked column's min, the second with its max (a vertical
  // stroke per bucket, a band overall); untracked columns are NaN.
  std::vector<Sample> band(double before_s) const;

  // Memory held, bytes: fixed at construction.
  std::size_t bytes() const;

 private:
  void merge_pairs();

  std::vector<double Sample::*> columns_;
  std::size_t capacity_;
  std::vector<Bucket> buckets_;
  std::vector<Bin> bins_;  // bucket i, column c at [i · columns + c]
  std::uint64_t width_ = 1;
  std::uint64_t samples_ = 0;
};

}  // namespace vsa::workbench
