#pragma once
// The status bar: the last message (errors in red), the plot read-out at the cursor and the live
// run's time.
#include <QObject>
#include <QString>

class QLabel;
class QStatusBar;

namespace vsa::widgets {

class StatusLine : public QObject {
  Q_OBJECT

 public:
  explicit StatusLine(QStatusBar* bar);

  void showMessage(const QString& text, bool error);
  void showReadout(const QString& text);
  void showTime(double t_s);

 private:
  QLabel* message_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* time_ = nullptr;
};

}  // namespace vsa::widgets
