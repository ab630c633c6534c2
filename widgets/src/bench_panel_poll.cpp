// BenchPanel: the QTimer side — drain the loop's sample ring into the plots, poll the status
// snapshot, say why the rig was disarmed, keep the buttons in step with the state.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>

#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/bench_text.hpp"
#include "vsa/widgets/plot_view.hpp"

namespace vsa::widgets {

namespace {
constexpr int kMaxSamplesPerPoll = 50000;  // bounds the work of one timer tick

Sample plot_sample(const hw::BenchSample& b, double t0) {
  Sample s;
  s.t = b.rig_time - t0;
  s.theta = b.theta;
  s.omega = b.omega;
  s.theta_pm = b.theta_pm;
  s.omega_pm = b.omega_pm;
  s.K = b.K;
  s.theta_d = b.theta_d;
  s.e1 = b.e1;
  s.s1 = b.s1;
  s.T_pm = b.T_cmd;
  s.T_a = b.T_meas;  // plotted as T_meas
  s.T_d_hat = b.T_d_hat;
  return s;
}
}  // namespace

void BenchPanel::poll() {
  if (!conn_) return;
  drainSamples();
  const hw::BenchStatus st = conn_->loop().status();  // a copy under a mutex held ~µs per cycle
  const hw::BenchState before = state_;
  const hw::DisarmReason reason_before = status_.reason;
  state_ = st.state;
  status_ = st;
  const bool went_down = st.state == hw::BenchState::kError ||
                         (st.state == hw::BenchState::kDisarmed &&
                          (before == hw::BenchState::kArmed || st.reason != reason_before));
  if (went_down && bench_reason_is_alarm(st.reason) && st.reason != hw::DisarmReason::kEStop) {
    QString text = st.state == hw::BenchState::kError ? tr("Link lost, rig disarmed: %1")
                                                      : tr("Rig disarmed: %1");
    text = text.arg(bench_reason_text(st.reason));
    // The disarm's own words (a later event may have replaced the latest message).
    const std::string& why =
        st.state == hw::BenchState::kError || st.reason_text.empty() ? st.message : st.reason_text;
    if (!why.empty()) text += QStringLiteral(" — %1").arg(QString::fromStdString(why));
    if (st.state == hw::BenchState::kError) text += tr(". Disconnect, then Connect again.");
    showBanner(text, true);
    emit alarm(text);
  }
  if (conn_->logging() && !log_error_shown_) {
    // A log that fails (a full disk) stops; the run goes on, and the user is told at once.
    if (const std::string e = conn_->logError(); !e.empty()) {
      log_error_shown_ = true;
      const QString text = tr("Log stopped, the run goes on: %1").arg(QString::fromStdString(e));
      log_label_->setText(text);
      showBanner(text, true);
    }
  }
  updateStatus(st);
  if (state_ != before) emit stateChanged(state_);
  if (arm_when_ready_ && state_ != hw::BenchState::kConnecting) {
    arm_when_ready_ = false;
    if (state_ == hw::BenchState::kDisarmed) arm();
  }
}

void BenchPanel::drainSamples() {
  std::vector<Sample> fresh;
  hw::BenchSample b;
  while (static_cast<int>(fresh.size()) < kMaxSamplesPerPoll && conn_->loop().pop_sample(b)) {
    if (samples_received_ == 0 && fresh.empty()) rig_t0_ = b.rig_time;
    fresh.push_back(plot_sample(b, rig_t0_));
    last_sample_ = b;
  }
  if (fresh.empty()) return;
  samples_received_ += fresh.size();
  window_.insert(window_.end(), fresh.begin(), fresh.end());
  const double now = window_.back().t;
  if (window_.front().t < now - 2.0 * kWindowS) {
    // Keep the last window: one rebuild every kWindowS seconds, appends in between.
    const auto first = std::lower_bound(window_.begin(), window_.end(), now - kWindowS,
                                        [](const Sample& s, double t) { return s.t < t; });
    window_.erase(window_.begin(), first);
    plot_->setSeriesData(series_, window_);
  } else {
    plot_->appendSeriesData(series_, fresh);
  }
  if (plot_->autoscale())
    plot_->setTimeRange(std::max(0.0, now - kWindowS), std::max(now, kWindowS));
  plot_->redraw();
}

void BenchPanel::showBanner(const QString& text, bool alarm) {
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
  banner_->setStyleSheet(
      alarm ? QStringLiteral("QLabel { background: #c0392b; color: white; padding: 6px; "
                             "border-radius: 3px; }")
            : QStringLiteral("QLabel { background: #2e86c1; color: white; padding: 6px; "
                             "border-radius: 3px; }"));
}

QString BenchPanel::bannerText() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

bool BenchPanel::limitsEditable() const {
  return angle_limit_->isEnabled() && velocity_limit_->isEnabled();
}

void BenchPanel::updateStatus(const hw::BenchStatus& st) {
  QString state = bench_state_text(conn_ ? st.state : hw::BenchState::kStopped);
  if (conn_ && st.state != hw::BenchState::kArmed && st.reason != hw::DisarmReason::kNone) {
    state += tr(" — last disarm: %1").arg(bench_reason_text(st.reason));
  }
  if (disconnecting()) state += tr(" (closing the link…)");
  state_label_->setText(state);
  QString color = QStringLiteral("palette(text)");
  if (conn_ && st.state == hw::BenchState::kArmed) color = QStringLiteral("#1e8449");
  if (conn_ && (st.state == hw::BenchState::kEStopped || st.state == hw::BenchState::kError)) {
    color = QStringLiteral("#c0392b");
  }
  state_label_->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(color));
  if (!conn_) {
    rig_label_->setText(tr("Choose a link and Connect. The virtual rig needs no hardware."));
    link_label_->clear();
  } else {
    rig_label_->setText(QString::fromStdString(conn_->describe()) + QStringLiteral("\n") +
                        bench_rig_text(st));
    link_label_->setText(bench_link_text(st) +
                         tr("\ncycles %1 · gain updates %2").arg(st.cycles).arg(st.gain_updates));
  }
  updateEnabled();
}

void BenchPanel::updateEnabled() {
  const bool live = conn_ != nullptr;
  const bool idle = !live && !disconnecting();
  const BenchLinkKind kind = [this] {
    const QVariantList d = link_->currentData().toList();
    return d.isEmpty() ? BenchLinkKind::kVirtualRig : static_cast<BenchLinkKind>(d[0].toInt());
  }();
  const bool serial = kind == BenchLinkKind::kSerial;
  const bool slcan = serial && static_cast<BenchLinkKind>(framing_->currentData().toInt()) ==
                                   BenchLinkKind::kSlcan;
  link_->setEnabled(idle);
  refresh_->setEnabled(idle);
  framing_->setEnabled(idle && serial);
  baud_->setEnabled(idle && serial);
  can_bitrate_->setEnabled(idle && slcan);
  rate_->setEnabled(idle);
  watchdog_->setEnabled(idle);
  lockstep_->setEnabled(idle && kind == BenchLinkKind::kVirtualRig);
  angle_limit_->setEnabled(idle);
  velocity_limit_->setEnabled(idle);
  unverified_gains_->setEnabled(idle);
  connect_->setEnabled(idle);
  disconnect_->setEnabled(live);
  arm_->setEnabled(live && state_ == hw::BenchState::kDisarmed);
  disarm_->setEnabled(live && state_ == hw::BenchState::kArmed);
  clear_estop_->setEnabled(live && state_ == hw::BenchState::kEStopped);
  estop_->setEnabled(true);  // always
  log_path_->setEnabled(!(live && conn_->logging()));
  log_browse_->setEnabled(log_path_->isEnabled());
  log_open_->setEnabled(idle);
}

}  // namespace vsa::widgets
