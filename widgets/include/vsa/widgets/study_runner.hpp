#pragma once
// Re-simulates every variant of a study in the background (one pool task per variant). A new
// request cancels the one in flight; finished() only ever reports the newest request.
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa::widgets {

struct RunResult {
  QString label;
  std::vector<Sample> samples;
  QString error;  // empty when the run completed
  // vsa::summarize of the run, made where the run was (on a pool thread for a study), so that
  // the GUI thread does not scan the samples again; null when not made.
  nlohmann::json summary = nullptr;
};

class StudyRunner : public QObject {
  Q_OBJECT

 public:
  explicit StudyRunner(QObject* parent = nullptr);
  ~StudyRunner() override;

  void start(const std::vector<Variant>& variants);
  bool busy() const { return watcher_.isRunning(); }
  // Milliseconds the last completed request took.
  double lastDurationMs() const { return last_ms_; }

 signals:
  void finished(const std::vector<vsa::widgets::RunResult>& results);

 private:
  void launch();

  QThreadPool pool_;
  QFutureWatcher<RunResult> watcher_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::vector<Variant> running_, pending_;
  bool has_pending_ = false;
  qint64 started_ms_ = 0;
  double last_ms_ = 0.0;
};

}  // namespace vsa::widgets
