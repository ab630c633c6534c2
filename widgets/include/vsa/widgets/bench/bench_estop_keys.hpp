#pragma once
// The E-STOP keys, Esc and F1, anywhere in the application (an application-wide event filter):
// while a link is live a key press e-stops and is consumed; otherwise the keys do what they
// always do.
#include <QObject>
#include <functional>

namespace vsa::widgets {

class BenchEStopKeys : public QObject {
  Q_OBJECT

 public:
  // Installs itself on qApp (removed when destroyed).
  BenchEStopKeys(std::function<bool()> live, std::function<void()> estop);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::function<bool()> live_;
  std::function<void()> estop_;
};

}  // namespace vsa::widgets
