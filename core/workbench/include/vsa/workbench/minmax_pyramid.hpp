#pragma once
// The min/max envelope of one sequence of values at every resolution a plot needs: level 0 holds
// the min and max of each block of kBlock values, level n + 1 merges kFanIn bins of level n. A
// plot column covering any number of values reads at most a few bins per level instead of the
// values, so a trace of 4 M samples (the Figure 7 study recorded at every 1 µs step) is drawn as
// its band at full view from ≈ 1 000 bins. Floats: the envelope is for display (≈ 1e-7 relative).
// Memory: 8 B per kBlock values plus a third of that for the upper levels (4 M values: 0.7 MB).
#include <cstddef>
#include <limits>
#include <vector>

namespace vsa::workbench {

class MinMaxPyramid {
 public:
  static constexpr std::size_t kBlock = 64;  // values per level-0 bin
  static constexpr std::size_t kFanIn = 4;   // bins of level n per bin of level n + 1

  struct Bin {
    float lo = std::numeric_limits<float>::infinity();
    float hi = -std::numeric_limits<float>::infinity();
    bool empty() const { return lo > hi; }  // no finite value in it
    void merge(const Bin& b) {
      if (b.lo < lo) lo = b.lo;
      if (b.hi > hi) hi = b.hi;
    }
  };

  // Appends one value; NaN and ±inf are left out of the envelope (the plot draws a gap for them).
  void add(double v);
  std::size_t size() const { return size_; }  // values added
  // Level-0 bins, the last one possibly partial (fewer than kBlock values).
  std::size_t bins() const { return (size_ + kBlock - 1) / kBlock; }
  std::size_t levels() const { return levels_.size(); }
  // The bins of level n, complete ones only (the partial level-0 bin is in query_bins).
  const std::vector<Bin>& level(std::size_t n) const { return levels_.at(n); }

  // Min and max over the level-0 bins [first, last) (clamped to bins()): exact over their values.
  Bin query_bins(std::size_t first, std::size_t last) const;
  // Min and max over the values [first, last), read whole bins: the values of the bins that hold
  // `first` and `last − 1` are all in it (at most kBlock − 1 more on each side).
  Bin query(std::size_t first, std::size_t last) const {
    return query_bins(first / kBlock, (last + kBlock - 1) / kBlock);
  }
  // Memory held, bytes (for the bounded-memory tests and docs).
  std::size_t bytes() const;

 private:
  void push_complete(const Bin& b);

  std::vector<std::vector<Bin>> levels_;  // levels_[0]: complete level-0 bins
  Bin open_;                              // the level-0 bin being filled
  std::size_t size_ = 0;
};

}  // namespace vsa::workbench
