#pragma once
// The live run's samples, kept in fixed chunks so that appending never moves what is stored.
// A std::vector doubles and copies its whole history on the GUI thread (at 65 536 samples a
// 9.4 MB copy with page faults inside one drain, 14–16 ms: docs/architecture.md); here an append
// costs at most one new chunk, and clear() keeps the chunks for the next run.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "vsa/core/sample.hpp"

namespace vsa::workbench {

class SampleLog {
 public:
  static constexpr std::size_t kChunkSamples = 4096;  // 4096 × sizeof(Sample) per allocation

  void append(std::span<const Sample> samples);
  void clear() { size_ = 0; }  // keeps the chunks: the next run allocates nothing

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // How many samples fit before the next allocation.
  std::size_t capacity() const { return chunks_.size() * kChunkSamples; }
  const Sample& operator[](std::size_t i) const {
    return chunks_[i / kChunkSamples][i % kChunkSamples];
  }
  const Sample& front() const { return (*this)[0]; }
  const Sample& back() const { return (*this)[size_ - 1]; }

  // Calls f(const Sample&) for every sample, in order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < size_; i += kChunkSamples) {
      const Sample* chunk = chunks_[i / kChunkSamples].get();
      const std::size_t n = std::min(kChunkSamples, size_ - i);
      for (std::size_t j = 0; j < n; ++j) f(chunk[j]);
    }
  }
  std::vector<Sample> to_vector() const;  // a copy, for the user's pin and export

 private:
  std::vector<std::unique_ptr<Sample[]>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace vsa::workbench
