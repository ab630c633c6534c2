#pragma once
// The lock-free single-producer/single-consumer queue that carries samples from the simulation
// thread (producer) to the GUI thread (consumer). Each sample carries the generation of the run it
// belongs to, so the GUI can drop samples of a run it has already reset.
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <cstdint>

#include "vsa/core/sample.hpp"

namespace vsa::workbench {

struct TaggedSample {
  std::uint32_t generation = 0;
  Sample sample{};
};

class SampleRing {
 public:
  explicit SampleRing(std::size_t capacity) : queue_(capacity) {}

  // Producer side. False when the ring is full (the sample is not stored).
  bool push(const TaggedSample& s) { return queue_.push(s); }
  std::size_t write_available() const { return queue_.write_available(); }

  // Consumer side: calls f(const TaggedSample&) for every queued sample, returns how many.
  template <class F>
  std::size_t drain(F&& f) {
    return queue_.consume_all(f);
  }

 private:
  boost::lockfree::spsc_queue<TaggedSample> queue_;
};

}  // namespace vsa::workbench
