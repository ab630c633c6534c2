#pragma once
// Log on / off while the bench loop runs. BenchLoop takes its SampleSink once, before start(); this
// sink is installed at every connect and forwards each cycle (wait-free) to whichever CsvLogger is
// attached, if any. detach() returns the logger; it may be closed once quiesce() has returned
// (call that off the GUI thread: it waits for a push in flight, i.e. nanoseconds, unless the
// control thread is preempted mid-push).
#include <atomic>
#include <cstdint>

#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/log.hpp"

namespace vsa::widgets {

class BenchLogSink : public hw::SampleSink {
 public:
  bool push(const hw::BenchSample& s) override;  // control thread

  void attach(hw::CsvLogger* logger);  // GUI thread; the previous one must have been detached
  hw::CsvLogger* detach();             // GUI thread; returns the logger that was attached
  hw::CsvLogger* attached() const { return target_.load(); }
  // Returns once no push() can still be using a logger detached before this call.
  void quiesce() const;
  std::uint64_t pushed() const { return pushed_.load(); }  // cycles handed to a logger

 private:
  std::atomic<hw::CsvLogger*> target_{nullptr};
  std::atomic<bool> busy_{false};
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace vsa::widgets
