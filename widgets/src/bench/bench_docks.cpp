#include "vsa/widgets/bench/bench_docks.hpp"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>

namespace vsa::widgets {

BenchDocks::BenchDocks(QWidget* panel) : QObject(panel), panel_(panel) {
  panel_->installEventFilter(this);
}

bool BenchDocks::eventFilter(QObject* watched, QEvent* event) {
  // Spontaneous show and hide events are the window's (minimised, restored), not the tab's.
  if (watched == panel_ && !event->spontaneous()) {
    if (event->type() == QEvent::Show) hideDocks();
    if (event->type() == QEvent::Hide) restoreDocks();
  }
  if (watched == window_.data() && event->type() == QEvent::Close) restoreDocks();
  return QObject::eventFilter(watched, event);
}

void BenchDocks::hideDocks() {
  auto* main = qobject_cast<QMainWindow*>(panel_->window());
  if (main == nullptr || !hidden_.empty()) return;
  for (QDockWidget* dock : main->findChildren<QDockWidget*>()) {
    if (dock->isVisible() && !panel_->isAncestorOf(dock)) {
      hidden_.emplace_back(dock);
      dock->hide();
    }
  }
  window_ = main;
  main->installEventFilter(this);
}

void BenchDocks::restoreDocks() {
  for (const QPointer<QDockWidget>& dock : hidden_) {
    if (dock) dock->show();
  }
  hidden_.clear();
  if (window_) window_->removeEventFilter(this);
  window_ = nullptr;
}

}  // namespace vsa::widgets
