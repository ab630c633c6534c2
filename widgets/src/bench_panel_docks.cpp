// BenchPanel: room for the bench plots — the main window's simulation docks step aside while the
// Bench tab is shown.
#include <QDockWidget>
#include <QMainWindow>
#include <QShowEvent>

#include "vsa/widgets/bench_panel.hpp"

namespace vsa::widgets {

void BenchPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (event->spontaneous()) return;  // the window was restored, not the tab picked
  auto* main = qobject_cast<QMainWindow*>(window());
  if (main == nullptr || !hidden_docks_.empty()) return;
  for (QDockWidget* dock : main->findChildren<QDockWidget*>()) {
    if (dock->isVisible() && !isAncestorOf(dock)) {
      hidden_docks_.emplace_back(dock);
      dock->hide();
    }
  }
}

void BenchPanel::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  if (!event->spontaneous()) restoreDocks();
}

void BenchPanel::restoreDocks() {
  for (const QPointer<QDockWidget>& dock : hidden_docks_) {
    if (dock) dock->show();
  }
  hidden_docks_.clear();
}

}  // namespace vsa::widgets
