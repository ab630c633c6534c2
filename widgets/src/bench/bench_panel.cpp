#include "vsa/widgets/bench/bench_panel.hpp"

#include <QComboBox>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "vsa/widgets/bench/bench_docks.hpp"
#include "vsa/widgets/bench/bench_replay.hpp"
#include "vsa/widgets/bench/bench_text.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {

Scenario BenchPanel::defaultScenario() {
  Scenario s;
  s.name = "bench";
  // Low stiffness: the paper's reference then needs ≈ 4.4 N·m (K = 100 needs ≈ 77 N·m, far above
  // a bench drive's limit).
  s.stiffness = StiffnessProfile::constant(5.0);
  s.controller = ControllerGains{};  // DOB-SMC
  // Table 2's k_p1 = 1500, k_p2 = 50 diverge in a 1 kHz sampled loop; a tenth of them is stable.
  s.controller.kp1 = 150.0;
  s.controller.kp2 = 5.0;
  return s;
}

BenchPanel::BenchPanel(QWidget* parent)
    : QWidget(parent),
      estop_keys_([this] { return session_.live(); }, [this] { estop(); }),
      scenario_(defaultScenario()) {
  link_ = new BenchLinkBox;
  status_box_ = new BenchStatusBox;
  limits_ = new BenchLimitsBox;
  log_ = new BenchLogBox(session_);
  controller_ = new ControllerPanel;
  reference_ = new ReferencePanel;
  auto* controls = new QWidget;
  auto* col = new QVBoxLayout(controls);
  col->addWidget(link_);
  col->addWidget(status_box_);
  auto* tabs = new QTabWidget;
  tabs->addTab(controller_, tr("Controller"));
  tabs->addTab(reference_, tr("Reference"));
  tabs->addTab(limits_, tr("Limits"));
  tabs->addTab(log_, tr("Log"));
  col->addWidget(tabs, 1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(controls);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(controls->sizeHint().width() + 24);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(scroll);
  split->addWidget(plot_.widget());
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
  new BenchDocks(this);

  // The law list has no "open loop" in bench mode: there is no input signal to play on a rig.
  controller_->setScenario(scenario_);
  reference_->setScenario(scenario_);
  if (const int none = controller_->type()->findData(static_cast<int>(ControllerType::kNone));
      none >= 0) {
    controller_->type()->removeItem(none);
  }
  connect(controller_, &ControllerPanel::edited, this, &BenchPanel::onControllerEdit);
  connect(reference_, &ReferencePanel::edited, this, &BenchPanel::onReferenceEdit);
  connect(link_, &BenchLinkBox::modeChanged, this, &BenchPanel::onModeChanged);
  connect(link_, &BenchLinkBox::connectClicked, this, [this] { connectLink(); });
  connect(link_, &BenchLinkBox::disconnectClicked, this, &BenchPanel::disconnectLink);
  connect(status_box_, &BenchStatusBox::estopPressed, this, &BenchPanel::estop);
  connect(status_box_, &BenchStatusBox::armClicked, this, [this] { arm(); });
  connect(status_box_, &BenchStatusBox::disarmClicked, this, &BenchPanel::disarm);
  connect(status_box_, &BenchStatusBox::clearEstopClicked, this, &BenchPanel::clearEstop);
  connect(limits_, &BenchLimitsBox::torqueLimitChanged, this, &BenchPanel::pushGains);
  connect(log_, &BenchLogBox::toggledByUser, this, [this](bool on) { setLogging(on); });
  connect(log_, &BenchLogBox::openRequested, this, &BenchPanel::openLog);
  connect(log_, &BenchLogBox::problem, this,
          [this](const QString& text) { showBanner(text, true); });
  connect(&session_, &BenchSession::jobsChanged, this, &BenchPanel::updateStatus);

  poll_timer_.setInterval(kPollIntervalMs);
  connect(&poll_timer_, &QTimer::timeout, this, &BenchPanel::poll);
  updateStatus();
}

BenchPanel::~BenchPanel() = default;  // session_ goes last: see its declaration

void BenchPanel::setScenario(const Scenario& s) {
  scenario_ = s;
  if (scenario_.controller.type == ControllerType::kNone) {
    scenario_.controller = defaultScenario().controller;
  }
  controller_->setScenario(scenario_);
  reference_->setScenario(scenario_);
  pushGains();
  if (connected() && !connection()->on_rig()) {
    connection()->loop().set_reference(scenario_.reference);
  }
}

Scenario BenchPanel::runningScenario() const {
  Scenario sc = scenario_;
  sc.controller.torque_limit_Nm = limits_->torqueLimitNm();
  return sc;
}

bool BenchPanel::connectLink() {
  if (connected() || disconnecting()) return false;
  const Scenario sc = runningScenario();
  hw::BenchLinkOptions options = link_->options();
  limits_->applyTo(options.config);
  options.config.reference = sc.reference;
  options.config.model = controller_model(sc);
  const auto refused = [this](const char* why) {
    showBanner(tr("Could not connect: %1").arg(QString::fromUtf8(why)), true);
    emit alarm(bannerText());
    return false;
  };
  try {
    session_.open(sc, options);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  // The log is attached before the loop starts, so that it holds every cycle of the link.
  if (log_->wanted()) setLogging(true);
  try {
    session_.start();  // opens the port
  } catch (const std::exception& e) {
    // A log already opened is closed saying why the link never ran.
    log_->noteClose(tr("with no rows, the link never ran (%1)").arg(QString::fromUtf8(e.what())));
    session_.close(std::string("could not connect: ") + e.what());
    return refused(e.what());
  }
  showBanner(QString(), false);
  on_rig_status_ = {};
  on_rig_estopped_ = false;
  gains_pending_ = false;  // the session uploads the gains it was opened with
  plot_.clear();
  poll_timer_.start();
  poll();
  return true;
}

bool BenchPanel::connectAndArm() {
  arm_when_ready_ = connectLink();
  return arm_when_ready_;
}

void BenchPanel::disconnectLink() {
  arm_when_ready_ = false;
  if (!connected()) return;
  poll();  // the last samples and the state before the stop
  // The log is closed after the loop has stopped (complete statistics), with the state it was in.
  const std::string outcome =
      connection()->on_rig()
          ? "disconnected while " + hw::to_string(on_rig_status_.state) +
                (on_rig_status_.reason.empty() ? std::string() : ", " + on_rig_status_.reason)
          : "disconnected while " + hw::to_string(status_.state) +
                ", last disarm: " + hw::to_string(status_.reason);
  log_->noteClose(tr("at Disconnect"));
  session_.close(outcome);
  poll_timer_.stop();
  state_ = hw::BenchState::kStopped;
  status_.state = state_;
  updateStatus();
  emit stateChanged(state_);
}

bool BenchPanel::arm() {
  if (!connected()) return false;
  if (connection()->on_rig()) {
    hw::OnRigSession& session = connection()->session();
    if (on_rig_estopped_) {
      showBanner(tr("Cannot arm: clear the E-STOP first"), true);
      return false;
    }
    if (!session.arm()) {
      showBanner(tr("Cannot arm while %1").arg(on_rig_state_text(session.state())), true);
      return false;
    }
    showBanner(QString(), false);
    return true;
  }
  pushGains();
  hw::BenchLoop& loop = connection()->loop();
  const bool ok = loop.arm();
  if (ok) {
    showBanner(QString(), false);
  } else if (const hw::BenchStatus st = loop.status(); st.gains == hw::GainCheckState::kFailed) {
    // The host simulated these gains at the rig's rate and refused them: say why.
    showBanner(tr("Cannot arm: %1").arg(QString::fromStdString(st.gains_verdict)), true);
  } else {
    showBanner(tr("Cannot arm while %1").arg(bench_state_text(loop.state())), true);
  }
  return ok;
}

void BenchPanel::disarm() {
  if (!connected()) return;
  if (connection()->on_rig()) {
    connection()->session().disarm();
  } else {
    connection()->loop().disarm();
  }
}

void BenchPanel::estop() {
  if (!connected()) {
    showBanner(tr("E-STOP: no rig connected"), true);
    return;
  }
  if (connection()->on_rig()) {
    // The rig's loop to zero torque (posted to the session's thread); the panel latches.
    on_rig_estopped_ = true;
    arm_when_ready_ = false;
    connection()->session().disarm();
    poll();
  } else {
    connection()->loop().estop();  // posted to the loop's thread: zero torque at once, latched
  }
  showBanner(tr("E-STOP: zero torque, rig disarmed. Clear E-STOP to arm again."), true);
}

void BenchPanel::clearEstop() {
  if (!connected()) return;
  if (connection()->on_rig()) {
    on_rig_estopped_ = false;
    poll();
  } else {
    connection()->loop().clear_estop();
  }
  showBanner(QString(), false);
}

bool BenchPanel::setLogging(bool on) {
  return log_->setLogging(on, runningScenario());
}

void BenchPanel::refreshPorts() {
  link_->refreshPorts();
}

bool BenchPanel::openLog(const QString& csv) {
  if (connected() || disconnecting()) {
    showBanner(tr("Disconnect before opening a log"), true);
    return false;
  }
  try {
    const BenchReplay replay = load_bench_replay(csv.toStdString(), fitted_);
    plot_.showReplay(replay);
    replay_overlay_ = replay.overlay;
    log_->showText(tr("Replay of %1: %2 armed rows. Simulation of the same scenario and gains%5 "
                      "(dashed): θ residual rms %3 mrad, max %4 mrad")
                       .arg(csv)
                       .arg(replay.rig.size())
                       .arg(replay.overlay.rms * 1e3, 0, 'g', 3)
                       .arg(replay.overlay.max_abs * 1e3, 0, 'g', 3)
                       .arg(fitted_.empty() ? QString()
                                            : tr(", with the %n identified value(s)", "",
                                                 static_cast<int>(fitted_.size()))));
    showBanner(QString(), false);
    return true;
  } catch (const std::exception& e) {
    showBanner(tr("Cannot replay %1: %2").arg(csv, QString::fromUtf8(e.what())), true);
    return false;
  }
}

void BenchPanel::onControllerEdit(const ScenarioEdit& edit) {
  edit.apply(scenario_);
  pushGains();
}

void BenchPanel::onReferenceEdit(const ScenarioEdit& edit) {
  edit.apply(scenario_);
  // The rig's loop takes its reference at Connect (protocol v2 has no live reference).
  if (connected() && !connection()->on_rig()) {
    connection()->loop().set_reference(scenario_.reference);
  }
}

void BenchPanel::onModeChanged(bool on_rig) {
  // Each mode starts at gains its loop can run: the paper's (Table 2) on the rig at 10 kHz, a
  // tenth of them in the host's 1 kHz loop; and a host torque limit to match.
  scenario_.controller = on_rig ? ControllerGains{} : defaultScenario().controller;
  controller_->setScenario(scenario_);
  limits_->setTorqueLimitNm(on_rig ? kOnRigTorqueLimitNm : kHostLoopTorqueLimitNm);
}

void BenchPanel::pushGains() {
  if (!connected()) return;
  if (connection()->on_rig()) {
    gains_pending_ = true;
    uploadPendingGains();
  } else {
    // Latest value wins; rejected gains come back in the status.
    connection()->loop().set_gains(runningScenario().controller);
  }
}

void BenchPanel::uploadPendingGains() {
  if (!gains_pending_ || !connected() || !connection()->on_rig()) return;
  // Before kReady the session is still uploading what it was opened with: the edit waits.
  const hw::OnRigState s = connection()->session().state();
  if (s != hw::OnRigState::kReady && s != hw::OnRigState::kArmed) return;
  // One upload at a time; the newest edit follows when the one in flight is answered.
  if (session_.uploadGains(runningScenario().controller,
                           [this](const hw::OnRigAck& ack) { onGainsAck(ack); })) {
    gains_pending_ = false;
  }
}

void BenchPanel::onGainsAck(const hw::OnRigAck& ack) {
  const QString text = QString::fromStdString(ack.text);
  if (ack.accepted) {
    showBanner(tr("Gains accepted: %1").arg(text), false);
  } else {
    showBanner(tr("Gains not changed, the rig keeps the gains in force: %1").arg(text), true);
    // The panel shows the gains in force again (unless a newer edit waits), so that the next
    // edit does not carry the refused value with it.
    if (!gains_pending_ && connected() && connection()->on_rig()) {
      scenario_.controller = connection()->session().status().gains;
      controller_->setScenario(scenario_);
    }
  }
  uploadPendingGains();
  poll();
}

void BenchPanel::poll() {
  if (!connected()) return;
  if (connection()->on_rig()) {
    pollOnRig();
    return;
  }
  hw::BenchLoop& loop = connection()->loop();
  plot_.drain(loop);
  const hw::BenchStatus st = loop.status();  // a copy under a mutex held ~µs per cycle
  const hw::BenchState before = state_;
  const hw::DisarmReason reason_before = status_.reason;
  state_ = st.state;
  status_ = st;
  reportDisarm(st, before, reason_before);
  log_->checkFailure();
  updateStatus();
  if (state_ != before) {
    plot_.stateChanged(before, state_);
    emit stateChanged(state_);
  }
  if (arm_when_ready_ && state_ != hw::BenchState::kConnecting) {
    arm_when_ready_ = false;
    if (state_ == hw::BenchState::kDisarmed) arm();
  }
}

void BenchPanel::pollOnRig() {
  hw::OnRigSession& session = connection()->session();
  plot_.drain(session);
  const hw::OnRigStatus st = session.status();
  const hw::BenchState before = state_;
  on_rig_status_ = st;
  switch (st.state) {
    case hw::OnRigState::kStopped:
      state_ = hw::BenchState::kStopped;
      break;
    case hw::OnRigState::kConnecting:
    case hw::OnRigState::kUploading:
      state_ = hw::BenchState::kConnecting;
      break;
    case hw::OnRigState::kReady:
      state_ = on_rig_estopped_ ? hw::BenchState::kEStopped : hw::BenchState::kDisarmed;
      break;
    case hw::OnRigState::kArmed:
      state_ = hw::BenchState::kArmed;
      break;
    case hw::OnRigState::kFailed:
      state_ = hw::BenchState::kError;
      break;
  }
  status_ = {};
  status_.state = state_;
  if (state_ == hw::BenchState::kError && before != hw::BenchState::kError) {
    // The session has sent the rig a disarm and latched: say why, once.
    const QString text = tr("On-rig loop failed, rig disarmed (zero torque): %1. Disconnect, then "
                            "Connect again.")
                             .arg(QString::fromStdString(st.reason));
    showBanner(text, true);
    emit alarm(text);
  }
  log_->checkFailure();
  uploadPendingGains();
  updateStatus();
  if (state_ != before) {
    plot_.stateChanged(before, state_);
    emit stateChanged(state_);
  }
  if (arm_when_ready_ && state_ != hw::BenchState::kConnecting) {
    arm_when_ready_ = false;
    if (state_ == hw::BenchState::kDisarmed) arm();
  }
}

void BenchPanel::reportDisarm(const hw::BenchStatus& st, hw::BenchState before,
                              hw::DisarmReason reason_before) {
  // Once per event: the link failing (whatever the reason: a handshake that never came has none),
  // or a disarm the user did not ask for (an e-stop has its own banner already).
  const bool failed = st.state == hw::BenchState::kError && before != hw::BenchState::kError;
  const bool disarmed = st.state == hw::BenchState::kDisarmed &&
                        (before == hw::BenchState::kArmed || st.reason != reason_before) &&
                        bench_reason_is_alarm(st.reason) && st.reason != hw::DisarmReason::kEStop;
  if (!failed && !disarmed) return;
  QString text;
  if (failed && !st.handshake) {
    // The port opened, but no rig answered in its protocol: silence or frames it refused.
    const double timeout_ms = connection()->config().handshake_timeout_s * 1e3;
    text = tr("No handshake within %1 ms: check the port and the baud rate. Rig not armed, zero "
              "torque")
               .arg(timeout_ms, 0, 'f', 0);
  } else if (failed) {
    const QString reason = bench_reason_text(st.reason);  // none when it was not armed
    text = reason.isEmpty() ? tr("Link lost, rig disarmed")
                            : tr("Link lost, rig disarmed: %1").arg(reason);
  } else {
    text = tr("Rig disarmed: %1").arg(bench_reason_text(st.reason));
  }
  // The disarm's own words (a later event may have replaced the latest message).
  const std::string& why = failed || st.reason_text.empty() ? st.message : st.reason_text;
  if (!why.empty()) text += QStringLiteral(" — %1").arg(QString::fromStdString(why));
  if (failed) text += tr(". Disconnect, then Connect again.");
  showBanner(text, true);
  emit alarm(text);
}

void BenchPanel::updateStatus() {
  const bool live = connected();
  const bool idle = !live && !disconnecting();
  if (live && connection()->on_rig()) {
    status_box_->showOnRigStatus(on_rig_status_, state_, disconnecting(), connection()->describe(),
                                 connection()->on_rig_settings());
  } else {
    status_box_->showStatus(status_, live, disconnecting(),
                            live ? connection()->describe() : std::string());
  }
  link_->setLinkState(idle, live);
  limits_->setIdle(idle);
  log_->setIdle(idle);
}

void BenchPanel::showBanner(const QString& text, bool alarm) {
  status_box_->showBanner(text, alarm);
}

QString BenchPanel::bannerText() const {
  return status_box_->bannerText();
}

bool BenchPanel::limitsEditable() const {
  return limits_->editable();
}

}  // namespace vsa::widgets
