#pragma once
// The simulation thread of the workbench. It owns a vsa::Simulation, integrates it at the chosen
// speed and streams every output sample into a SampleRing. The owner (the view's thread) only
// posts commands (atomics and latest-value mailboxes) and drains the ring on a timer: it never
// integrates and never waits for the simulation. Scenarios come in validated, so the thread does
// not check them again.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "vsa/core/mailbox.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/workbench/sample_ring.hpp"

namespace vsa::workbench {

class SimWorker {
 public:
  explicit SimWorker(std::size_t ring_capacity = 16384);
  ~SimWorker();
  SimWorker(const SimWorker&) = delete;
  SimWorker& operator=(const SimWorker&) = delete;

  // Starts a new run of `s` at t = 0, paused. Samples of earlier runs are dropped by drain().
  void load(const ValidatedScenario& s);
  // Live tuning: `s` replaces the running scenario between two steps (Simulation::update_scenario).
  void tune(const ValidatedScenario& s);
  void run();
  void pause();
  void step();  // one output sample, then paused
  // Real-time factor: 1 = real time, 0.1 = slow motion, 0 = as fast as possible.
  void set_speed(double realtime_factor);

  bool running() const { return running_.load(std::memory_order_acquire); }
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  double speed() const { return speed_.load(std::memory_order_relaxed); }

  // Owner's thread: calls f(const Sample&) for every queued sample of the current run.
  template <class F>
  std::size_t drain(F&& f) {
    const std::uint32_t gen = generation_.load(std::memory_order_acquire);
    std::size_t n = 0;
    ring_.drain([&](const TaggedSample& s) {
      if (s.generation != gen) return;
      f(s.sample);
      ++n;
    });
    return n;
  }

  // The message of the last error (invalid scenario, divergence), once.
  std::optional<std::string> take_error();

 private:
  struct Job {
    std::uint32_t generation = 0;
    ValidatedScenario scenario;
  };
  void loop();
  void wake();
  void set_error(std::string message);

  SampleRing ring_;
  Mailbox<Job> restart_;
  Mailbox<Job> tune_;
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<bool> running_{false};
  std::atomic<bool> finished_{false};
  std::atomic<int> steps_requested_{0};
  std::atomic<double> speed_{1.0};
  std::atomic<std::uint32_t> pace_epoch_{0};  // bumped when the wall-clock anchor must move
  std::atomic<bool> stop_{false};

  std::mutex wake_mutex_;
  std::condition_variable wake_cv_;
  std::mutex error_mutex_;
  std::optional<std::string> error_;
  std::thread thread_;  // last: starts after every member above exists
};

}  // namespace vsa::workbench
