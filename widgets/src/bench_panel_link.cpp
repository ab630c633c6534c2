// BenchPanel: connecting, arming, e-stop, live gains, logging and the polling of the loop.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <utility>

#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/bench_text.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/reference_panel.hpp"
#include "vsa/widgets/scenario_edit.hpp"

namespace vsa::widgets {

namespace {
BenchLinkKind kind_of(const QComboBox* link) {
  const QVariantList d = link->currentData().toList();
  return d.isEmpty() ? BenchLinkKind::kVirtualRig : static_cast<BenchLinkKind>(d[0].toInt());
}

}  // namespace

BenchPanel::~BenchPanel() {
  qApp->removeEventFilter(this);
  poll_timer_.stop();
  if (conn_) conn_->shutdown("window closed");  // zero torque to the rig before we go
  for (QFutureWatcher<void>* w : watchers_) w->waitForFinished();
}

void BenchPanel::setScenario(const Scenario& s) {
  scenario_ = s;
  if (scenario_.controller.type == ControllerType::kNone) {
    scenario_.controller = defaultScenario().controller;
  }
  controller_->setScenario(scenario_);
  reference_->setScenario(scenario_);
  pushGains();
  if (conn_) conn_->loop().set_reference(scenario_.reference);
}

BenchLinkOptions BenchPanel::linkOptions() const {
  BenchLinkOptions o;
  o.kind = kind_of(link_);
  if (o.kind == BenchLinkKind::kSerial) {
    o.kind = static_cast<BenchLinkKind>(framing_->currentData().toInt());
  }
  const QVariantList d = link_->currentData().toList();
  if (d.size() > 1) o.device = d[1].toString().toStdString();
  o.virtual_slcan = d.size() > 2 && d[2].toBool();
  o.baud = baud_->currentText().toUInt();
  o.can_bitrate = can_bitrate_->currentText().toUInt();
  o.lockstep = lockstep_->isChecked();
  hw::BenchConfig& c = o.config;
  c.telemetry_rate_hz = static_cast<unsigned>(rate_->value());
  c.watchdog_periods = watchdog_->value();
  c.limits.torque_Nm = torque_limit_->value();
  c.limits.angle_rad = angle_limit_->value();
  c.limits.velocity_rad_s = velocity_limit_->value();
  c.allow_unverified_gains = unverified_gains_->isChecked();
  c.reference = scenario_.reference;
  c.model = controller_model(scenario_);
  return o;
}

bool BenchPanel::connectLink() {
  if (conn_ || disconnecting()) return false;
  Scenario sc = scenario_;
  sc.controller.torque_limit_Nm = torque_limit_->value();
  try {
    conn_ = std::make_shared<BenchConnection>(sc, linkOptions());
  } catch (const std::exception& e) {
    showBanner(tr("Could not connect: %1").arg(QString::fromUtf8(e.what())), true);
    emit alarm(bannerText());
    return false;
  }
  showBanner(QString(), false);
  plot_->removeSeries(SeriesRole::kReference);  // a replayed log's simulation
  window_.clear();
  plot_->setSeriesData(series_, {});
  plot_->setTimeRange(0.0, kWindowS);
  rig_t0_ = 0.0;
  samples_received_ = 0;
  last_sample_ = {};
  poll_timer_.start();
  if (log_->isChecked()) setLogging(true);
  poll();
  return true;
}

bool BenchPanel::connectAndArm() {
  arm_when_ready_ = connectLink();
  return arm_when_ready_;
}

void BenchPanel::disconnectLink() {
  arm_when_ready_ = false;
  if (!conn_) return;
  poll();  // the last samples and the state before the stop
  // The log is closed after the loop has stopped (complete statistics), with the state it was in.
  const QString outcome = QStringLiteral("disconnected while %1, last disarm: %2")
                              .arg(QString::fromStdString(hw::to_string(status_.state)),
                                   QString::fromStdString(hw::to_string(status_.reason)));
  if (conn_->logging()) {
    log_label_->setText(
        tr("Log closed at Disconnect: %1 (+ .json)").arg(QString::fromStdString(conn_->logPath())));
  }
  startTeardown(std::exchange(conn_, nullptr), outcome);
  poll_timer_.stop();
  state_ = hw::BenchState::kStopped;
  status_.state = state_;
  updateStatus(status_);
  emit stateChanged(state_);
}

void BenchPanel::runOffThread(std::function<void()> job, std::function<void()> done) {
  ++teardowns_;
  auto* watcher = new QFutureWatcher<void>(this);
  watchers_.push_back(watcher);
  connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher, done] {
    watchers_.erase(std::remove(watchers_.begin(), watchers_.end(), watcher), watchers_.end());
    watcher->deleteLater();
    --teardowns_;
    if (done) done();
    updateStatus(status_);
  });
  watcher->setFuture(QtConcurrent::run(std::move(job)));
  updateEnabled();
}

void BenchPanel::startTeardown(std::shared_ptr<BenchConnection> conn, const QString& outcome) {
  // BenchLoop::stop() joins its thread (after sending zero torque and disable): off the GUI
  // thread, so a stuck port can never freeze the window.
  runOffThread([conn, why = outcome.toStdString()] { conn->shutdown(why); }, {});
}

bool BenchPanel::arm() {
  if (!conn_) return false;
  pushGains();
  const bool ok = conn_->loop().arm();
  if (ok) {
    showBanner(QString(), false);
  } else {
    const hw::BenchStatus st = conn_->loop().status();
    if (st.gains == hw::GainCheckState::kFailed) {
      // The host simulated these gains at the rig's rate and refused them: say why.
      showBanner(tr("Cannot arm: %1").arg(QString::fromStdString(st.gains_verdict)), true);
    } else {
      showBanner(tr("Cannot arm while %1").arg(bench_state_text(conn_->loop().state())), true);
    }
  }
  return ok;
}

void BenchPanel::disarm() {
  if (conn_) conn_->loop().disarm();
}

void BenchPanel::estop() {
  ++estops_;
  if (!conn_) {
    showBanner(tr("E-STOP: no rig connected"), true);
    return;
  }
  conn_->loop().estop();  // posted to the loop's thread: zero torque at once, latched
  showBanner(tr("E-STOP: zero torque, rig disarmed. Clear E-STOP to arm again."), true);
}

void BenchPanel::clearEstop() {
  if (!conn_) return;
  conn_->loop().clear_estop();
  showBanner(QString(), false);
}

bool BenchPanel::eventFilter(QObject* watched, QEvent* event) {
  // The window saves its layout when it closes: with the docks this panel hid shown again.
  if (event->type() == QEvent::Close && watched == window()) restoreDocks();
  if (event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if ((key->key() == Qt::Key_Escape || key->key() == Qt::Key_F1) && !key->isAutoRepeat() &&
        conn_ != nullptr && watched->isWidgetType()) {
      estop();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

void BenchPanel::onControllerEdit(const ScenarioEdit& edit) {
  edit.apply(scenario_);
  pushGains();
}

void BenchPanel::onReferenceEdit(const ScenarioEdit& edit) {
  edit.apply(scenario_);
  if (conn_) conn_->loop().set_reference(scenario_.reference);
}

void BenchPanel::pushGains() {
  if (!conn_) return;
  ControllerGains g = scenario_.controller;
  g.torque_limit_Nm = torque_limit_->value();
  conn_->loop().set_gains(g);  // latest value wins; rejected gains come back in the status
}

bool BenchPanel::setLogging(bool on) {
  const QSignalBlocker block(log_);
  if (!on) {
    log_->setChecked(false);
    retireLog(tr("log turned off"));
    return true;
  }
  log_->setChecked(true);
  if (!conn_) {
    log_label_->setText(tr("Logging starts at Connect."));
    return false;
  }
  if (conn_->logging()) return true;
  const QString path = log_path_->text().trimmed();
  if (path.isEmpty()) {
    log_->setChecked(false);
    showBanner(tr("Log: choose a file first"), true);
    return false;
  }
  try {
    Scenario logged = scenario_;  // as it runs: with the torque limit of the panel
    logged.controller.torque_limit_Nm = torque_limit_->value();
    conn_->startLog(path.toStdString(), {{"scenario", to_json(logged)},
                                         {"limits",
                                          {{"torque_Nm", torque_limit_->value()},
                                           {"angle_rad", angle_limit_->value()},
                                           {"velocity_rad_s", velocity_limit_->value()}}},
                                         {"watchdog_periods", watchdog_->value()},
                                         {"allow_unverified_gains", unverified_gains_->isChecked()},
                                         {"gains", conn_->loop().status().gains_verdict}});
  } catch (const std::exception& e) {
    log_->setChecked(false);
    showBanner(tr("Log: %1").arg(QString::fromUtf8(e.what())), true);
    return false;
  }
  log_error_shown_ = false;
  log_label_->setText(tr("Logging to %1").arg(path));
  updateEnabled();
  return true;
}

void BenchPanel::retireLog(const QString& outcome) {
  if (!conn_ || !conn_->logging()) return;
  const QString path = QString::fromStdString(conn_->logPath());
  // Closing drains the writer thread and rewrites the sidecar: on a worker thread, which keeps the
  // connection alive until it has finished.
  std::shared_ptr<hw::CsvLogger> log(conn_->takeLog());
  runOffThread([conn = conn_, log, why = outcome.toStdString()] { conn->closeLog(*log, why); },
               [this, path] { log_label_->setText(tr("Log closed: %1 (+ .json)").arg(path)); });
}

}  // namespace vsa::widgets
