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

  // The live run is back at t = 0 with an output sample every `output_dt_s`: the time shows
  // enough digits for one sample (a Step press moves it), and what described the previous run
  // goes: the read-out and a red error (a new message replaces anything else anyway).
  void restartLive(double output_dt_s);
  // The plots changed under the cursor (another study, new results, another tab).
  void clearReadout();
  // A red error goes once the user has acted on the run it was about (Run, Step, Reset).
  void clearError();

  const QString& message() const { return text_; }
  bool showsError() const { return error_; }

 private:
  QLabel* message_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* time_ = nullptr;
  QString text_;
  bool error_ = false;
  int time_decimals_ = 3;
};

}  // namespace vsa::widgets
