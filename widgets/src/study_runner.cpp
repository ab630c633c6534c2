#include "vsa/widgets/study_runner.hpp"

#include <QDateTime>
#include <QThread>
#include <QtConcurrent/QtConcurrentMap>
#include <algorithm>
#include <exception>

#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa::widgets {

namespace {
RunResult simulate(const Variant& v, const std::atomic<bool>& cancel) {
  RunResult r;
  r.label = QString::fromStdString(v.label);
  try {
    Simulation sim(v.scenario);
    r.samples.push_back(sim.current());
    while (!sim.finished()) {
      if (cancel.load(std::memory_order_relaxed)) {
        r.error = QStringLiteral("cancelled");
        return r;
      }
      r.samples.push_back(sim.advance());
    }
    r.summary = summarize(v.scenario, r.samples);
  } catch (const std::exception& e) {
    r.error = QString::fromUtf8(e.what());
  }
  return r;
}
}  // namespace

StudyRunner::StudyRunner(QObject* parent) : QObject(parent) {
  // Leave one core to the live simulation thread and the GUI.
  pool_.setMaxThreadCount(std::max(1, QThread::idealThreadCount() - 1));
  connect(&watcher_, &QFutureWatcher<RunResult>::finished, this, [this] {
    if (has_pending_) {  // a newer request is waiting: this result is stale
      launch();
      return;
    }
    last_ms_ = static_cast<double>(QDateTime::currentMSecsSinceEpoch() - started_ms_);
    const QList<RunResult> list = watcher_.future().results();
    emit finished(std::vector<RunResult>(list.begin(), list.end()));
  });
}

StudyRunner::~StudyRunner() {
  if (cancel_) cancel_->store(true);
  watcher_.waitForFinished();
}

void StudyRunner::start(const std::vector<Variant>& variants) {
  pending_ = variants;
  has_pending_ = true;
  if (watcher_.isRunning()) {
    if (cancel_) cancel_->store(true);
    return;
  }
  launch();
}

void StudyRunner::launch() {
  has_pending_ = false;
  running_ = std::move(pending_);
  pending_.clear();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  started_ms_ = QDateTime::currentMSecsSinceEpoch();
  watcher_.setFuture(QtConcurrent::mapped(
      &pool_, running_, [cancel = cancel_](const Variant& v) { return simulate(v, *cancel); }));
}

}  // namespace vsa::widgets
