#pragma once
// Helpers for the widget tests: finding what the user sees, and waiting on the event loop.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QSize>
#include <QTest>
#include <QTimer>
#include <QWidget>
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

// Shows the window at `size` and makes it the active one: its shortcuts receive the keys a test
// sends only then. 1500 × 950 is the size the plot and window tests were written at; an invalid
// size (QSize()) keeps the window's own. Call it in ASSERT_NO_FATAL_FAILURE.
inline void show_active(QWidget& window, QSize size = {1500, 950}) {
  if (size.isValid()) window.resize(size);
  window.show();
  QApplication::setActiveWindow(&window);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
}

// What shorten() does to the live run's speed.
enum class LiveSpeed {
  kFastest,  // speed 0: as fast as it computes, so that the tests take seconds
  kKept,     // as it was: the tests that set their own, or wait on the study variants alone
};

// A short run: the duration reaches the live run and every study variant through the edit a
// panel makes. Call it in ASSERT_NO_FATAL_FAILURE where the test must not go on without it.
inline void shorten(workbench::Workbench& model, double duration_s,
                    LiveSpeed speed = LiveSpeed::kFastest) {
  ASSERT_TRUE(applied(
      model, {"duration", [duration_s](Scenario& s) { s.sim.duration = duration_s; }, true}));
  if (speed == LiveSpeed::kFastest) model.set_speed(0.0);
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

// Answers the next file dialog by typing `path` into its name field and accepting; records the
// folder it opened in.
inline void answer_file_dialog(QObject& owner, const QString& path, QString& opened_in) {
  auto* timer = new QTimer(&owner);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, path, &opened_in] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    timer->deleteLater();
    timer->stop();
    opened_in = dialog->directory().absolutePath();
    if (path.isEmpty()) {
      dialog->reject();
      return;
    }
    dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))->setText(path);
    static_cast<QDialog*>(dialog)->accept();
  });
  timer->start(20);
}

}  // namespace vsa::test
