#pragma once
// Waiting on a change of state in the hardware tests: polls pred() every millisecond, for at most
// `cap` of wall time (generous: a failure bound only, the machine may be loaded).
#include <chrono>
#include <thread>

namespace vsa::test {

template <class P>
bool eventually(P pred, std::chrono::milliseconds cap = std::chrono::milliseconds(5000)) {
  const auto end = std::chrono::steady_clock::now() + cap;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace vsa::test
