// The virtual rig on a machine too slow for it: a plant that costs more than a period per tick
// must not spiral (each late tick catching up ever more periods while the host gets a handful of
// frames a second and stop() waits behind the backlog); its clock falls behind instead, counted.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "vsa/hardware/virtual_rig.hpp"

using namespace std::chrono_literals;

namespace {

// Waits (at most `limit`) until the rig has sent `frames` telemetry frames; returns its status.
vsa::hw::RigStatus wait_for_frames(const vsa::hw::VirtualRig& rig, std::uint64_t frames,
                                   std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  vsa::hw::RigStatus s = rig.status();
  while (s.telemetry_sent < frames && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(10ms);
    s = rig.status();
  }
  return s;
}

}  // namespace

TEST(VirtualRigPacing, ARigSlowerThanRealTimeKeepsSendingAndItsClockFallsBehind) {
  vsa::hw::RigOptions o;
  o.stream_before_hello = true;  // frames without a host: the rig's own pace is what is measured
  o.h = 2e-8;                    // 50 000 RK4 steps per 1 ms period: several ms of work per tick
  vsa::hw::VirtualRigOnPty pty({}, o);
  // Catching up, the k-th late tick would run ~k× more periods than the one before: 30 frames
  // would take minutes. Not catching up, a frame per tick.
  const auto s = wait_for_frames(pty.rig(), 30, 60s);
  EXPECT_GE(s.telemetry_sent, 30u) << "rig time " << s.rig_time << " s";
  EXPECT_GT(s.periods_behind_real_time, 0u);
  // Its clock is the plant's time: behind the wall clock by about the periods it did not run.
  EXPECT_LT(s.rig_time, 0.5 * static_cast<double>(s.overruns) * 1e-3);
  pty.rig().stop();
  EXPECT_FALSE(pty.rig().status().running);
}
