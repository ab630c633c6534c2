#pragma once
// Waiting on the bench panel in the widget tests (shared by the bench test files).
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"

namespace vsa::test {

// A failure bound only: the machine may be loaded (2 cores shared with builds).
inline constexpr int kTimeoutMs = 10000;

// Disconnect, as the user's button does, and wait until the panel is done disconnecting.
inline void disconnect_and_wait(widgets::BenchPanel& p, int timeout_ms = kTimeoutMs) {
  p.disconnectLink();
  ASSERT_TRUE(wait_until([&] { return !p.disconnecting(); }, timeout_ms));
}

}  // namespace vsa::test
