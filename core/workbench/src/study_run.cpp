#include "vsa/workbench/study_run.hpp"

#include <algorithm>
#include <exception>

#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa::workbench {

namespace {
RunResult simulate(const Variant& v, const std::atomic<bool>& cancel) {
  RunResult r;
  r.label = v.label;
  try {
    Simulation sim(v.scenario);
    // Summarised as the samples stream into the store: an every-step run is never held whole.
    RunSummary summary(v.scenario);
    const auto keep = [&](const Sample& s) {
      r.samples.append(s);
      summary.add(s);
    };
    keep(sim.current());
    while (!sim.finished()) {
      if (cancel.load(std::memory_order_relaxed)) {
        r.error = "cancelled";
        return r;
      }
      keep(sim.advance());
    }
    r.summary = summary.result();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}
}  // namespace

struct StudyRun::Request {
  std::vector<Variant> variants;
  std::vector<RunResult> results;
  std::size_t next = 0;       // the next variant to claim; guarded by StudyRun::mutex_
  std::size_t remaining = 0;  // variants not finished yet; guarded by StudyRun::mutex_
  std::atomic<bool> cancel{false};
};

StudyRun::StudyRun(std::function<void()> on_done, unsigned threads) : on_done_(std::move(on_done)) {
  if (threads == 0) threads = std::max(2u, std::thread::hardware_concurrency()) - 1;
  for (unsigned i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

StudyRun::~StudyRun() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    if (current_) current_->cancel.store(true);
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void StudyRun::start(std::vector<Variant> variants) {
  auto request = std::make_shared<Request>();
  request->results.resize(variants.size());
  request->remaining = variants.size();
  request->variants = std::move(variants);
  {
    std::lock_guard lock(mutex_);
    if (current_) current_->cancel.store(true);  // its variants in progress stop at the next step
    current_ = request;
  }
  if (request->variants.empty()) {
    finish(request);
    return;
  }
  wake_.notify_all();
}

void StudyRun::work() {
  for (;;) {
    std::shared_ptr<Request> request;
    std::size_t index = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] {
        return stop_ || (current_ && current_->next < current_->variants.size());
      });
      if (stop_) return;
      request = current_;
      index = request->next++;
    }
    RunResult r = simulate(request->variants[index], request->cancel);
    bool last = false;
    {
      std::lock_guard lock(mutex_);
      request->results[index] = std::move(r);
      last = --request->remaining == 0;
    }
    if (last) finish(request);
  }
}

void StudyRun::finish(const std::shared_ptr<Request>& request) {
  {
    // Posted under the lock: a start() that has replaced this request has not returned yet, so
    // its caller never takes results older than the variants it asked for.
    std::lock_guard lock(mutex_);
    if (request != current_) return;  // a newer request replaced it
    current_.reset();
    done_.post(std::move(request->results));
  }
  if (on_done_) on_done_();
}

}  // namespace vsa::workbench
