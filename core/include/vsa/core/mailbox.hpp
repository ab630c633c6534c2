#pragma once
// A latest-value mailbox: the writer replaces the value, the reader takes the newest one. Used for
// live tuning (a slider dragged fast posts many scenarios; the simulation applies only the last)
// and the bench loop's gains and reference (read once per control cycle).
#include <atomic>
#include <mutex>
#include <optional>
#include <utility>

namespace vsa {

template <class T>
class Mailbox {
 public:
  void post(T value) {
    std::lock_guard lock(mutex_);
    value_ = std::move(value);
    full_.store(true, std::memory_order_release);
  }

  // The newest posted value, once; nullopt when nothing was posted since the last take.
  // The check without the lock keeps the reader's fast path lock-free.
  std::optional<T> take() {
    if (!full_.load(std::memory_order_acquire)) return std::nullopt;
    std::lock_guard lock(mutex_);
    full_.store(false, std::memory_order_relaxed);
    return std::exchange(value_, std::nullopt);
  }

 private:
  std::mutex mutex_;
  std::optional<T> value_;
  std::atomic<bool> full_{false};
};

}  // namespace vsa
