#include "vsa/widgets/bench/bench_session.hpp"

#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <utility>

namespace vsa::widgets {

BenchSession::BenchSession(QObject* parent) : QObject(parent) {}

BenchSession::~BenchSession() {
  if (conn_) conn_->shutdown("window closed");  // zero torque to the rig before we go
  for (QFutureWatcher<void>* w : watchers_) w->waitForFinished();
  if (upload_) upload_->waitForFinished();  // the stopped session answers it at once
}

void BenchSession::open(const Scenario& scenario, const hw::BenchLinkOptions& options) {
  conn_ = std::make_shared<hw::BenchConnection>(scenario, options);
}

void BenchSession::start() {
  if (conn_) conn_->start();
}

void BenchSession::close(const std::string& outcome) {
  if (!conn_) return;
  // BenchLoop::stop() joins its thread (after sending zero torque and disable): off the GUI
  // thread, so a stuck port can never freeze the window.
  runOffThread([conn = std::exchange(conn_, nullptr), outcome] { conn->shutdown(outcome); }, {});
}

void BenchSession::closeLog(const std::string& outcome, std::function<void()> done) {
  if (!conn_ || !conn_->logging()) return;
  // Closing drains the writer thread and rewrites the sidecar: on a worker, which keeps the
  // connection alive until it has finished.
  std::shared_ptr<hw::CsvLogger> log(conn_->take_log());
  runOffThread([conn = conn_, log, outcome] { conn->close_log(*log, outcome); }, std::move(done));
}

bool BenchSession::uploadGains(const ControllerGains& gains,
                               std::function<void(const hw::OnRigAck&)> done) {
  if (!conn_ || !conn_->on_rig() || upload_) return false;
  upload_ = new QFutureWatcher<hw::OnRigAck>(this);
  connect(upload_, &QFutureWatcher<hw::OnRigAck>::finished, this, [this, done] {
    const hw::OnRigAck ack = upload_->result();
    upload_->deleteLater();
    upload_ = nullptr;
    if (done) done(ack);
  });
  // The worker holds the connection: a disconnect meanwhile stops the session, which answers.
  upload_->setFuture(
      QtConcurrent::run([conn = conn_, gains] { return conn->session().upload_gains(gains); }));
  return true;
}

void BenchSession::runOffThread(std::function<void()> job, std::function<void()> done) {
  ++jobs_;
  auto* watcher = new QFutureWatcher<void>(this);
  watchers_.push_back(watcher);
  connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher, done] {
    watchers_.erase(std::remove(watchers_.begin(), watchers_.end(), watcher), watchers_.end());
    watcher->deleteLater();
    --jobs_;
    if (done) done();
    emit jobsChanged();
  });
  watcher->setFuture(QtConcurrent::run(std::move(job)));
  emit jobsChanged();
}

}  // namespace vsa::widgets
