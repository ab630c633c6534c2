#include "vsa/widgets/bench/bench_estop_keys.hpp"

#include <QApplication>
#include <QKeyEvent>
#include <utility>

namespace vsa::widgets {

BenchEStopKeys::BenchEStopKeys(std::function<bool()> live, std::function<void()> estop)
    : live_(std::move(live)), estop_(std::move(estop)) {
  qApp->installEventFilter(this);
}

bool BenchEStopKeys::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if ((key->key() == Qt::Key_Escape || key->key() == Qt::Key_F1) && !key->isAutoRepeat() &&
        watched->isWidgetType() && live_()) {
      estop_();
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace vsa::widgets
