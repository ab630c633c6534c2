#pragma once
// Helpers for the workbench model's tests, without Qt: short scenarios, waiting, and an owner's
// thread for the model's posted work (what the window's event loop is in the GUI).
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "vsa/core/resources.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::test {

// A closed-loop scenario that runs in a few milliseconds (0.1 s of it takes about 15 ms).
inline Scenario short_closed_loop(double duration = 0.2) {
  Scenario s;
  s.name = "short";
  s.controller.type = ControllerType::kDobSmc;
  s.sim.dt = 1e-6;
  s.sim.output_dt = 1e-3;
  s.sim.duration = duration;
  return s;
}

inline std::filesystem::path study_file(const char* name) {
  return resource_dir() / "studies" / name;
}

// The work the model posts to its owner's thread, run when the test pumps it.
class Inbox {
 public:
  workbench::Workbench::Post post() {
    return [this](std::function<void()> f) {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(f));
    };
  }
  void pump() {
    for (;;) {
      std::function<void()> f;
      {
        std::lock_guard lock(mutex_);
        if (queue_.empty()) return;
        f = std::move(queue_.front());
        queue_.pop_front();
      }
      f();
    }
  }

 private:
  std::mutex mutex_;
  std::deque<std::function<void()>> queue_;
};

// Pumps `inbox` (and calls `tick`, e.g. the model's drain) until pred() holds or timeout_ms
// passes; returns pred().
inline bool wait_until(const std::function<bool()>& pred, int timeout_ms = 10000,
                       Inbox* inbox = nullptr, const std::function<void()>& tick = {}) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (inbox != nullptr) inbox->pump();
    if (tick) tick();
    if (pred()) return true;
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// Records what the model says, as the window's status bar and plots would.
struct Recorder : workbench::WorkbenchObserver {
  std::vector<std::string> messages;
  int results = 0, restarts = 0, edits = 0, finished = 0, pinned = 0, logs = 0;
  std::vector<workbench::PlotArea> layouts;  // each layout_changed, in order
  void message(const std::string& text, bool /*error*/) override { messages.push_back(text); }
  void results_changed() override { ++results; }
  void live_restarted(bool /*layout_changed*/) override { ++restarts; }
  void scenario_edited() override { ++edits; }
  void live_finished() override { ++finished; }
  void reference_pinned() override { ++pinned; }
  void logs_changed() override { ++logs; }
  void layout_changed(workbench::PlotArea area) override { layouts.push_back(area); }
  std::string last() const { return messages.empty() ? std::string() : messages.back(); }
};

}  // namespace vsa::test
