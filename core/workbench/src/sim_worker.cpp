#include "vsa/workbench/sim_worker.hpp"

#include <chrono>
#include <exception>
#include <thread>
#include <utility>

namespace vsa::workbench {

namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kIdleWait = std::chrono::milliseconds(20);
constexpr auto kFullWait = std::chrono::milliseconds(2);
}  // namespace

SimWorker::SimWorker(std::size_t ring_capacity)
    : ring_(ring_capacity), thread_([this] { loop(); }) {}

SimWorker::~SimWorker() {
  stop_.store(true);
  wake();
  thread_.join();
}

void SimWorker::load(const ValidatedScenario& s) {
  const std::uint32_t gen = generation_.fetch_add(1, std::memory_order_acq_rel) + 1;
  running_.store(false, std::memory_order_release);
  finished_.store(false, std::memory_order_release);
  steps_requested_.store(0);
  restart_.post(Job{gen, s});
  wake();
}

void SimWorker::tune(const ValidatedScenario& s) {
  tune_.post(Job{generation_.load(std::memory_order_acquire), s});
  wake();
}

void SimWorker::run() {
  pace_epoch_.fetch_add(1);
  running_.store(true, std::memory_order_release);
  wake();
}

void SimWorker::pause() {
  running_.store(false, std::memory_order_release);
}

void SimWorker::step() {
  running_.store(false, std::memory_order_release);
  steps_requested_.fetch_add(1);
  wake();
}

void SimWorker::set_speed(double realtime_factor) {
  speed_.store(realtime_factor < 0.0 ? 0.0 : realtime_factor);
  pace_epoch_.fetch_add(1);
  wake();
}

std::optional<std::string> SimWorker::take_error() {
  std::lock_guard lock(error_mutex_);
  return std::exchange(error_, std::nullopt);
}

void SimWorker::set_error(std::string message) {
  std::lock_guard lock(error_mutex_);
  error_ = std::move(message);
}

void SimWorker::wake() {
  { std::lock_guard lock(wake_mutex_); }
  wake_cv_.notify_one();
}

void SimWorker::loop() {
  std::optional<Simulation> sim;
  std::uint32_t gen = 0;
  std::uint32_t epoch = pace_epoch_.load();
  Clock::time_point anchor_wall = Clock::now();
  double anchor_t = 0.0;
  auto idle = [this](auto timeout) {
    std::unique_lock lock(wake_mutex_);
    wake_cv_.wait_for(lock, timeout);
  };

  while (!stop_.load()) {
    if (auto job = restart_.take()) {
      gen = job->generation;
      sim.reset();
      try {
        sim.emplace(job->scenario);
        ring_.push(TaggedSample{gen, sim->current()});
      } catch (const std::exception& e) {
        set_error(e.what());
      }
      epoch = pace_epoch_.load() - 1;  // re-anchor the clock
    }
    if (auto job = tune_.take(); job && sim && job->generation == gen) {
      try {
        sim->update_scenario(job->scenario);
      } catch (const std::exception& e) {
        set_error(e.what());
      }
    }
    // A load posted since this run was taken: take it before anything else, so that a step or
    // a run asked for after that load is never spent on the run it replaced.
    if (gen != generation_.load(std::memory_order_acquire)) {
      std::this_thread::yield();  // load() posts its run right after counting it
      continue;
    }
    const bool stepping = steps_requested_.load() > 0;
    if (!sim || sim->finished() || !(running_.load() || stepping)) {
      if (sim && sim->finished()) {
        running_.store(false);  // first: whoever sees finished() also sees !running()
        finished_.store(true);
      }
      // Step requests are not cleared here: one may have come in since they were read. A finished
      // or failed run keeps them until the next load() clears them.
      idle(kIdleWait);
      continue;
    }
    if (ring_.write_available() == 0) {  // the GUI is behind: wait rather than drop samples
      idle(kFullWait);
      continue;
    }
    if (const std::uint32_t e = pace_epoch_.load(); e != epoch) {
      epoch = e;
      anchor_wall = Clock::now();
      anchor_t = sim->time();
    }
    try {
      const Sample s = sim->advance();
      ring_.push(TaggedSample{gen, s});
      if (stepping) steps_requested_.fetch_sub(1);
      const double speed = speed_.load();
      if (speed > 0.0 && !stepping) {
        const auto due = anchor_wall + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>((s.t - anchor_t) / speed));
        if (due > Clock::now()) {
          std::unique_lock lock(wake_mutex_);
          wake_cv_.wait_until(lock, due);
        }
      }
    } catch (const std::exception& e) {
      set_error(e.what());
      running_.store(false);
      sim.reset();
    }
  }
}

}  // namespace vsa::workbench
