#include "vsa/hardware/bench_log_sink.hpp"

#include <thread>

namespace vsa::hw {

bool BenchLogSink::push(const BenchSample& s) {
  // seq_cst on both sides: if quiesce() sees busy_ false after detach() stored nullptr, any later
  // push loads the new target (nullptr), never the detached logger.
  busy_.store(true);
  CsvLogger* logger = target_.load();
  bool ok = true;
  if (logger != nullptr) {
    ok = logger->push(s);
    pushed_.fetch_add(1, std::memory_order_relaxed);
  }
  busy_.store(false);
  return ok;
}

void BenchLogSink::attach(CsvLogger* logger) {
  target_.store(logger);
}

CsvLogger* BenchLogSink::detach() {
  return target_.exchange(nullptr);
}

void BenchLogSink::quiesce() const {
  while (busy_.load()) std::this_thread::yield();
}

}  // namespace vsa::hw
