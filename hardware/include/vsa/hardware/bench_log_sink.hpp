#pragma once
// Log on / off while the bench loop runs. BenchLoop takes its SampleSink once, before start(); a
// BenchConnection installs this sink in every loop and it forwards each cycle (wait-free) to
// whichever CsvLogger is attached, if any. detach() returns the logger; it may be closed once
// quiesce() has returned (call that off a GUI thread: it waits for a push in flight, i.e.
// nanoseconds, unless the control thread is preempted mid-push).
#include <atomic>
#include <cstdint>

#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/log.hpp"

namespace vsa::hw {

class BenchLogSink : public SampleSink {
 public:
  bool push(const BenchSample& s) override;  // control thread

  void attach(
      CsvLogger* logger);  // not the control thread; the previous one must have been detached
  CsvLogger* detach();     // not the control thread; returns the logger that was attached
  CsvLogger* attached() const { return target_.load(); }
  // Returns once no push() can still be using a logger detached before this call.
  void quiesce() const;
  std::uint64_t pushed() const { return pushed_.load(); }  // cycles handed to a logger

 private:
  std::atomic<CsvLogger*> target_{nullptr};
  std::atomic<bool> busy_{false};
  std::atomic<std::uint64_t> pushed_{0};
};

}  // namespace vsa::hw
