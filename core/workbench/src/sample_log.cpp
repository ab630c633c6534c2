#include "vsa/workbench/sample_log.hpp"

#include <algorithm>

namespace vsa::workbench {

void SampleLog::append(std::span<const Sample> samples) {
  while (!samples.empty()) {
    if (size_ == capacity())
      chunks_.push_back(std::make_unique_for_overwrite<Sample[]>(kChunkSamples));
    const std::size_t offset = size_ % kChunkSamples;
    const std::size_t n = std::min(samples.size(), kChunkSamples - offset);
    std::copy_n(samples.begin(), n, chunks_[size_ / kChunkSamples].get() + offset);
    size_ += n;
    samples = samples.subspan(n);
  }
}

std::vector<Sample> SampleLog::to_vector() const {
  std::vector<Sample> out;
  out.reserve(size_);
  for_each([&](const Sample& s) { out.push_back(s); });
  return out;
}

}  // namespace vsa::workbench
