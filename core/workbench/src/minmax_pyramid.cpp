#include "vsa/workbench/minmax_pyramid.hpp"

#include <algorithm>
#include <cmath>

namespace vsa::workbench {

void MinMaxPyramid::add(double v) {
  if (std::isfinite(v)) {
    const auto f = static_cast<float>(v);
    open_.merge({f, f});
  }
  if (++size_ % kBlock == 0) {
    push_complete(open_);
    open_ = Bin{};
  }
}

void MinMaxPyramid::push_complete(const Bin& b) {
  if (levels_.empty()) levels_.emplace_back();
  levels_[0].push_back(b);
  // Each level above gets the bin into the parent that covers it (a new parent every kFanIn
  // children); a level starts once the one below has two bins, from its first bin.
  std::size_t i = levels_[0].size() - 1;
  for (std::size_t n = 1; levels_[n - 1].size() >= 2; ++n) {
    if (n == levels_.size()) levels_.push_back({levels_[n - 1].front()});
    const std::size_t parent = i / kFanIn;
    if (parent == levels_[n].size()) {
      levels_[n].push_back(b);
    } else {
      levels_[n][parent].merge(b);
    }
    i = parent;
  }
}

MinMaxPyramid::Bin MinMaxPyramid::query_bins(std::size_t first, std::size_t last) const {
  last = std::min(last, bins());
  Bin out;
  if (first >= last) return out;
  const std::size_t complete = levels_.empty() ? 0 : levels_[0].size();
  if (last > complete) {  // the partial bin
    out.merge(open_);
    last = complete;
  }
  // Bottom up: the unaligned bins at each end of this level are read here, the aligned middle at
  // the level above (its bins have all their children, since `last` never passes them).
  for (std::size_t n = 0; n < levels_.size() && first < last; ++n) {
    const std::vector<Bin>& bins = levels_[n];
    if (n + 1 == levels_.size() || last - first < 2 * kFanIn) {
      for (std::size_t i = first; i < last; ++i) out.merge(bins[i]);
      break;
    }
    while (first < last && first % kFanIn != 0) out.merge(bins[first++]);
    while (first < last && last % kFanIn != 0) out.merge(bins[--last]);
    first /= kFanIn;
    last /= kFanIn;
  }
  return out;
}

std::size_t MinMaxPyramid::bytes() const {
  std::size_t n = sizeof(*this);
  for (const std::vector<Bin>& l : levels_) n += l.capacity() * sizeof(Bin);
  return n + levels_.capacity() * sizeof(std::vector<Bin>);
}

}  // namespace vsa::workbench
