#pragma once
// Helpers for the widget tests: finding what the user sees, and waiting on the event loop.
#include <QAction>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QTest>
#include <algorithm>
#include <functional>
#include <string>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/workbench.hpp"

namespace vsa::test {

// The window's widget of type T (named `name`, when given), found as a user finds it.
template <class T>
T* find(const QObject& window, const char* name = nullptr) {
  return name == nullptr ? window.findChild<T*>() : window.findChild<T*>(QString::fromLatin1(name));
}

// The message the status bar shows.
inline QString status_message(const QObject& window) {
  return find<QLabel>(window, "status.message")->text();
}
inline std::string status(const QObject& window) {
  return status_message(window).toStdString();
}

// Triggers a menu or toolbar action by its objectName, e.g. "action.run".
inline void trigger(const QObject& window, const char* action) {
  find<QAction>(window, action)->trigger();
}

// Applies an edit through the model, as a panel's edit arrives; true when applied.
inline bool applied(workbench::Workbench& model, const workbench::Edit& edit) {
  return model.apply_edit(edit).applied;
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
