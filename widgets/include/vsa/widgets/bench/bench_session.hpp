#pragma once
// The bench panel's link holder: the live hw::BenchConnection, if any, and every blocking step of
// ending one (joining the loop, closing a log) on a worker thread, so that the GUI thread never
// waits for the rig. "Closing" lasts until those jobs have finished; a new link waits for it.
#include <QFutureWatcher>
#include <QObject>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench_connection.hpp"

namespace vsa::widgets {

class BenchSession : public QObject {
  Q_OBJECT

 public:
  explicit BenchSession(QObject* parent = nullptr);
  // A live link is shut down (zero torque) at once, then the jobs in flight are waited for.
  ~BenchSession() override;

  // Opens a connection, not yet started: what must see every cycle (the log) attaches first.
  // Throws what hw::BenchConnection throws.
  void open(const Scenario& scenario, const hw::BenchLinkOptions& options);
  // Starts the opened connection's loop (or on-rig session).
  void start();
  // Hands the connection to a worker that shuts it down with `outcome` in the log's sidecar.
  void close(const std::string& outcome);
  // Detaches the log (if one is open) and closes it on a worker; `done` runs on the GUI thread.
  void closeLog(const std::string& outcome, std::function<void()> done);

  // On-rig links: uploads `gains` on a worker (OnRigSession::upload_gains blocks up to its Ack
  // timeout); `done` gets the rig's answer on the GUI thread. One at a time: false while one is
  // in flight, or with no on-rig link.
  bool uploadGains(const ControllerGains& gains, std::function<void(const hw::OnRigAck&)> done);
  bool uploading() const { return upload_ != nullptr; }

  hw::BenchConnection* connection() const { return conn_.get(); }
  bool live() const { return conn_ != nullptr; }
  bool closing() const { return jobs_ > 0; }

 signals:
  void jobsChanged();  // a worker started or finished: closing() may have changed

 private:
  void runOffThread(std::function<void()> job, std::function<void()> done);

  // Shared with the workers that shut a connection down or close its log.
  std::shared_ptr<hw::BenchConnection> conn_;
  int jobs_ = 0;  // worker jobs still running
  std::vector<QFutureWatcher<void>*> watchers_;
  QFutureWatcher<hw::OnRigAck>* upload_ = nullptr;  // the gain upload in flight
};

}  // namespace vsa::widgets
