#pragma once
// Helpers for the widget tests: short scenarios and waiting on the event loop.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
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

}  // namespace vsa::test
