#include "machine.hpp"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <thread>
#include <vector>

#include "vsa/hardware/transport.hpp"

namespace vsa::hwbench {

CpuTimes cpu_times() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double busy = 0, idle = 0, iowait = 0, steal = 0;
  in >> cpu;
  for (int i = 0; i < 3; ++i) in >> busy;  // user, nice, system
  in >> idle >> iowait;
  for (int i = 0; i < 2; ++i) in >> busy;  // irq, softirq
  in >> steal;
  const double tick = 1.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  return {(idle + iowait) * tick, steal * tick};
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return s(u.ru_utime) + s(u.ru_stime);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one;
}

namespace {
long long now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec;
}
}  // namespace

WakeStats bare_loop(unsigned rate, double seconds, int rt) {
  WakeStats w;
  std::vector<double> late_us;
  std::thread th([&] {
    hw::set_realtime_priority(rt);
    const long long period = 1'000'000'000LL / std::max(1u, rate);
    const long long end = now_ns() + static_cast<long long>(seconds * 1e9);
    late_us.reserve(static_cast<std::size_t>(seconds * rate) + 1);
    for (long long next = now_ns() + period; next < end; next += period) {
      const timespec d{static_cast<time_t>(next / 1'000'000'000LL),
                       static_cast<long>(next % 1'000'000'000LL)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &d, nullptr);
      const long long late = now_ns() - next;
      late_us.push_back(static_cast<double>(late) * 1e-3);
      if (late > period / 2) {
        const long long skipped = (late - period / 2) / period + 1;
        w.skipped += static_cast<std::uint64_t>(skipped);
        next += skipped * period;
      }
    }
  });
  th.join();
  w.wakes = late_us.size();
  if (late_us.empty()) return w;
  w.late_200 = static_cast<std::uint64_t>(
      std::count_if(late_us.begin(), late_us.end(), [](double v) { return v > 200.0; }));
  std::sort(late_us.begin(), late_us.end());
  auto q = [&](double p) { return late_us[static_cast<std::size_t>(p * (late_us.size() - 1))]; };
  w.p50 = q(0.50);
  w.p99 = q(0.99);
  w.max = late_us.back();
  return w;
}

}  // namespace vsa::hwbench
