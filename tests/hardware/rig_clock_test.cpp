// The host's reading of the rig's clock (RigClock): an hour of 1 kHz stamps across the 32-bit
// wrap reads each frame's time exactly (whole µs, not a running sum of dt that drifts), so the
// law's time since the arm is the same number whatever the rig's clock read at the arm.
#include <gtest/gtest.h>

#include <cstdint>

#include "vsa/hardware/telemetry_check.hpp"

namespace vsa::hw {
namespace {

TEST(RigClock, AnHourOfFramesReadsEachStampExactlyAcrossTheWrap) {
  RigClock clock(0.5);
  const std::uint32_t start = 0xFFFFFFFFu - 1'234'567u;  // wraps after 1.2 s
  const std::int64_t frames = 3'600'000;                 // an hour at 1 kHz
  RigClock::Result r;
  for (std::int64_t k = 0; k <= frames; ++k) {
    const std::int64_t us = static_cast<std::int64_t>(start) + 1000 * k;
    const double host_s = 0.01 + static_cast<double>(us) * 1e-6;  // latency 10 ms, no drift
    r = clock.accept(host_s, static_cast<std::uint32_t>(us));
    ASSERT_EQ(r.verdict, RigClock::Verdict::kOk) << "frame " << k << ": " << r.text;
    ASSERT_EQ(r.rig_time_us, us) << "frame " << k;
  }
  // The last frame's time is its stamp's, to the last bit: 3.6 M additions of 1 ms would be off.
  const std::int64_t last_us = static_cast<std::int64_t>(start) + 1000 * frames;
  EXPECT_EQ(r.rig_time_s, static_cast<double>(last_us) * 1e-6);
  EXPECT_EQ(r.dt_s, 1e-3);
}

TEST(RigClock, TheTimeBetweenTwoFramesIsTheSameWhereverTheClockStarted) {
  // Two rigs, one of whose clocks read 17 ms at the arm and the other's 5.3 s: 2.5 s later both
  // laws are at the same t, bit for bit.
  for (const std::uint32_t arm_us : {17'000u, 5'300'000u}) {
    RigClock clock(0.5);
    RigClock::Result at_arm, later;
    for (std::uint32_t k = 0; k <= 2500; ++k) {
      const std::uint32_t us = arm_us + 1000u * k;
      const RigClock::Result r = clock.accept(0.002 + us * 1e-6, us);
      if (k == 0) at_arm = r;
      later = r;
    }
    EXPECT_EQ(static_cast<double>(later.rig_time_us - at_arm.rig_time_us) * 1e-6, 2.5)
        << "arm at " << arm_us << " µs";
  }
}

}  // namespace
}  // namespace vsa::hw
