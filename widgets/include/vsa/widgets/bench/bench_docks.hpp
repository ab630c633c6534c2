#pragma once
// Room for the bench plots: while the bench panel is shown as a tab of a QMainWindow, the window's
// (simulation) docks step aside; they come back when another tab is picked, and before the window
// closes (it saves its layout then, which must have them shown). They come back exactly as the user
// left them: the same docks, the same tab in front of each group, the same sizes.
#include <QByteArray>
#include <QObject>
#include <QPointer>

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
  QByteArray layout_;             // its saveState() from before they were hidden
};

}  // namespace vsa::widgets
