#include "vsa/widgets/bench/bench_docks.hpp"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>

namespace vsa::widgets {

BenchDocks::BenchDocks(QWidget* panel) : QObject(panel), panel_(panel) {
  panel_->installEventFilter(this);
}

bool BenchDocks::eventFilter(QObject* watched, QEvent* event) {
  // Spontaneous show and hide events are the window's (minimised, restored), not the tab's. Nor
  // is a hide while the window itself goes (hidden or destroyed; a close restored already): the
  // window's layout may be half gone then.
  if (watched == panel_ && !event->spontaneous()) {
    if (event->type() == QEvent::Show) hideDocks();
    if (event->type() == QEvent::Hide && panel_->window()->isVisible()) restoreDocks();
  }
  // The type first: while the window is destroyed it still sends events here (ChildRemoved) when it
  // is no longer a QMainWindow, and window_.data() would downcast it (UBSan: "downcast of address
  // … which does not point to an object of type 'QMainWindow'"). A Close comes from a whole window.
  if (event->type() == QEvent::Close && watched == window_.data()) restoreDocks();
  return QObject::eventFilter(watched, event);
}

void BenchDocks::hideDocks() {
  auto* main = qobject_cast<QMainWindow*>(panel_->window());
  if (main == nullptr || window_ != nullptr) return;
  // The window's own record of its layout: which docks are shown, their order in each tab group,
  // the tab in front, sizes, floating ones. Showing hidden docks one by one again gets the tab in
  // front wrong (the last one shown comes to the front).
  layout_ = main->saveState();
  for (QDockWidget* dock : main->findChildren<QDockWidget*>()) {
    if (dock->isVisible() && !panel_->isAncestorOf(dock)) dock->hide();
  }
  window_ = main;
  main->installEventFilter(this);
}

void BenchDocks::restoreDocks() {
  if (window_ == nullptr) return;
  window_->restoreState(layout_);
  window_->removeEventFilter(this);
  window_ = nullptr;
  layout_.clear();
}

}  // namespace vsa::widgets
