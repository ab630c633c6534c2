#pragma once
// The machine's own timing, measured without the bench loop, the rig or the pty: what a bare
// SCHED_FIFO periodic thread gets, and the CPU time the kernel accounts (steal = the hypervisor).
#include <cstdint>
#include <string>

namespace vsa::hwbench {

struct CpuTimes {
  // All CPUs: idle + iowait, timed at idle entry and exit (the busy fields are only sampled at
  // the scheduler tick and miss short wake-ups), and steal: runnable but not run by the
  // hypervisor, as far as the guest is told.
  double idle_s = 0.0;
  double steal_s = 0.0;
};
CpuTimes cpu_times();        // from /proc/stat
double process_cpu_s();      // this process, user + system
std::string load_average();  // the 1-minute load average, from /proc/loadavg

struct WakeStats {
  std::uint64_t wakes = 0;
  std::uint64_t skipped = 0;               // periods skipped: the wake-up came > ½ period late
  std::uint64_t late_200 = 0;              // wake-ups more than 200 µs late
  double p50 = 0.0, p99 = 0.0, max = 0.0;  // µs, wake-up lateness
};
// A thread at SCHED_FIFO `rt` (0 = normal) sleeping with clock_nanosleep(TIMER_ABSTIME) to the
// deadlines of a `rate` grid for `seconds`; a deadline passed by more than half a period is
// skipped, as the virtual rig does.
WakeStats bare_loop(unsigned rate, double seconds, int rt);

}  // namespace vsa::hwbench
