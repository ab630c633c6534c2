#pragma once
// Re-simulates every variant of a study on background threads (one task per variant). A new
// request cancels the one in flight; only the newest request's results are ever delivered.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "vsa/core/mailbox.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::workbench {

class StudyRun {
 public:
  // `on_done` is called on a study thread when a request's results are ready to take(); the
  // owner uses it to schedule take() on its own thread. `threads` = 0: one fewer than the cores
  // (the live simulation thread and the view keep one), at least one.
  explicit StudyRun(std::function<void()> on_done, unsigned threads = 0);
  ~StudyRun();  // cancels the run in flight and joins the threads
  StudyRun(const StudyRun&) = delete;
  StudyRun& operator=(const StudyRun&) = delete;

  void start(std::vector<Variant> variants);
  // The results of the newest finished request (one per variant, in order), once.
  std::optional<std::vector<RunResult>> take() { return done_.take(); }

 private:
  struct Request;
  void work();
  void finish(const std::shared_ptr<Request>& request);

  std::function<void()> on_done_;
  Mailbox<std::vector<RunResult>> done_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<Request> current_;  // guarded by mutex_
  bool stop_ = false;                 // guarded by mutex_
  std::vector<std::thread> threads_;  // last: start after every member above exists
};

}  // namespace vsa::workbench
