#include "vsa/widgets/bench_log_sink.hpp"

#include <thread>

namespace vsa::widgets {

bool BenchLogSink::push(const hw::BenchSample& s) {
  // seq_cst on both sides: if quiesce() sees busy_ false after detach() stored nullptr, any later
  // push loads the new target (nullptr), never the detached logger.
  busy_.store(true);
  hw::CsvLogger* logger = target_.load();
  bool ok = true;
  if (logger != nullptr) {
    ok = logger->push(s);
    pushed_.fetch_add(1, std::memory_order_relaxed);
  }
  busy_.store(false);
  return ok;
}

void BenchLogSink::attach(hw::CsvLogger* logger) {
  target_.store(logger);
}

hw::CsvLogger* BenchLogSink::detach() {
  return target_.exchange(nullptr);
}

void BenchLogSink::quiesce() const {
  while (busy_.load()) std::this_thread::yield();
}

}  // namespace vsa::widgets
