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
  split->addWidget(plot_.view());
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
  if (connected()) connection()->loop().set_reference(scenario_.reference);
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
  try {
    session_.open(sc, options);
  } catch (const std::exception& e) {
    showBanner(tr("Could not connect: %1").arg(QString::fromUtf8(e.what())), true);
    emit alarm(bannerText());
    return false;
  }
  showBanner(QString(), false);
  plot_.clear();
  poll_timer_.start();
  if (log_->wanted()) setLogging(true);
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
  const std::string outcome = "disconnected while " + hw::to_string(status_.state) +
                              ", last disarm: " + hw::to_string(status_.reason);
  log_->noteDisconnect();
  session_.close(outcome);
  poll_timer_.stop();
  state_ = hw::BenchState::kStopped;
  status_.state = state_;
  updateStatus();
  emit stateChanged(state_);
}

bool BenchPanel::arm() {
  if (!connected()) return false;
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
  if (connected()) connection()->loop().disarm();
}

void BenchPanel::estop() {
  if (!connected()) {
    showBanner(tr("E-STOP: no rig connected"), true);
    return;
  }
  connection()->loop().estop();  // posted to the loop's thread: zero torque at once, latched
  showBanner(tr("E-STOP: zero torque, rig disarmed. Clear E-STOP to arm again."), true);
}

void BenchPanel::clearEstop() {
  if (!connected()) return;
  connection()->loop().clear_estop();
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
    const BenchReplay replay = load_bench_replay(csv.toStdString());
    plot_.showReplay(replay);
    replay_overlay_ = replay.overlay;
    log_->showText(tr("Replay of %1: %2 armed rows. Simulation of the same scenario and gains "
                      "(dashed): θ residual rms %3 mrad, max %4 mrad")
                       .arg(csv)
                       .arg(replay.rig.size())
                       .arg(replay.overlay.rms * 1e3, 0, 'g', 3)
                       .arg(replay.overlay.max_abs * 1e3, 0, 'g', 3));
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
  if (connected()) connection()->loop().set_reference(scenario_.reference);
}

void BenchPanel::pushGains() {
  // Latest value wins; rejected gains come back in the status.
  if (connected()) connection()->loop().set_gains(runningScenario().controller);
}

void BenchPanel::poll() {
  if (!connected()) return;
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
  if (state_ != before) emit stateChanged(state_);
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
  status_box_->showStatus(status_, live, disconnecting(),
                          live ? connection()->describe() : std::string());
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
