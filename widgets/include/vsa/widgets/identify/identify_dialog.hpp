#pragma once
// "Identify…" (issue 15, item 4): fit chosen scenario keys to the finished live run or to a bench
// log / `vsa-sim run` CSV, show the estimates ± standard errors, the warnings, the NRMSE and the
// residuals, and apply the estimates to the model as one edit. The fit runs in a
// workbench::IdentifyJob on its own thread; a 50 ms timer polls it, so the dialog never blocks.
#include <QDialog>
#include <QString>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vsa/widgets/bench/bench_replay.hpp"
#include "vsa/workbench/identify_job.hpp"
#include "vsa/workbench/workbench.hpp"

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;

namespace vsa::widgets {

class IdentifyDialog : public QDialog {
  Q_OBJECT

 public:
  IdentifyDialog(workbench::Workbench& model, QWidget* parent);
  ~IdentifyDialog() override;  // a fit in flight is cancelled and waited for (one iteration)

  // The live run as the source again (its samples as they are now), and the keys' use.
  void showLiveRun();
  // The file as the source (a bench log or a run CSV); false with the reason shown in red.
  bool openLog(const QString& path);
  // The result shown in the table (empty before a fit finishes, after a failure or Cancel).
  const std::optional<IdentifyResult>& result() const { return result_; }
  // The table, NRMSE and warnings as tab-separated text (what Copy puts on the clipboard).
  QString resultText() const;

 signals:
  void fitDone();  // a fit ended: a result, a failure or a cancel is shown
  // The estimates were applied to the model: the values, for the bench replay's overlay
  // (load_bench_replay's `fitted`).
  void applied(const std::vector<vsa::widgets::FittedValue>& values);

 private:
  void buildKeys();
  void showKeysInUse();
  void chooseFile();
  void fit();
  void poll();
  void showResult(const IdentifyResult& r);
  void apply();
  void showMessage(const QString& text, bool error);
  void setFitting(bool on);
  std::optional<workbench::IdentifySource> source();

  workbench::Workbench& model_;
  std::optional<workbench::IdentifySource> file_;  // the opened log, when chosen
  std::unique_ptr<workbench::IdentifyJob> job_;
  std::optional<IdentifyResult> result_;
  QTimer* poll_ = nullptr;
  QComboBox* source_ = nullptr;
  std::vector<QCheckBox*> keys_;  // one per kIdentifiableKeys entry, in its order
  QCheckBox* velocities_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* cost_ = nullptr;
  QLabel* message_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* nrmse_ = nullptr;
  QCustomPlot* residuals_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* copy_ = nullptr;
};

}  // namespace vsa::widgets
