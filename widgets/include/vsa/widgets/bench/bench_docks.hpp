#pragma once
// Room for the bench plots: while the bench panel is shown as a tab of a QMainWindow, the window's
// (simulation) docks step aside; they come back when another tab is picked, and before the window
// closes (it saves its layout then, which must have them shown).
#include <QObject>
#include <QPointer>
#include <vector>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace vsa::widgets {

class BenchDocks : public QObject {
  Q_OBJECT

 public:
  // Watches `panel`'s show and hide events; a child of it.
  explicit BenchDocks(QWidget* panel);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void hideDocks();
  void restoreDocks();

  QWidget* panel_;
  QPointer<QMainWindow> window_;  // the window whose docks are hidden, watched for Close
  std::vector<QPointer<QDockWidget>> hidden_;
};

}  // namespace vsa::widgets
