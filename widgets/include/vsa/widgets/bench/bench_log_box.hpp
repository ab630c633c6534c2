#pragma once
// The bench panel's "Log" tab and the log's lifecycle: every cycle to a CSV + JSON sidecar while a
// link is live (started at Connect when ticked, or later; closed on a worker when turned off or at
// Disconnect), a log that fails mid-run reported once, and the button that opens a log for replay.
#include <QWidget>

#include "vsa/core/scenario.hpp"

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace vsa::widgets {

class BenchSession;

class BenchLogBox : public QWidget {
  Q_OBJECT

 public:
  explicit BenchLogBox(BenchSession& session, QWidget* parent = nullptr);

  // On: logs to the chosen file with `running` (the scenario as it runs) in the sidecar; needs a
  // live link (else it starts at Connect). Off: closes the log on a worker. False, with the
  // reason through problem(), when it cannot start.
  bool setLogging(bool on, const Scenario& running);
  bool wanted() const;  // ticked: starts at Connect
  // The link is closing and its log with it: says where the log is and `why` it closed ("at
  // Disconnect", or that the link never ran).
  void noteClose(const QString& why);
  // Polled: a log that stopped writing (a full disk) is reported once, the run goes on.
  void checkFailure();
  void showText(const QString& text);
  void setIdle(bool idle);  // no link live or closing: a log may be opened for replay

  QCheckBox* logBox() const { return log_; }
  QLineEdit* logPath() const { return path_; }

 signals:
  void toggledByUser(bool on);
  void openRequested(const QString& csv);
  void problem(const QString& text);  // for the alarm banner

 private:
  void updatePathEnabled();

  BenchSession& session_;
  QCheckBox* log_ = nullptr;
  QLineEdit* path_ = nullptr;
  QPushButton* browse_ = nullptr;
  QPushButton* open_ = nullptr;
  QLabel* label_ = nullptr;
  bool error_shown_ = false;  // the current log's failure has been reported
};

}  // namespace vsa::widgets
