#pragma once
// Helpers for the widget tests: short scenarios and waiting on the event loop.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <functional>

#include "vsa/core/scenario.hpp"

namespace vsa::test {

// A closed-loop scenario that runs in a few milliseconds (0.1 s of it takes about 15 ms).
inline Scenario short_closed_loop(double duration = 0.2) {
  Scenario s;
  s.name = "short";
  s.controller.type = ControllerType::kDobSmc;
  s.sim.dt = 1e-6;
  s.sim.output_dt = 1e-3;
  s.sim.duration = duration;
  return s;
}

// Processes events until pred() holds or timeout_ms passes; returns pred().
inline bool wait_until(const std::function<bool()>& pred, int timeout_ms = 5000) {
  QElapsedTimer timer;
  timer.start();
  bool ok = pred();
  while (!ok && timer.elapsed() < timeout_ms) {
    QTest::qWait(5);
    ok = pred();
  }
  return ok;
}

// Runs the event loop for duration_ms with a timer every tick_ms; returns the longest time
// between two of its ticks (ms): how long the GUI thread was unavailable.
inline qint64 worst_event_loop_gap_ms(int duration_ms, int tick_ms) {
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0, worst = 0;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    worst = std::max(worst, clock.elapsed() - last);
    last = clock.elapsed();
  });
  tick.start(tick_ms);
  QTest::qWait(duration_ms);
  return worst;
}

}  // namespace vsa::test
