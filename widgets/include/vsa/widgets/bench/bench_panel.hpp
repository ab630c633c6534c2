#pragma once
// Bench mode: run the controller against the rig (or the in-process virtual rig) with live plots.
// Where the controller runs (this computer's 1 kHz loop, or uploaded to the rig's own 10 kHz loop:
// an OnRigSession), link choice and settings, Connect / Disconnect, link status, Arm / Disarm, a
// large E-STOP (also on Esc and F1, anywhere in the application), the controller and reference
// panels tuned live through the loop's mailboxes, limits, and logging (CSV + JSON sidecar).
//
// Threads: the GUI thread never waits on the loop. A QTimer drains the loop's SPSC sample ring and
// polls its status snapshot; every blocking step of a disconnect (joins, closing the log) runs on
// a worker thread, and the panel is "disconnecting" until it has finished.
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/bench_connection.hpp"
#include "vsa/hardware/overlay.hpp"
#include "vsa/widgets/bench/bench_estop_keys.hpp"
#include "vsa/widgets/bench/bench_limits_box.hpp"
#include "vsa/widgets/bench/bench_link_box.hpp"
#include "vsa/widgets/bench/bench_log_box.hpp"
#include "vsa/widgets/bench/bench_plot.hpp"
#include "vsa/widgets/bench/bench_replay.hpp"
#include "vsa/widgets/bench/bench_session.hpp"
#include "vsa/widgets/bench/bench_status_box.hpp"

namespace vsa::widgets {

class ControllerPanel;
class PlotView;
class ReferencePanel;
struct ScenarioEdit;

// The bench tab: it lays out its parts and runs the actions between them (the pieces, one job
// each: BenchSession holds the link, BenchLinkBox / BenchStatusBox / BenchLimitsBox / BenchLogBox
// are the controls, BenchPlot the live and replay plots, BenchDocks and BenchEStopKeys the
// window-wide behaviour). Its timer polls the loop: samples, status, alarms, the log's health.
class BenchPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BenchPanel(QWidget* parent = nullptr);
  ~BenchPanel() override;  // a live link is shut down (zero torque) before the panel goes

  static constexpr int kPollIntervalMs = 30;               // plot and status refresh
  static constexpr double kWindowS = BenchPlot::kWindowS;  // s of samples the plots keep

  // The plant of the virtual rig, the gains, reference and nominal model (default:
  // defaultScenario()). Takes effect at the next Connect; gains and reference also live.
  void setScenario(const Scenario& s);
  const Scenario& scenario() const { return scenario_; }
  // DOB-SMC with gains stable in a 1 kHz loop (a tenth of Table 2's k_p1, k_p2), the paper's
  // reference, K = 5 N·m/rad (the reference then needs ≈ 4.4 N·m, under the 10 N·m limit).
  static Scenario defaultScenario();
  // The host's |T_pm| limit the panel starts at: 10 N·m for the host loop; 100 N·m with the
  // controller on the rig, above the 77 N·m the paper's loop peaks at (Figure 7).
  static constexpr double kHostLoopTorqueLimitNm = 10.0;
  static constexpr double kOnRigTorqueLimitNm = 100.0;

  // Actions (the buttons call these; so do the tests).
  bool connectLink();  // false with the reason in the banner
  // Connects and arms as soon as the handshake is done (vsa-workbench --bench-arm: demos).
  bool connectAndArm();
  void disconnectLink();
  bool arm();
  void disarm();
  void estop();  // works in every state; with no link it only says so
  void clearEstop();
  bool setLogging(bool on);  // on: needs a connection and a file name
  void refreshPorts();
  // Replays a bench log (CSV + sidecar) with the simulation of its scenario over it; while
  // disconnected. False with the reason in the banner.
  bool openLog(const QString& csv);
  const hw::Overlay& replayOverlay() const { return replay_overlay_; }
  // The values Identify… → Apply to model put in: the replay's simulation uses them in place of
  // the sidecar's (the identified model against the rig's log); empty: the sidecar's scenario.
  void setFittedModel(std::vector<FittedValue> values) { fitted_ = std::move(values); }
  const std::vector<FittedValue>& fittedModel() const { return fitted_; }

  // State, for the window and the tests.
  bool connected() const { return session_.live(); }
  bool onRig() const { return link_->onRig(); }  // the controller on the rig (chosen at Connect)
  // The on-rig session's status as last polled (on-rig links).
  const hw::OnRigStatus& lastOnRigStatus() const { return on_rig_status_; }
  bool disconnecting() const { return session_.closing(); }
  hw::BenchState state() const { return state_; }
  const hw::BenchStatus& lastStatus() const { return status_; }
  const hw::BenchSample& lastSample() const { return plot_.lastSample(); }
  std::uint64_t samplesReceived() const { return plot_.samplesReceived(); }
  // The samples the plots show (the last kWindowS…2·kWindowS s; t is rig time since the first
  // sample: a stalled rig does not draw plateaus; T_meas in Sample::T_a).
  const std::vector<Sample>& plotted() const { return plot_.plotted(); }
  hw::BenchConnection* connection() const { return session_.connection(); }
  QString bannerText() const;
  bool limitsEditable() const;  // angle and velocity limits: set at Connect

  PlotView* plot() const { return plot_.view(); }
  ControllerPanel* controllerPanel() const { return controller_; }
  ReferencePanel* referencePanel() const { return reference_; }
  QComboBox* modeBox() const { return link_->modeBox(); }
  QComboBox* linkBox() const { return link_->linkBox(); }
  QPushButton* connectButton() const { return link_->connectButton(); }
  QPushButton* estopButton() const { return status_box_->estopButton(); }
  QPushButton* armButton() const { return status_box_->armButton(); }
  QCheckBox* logBox() const { return log_->logBox(); }
  // Expert override: arm without the pre-arm gain check (asks for confirmation; set at Connect).
  QCheckBox* unverifiedGainsBox() const { return limits_->unverifiedGainsBox(); }
  QLineEdit* logPath() const { return log_->logPath(); }
  QDoubleSpinBox* torqueLimit() const { return limits_->torqueLimit(); }
  QDoubleSpinBox* angleLimit() const { return limits_->angleLimit(); }
  QSpinBox* watchdogPeriods() const { return link_->watchdogPeriods(); }

 signals:
  // The link went down or was disarmed for a reason the user did not ask for.
  void alarm(const QString& message);
  void stateChanged(vsa::hw::BenchState state);

 private:
  Scenario runningScenario() const;  // with the panel's torque limit
  void onControllerEdit(const ScenarioEdit& edit);
  void onReferenceEdit(const ScenarioEdit& edit);
  void onModeChanged(bool on_rig);
  void pushGains();
  void uploadPendingGains();  // on-rig: the newest edit to the rig, off the GUI thread
  void onGainsAck(const hw::OnRigAck& ack);
  void poll();
  void pollOnRig();
  void reportDisarm(const hw::BenchStatus& st, hw::BenchState before,
                    hw::DisarmReason reason_before);
  void updateStatus();
  void showBanner(const QString& text, bool alarm);

  // Declared first: destroyed last, after the timer and the key filter, before the child
  // widgets (its workers finish first).
  BenchSession session_;
  BenchEStopKeys estop_keys_;
  QTimer poll_timer_;
  Scenario scenario_;
  hw::BenchState state_ = hw::BenchState::kStopped;
  hw::BenchStatus status_{};
  bool arm_when_ready_ = false;
  // On-rig links: the session's status; the panel's e-stop latch (the rig's loop was disarmed
  // and Arm stays off until Clear E-STOP); a gain edit not yet uploaded.
  hw::OnRigStatus on_rig_status_{};
  bool on_rig_estopped_ = false;
  bool gains_pending_ = false;
  hw::Overlay replay_overlay_{};
  std::vector<FittedValue> fitted_;
  BenchPlot plot_;
  BenchLinkBox* link_ = nullptr;
  BenchStatusBox* status_box_ = nullptr;
  BenchLimitsBox* limits_ = nullptr;
  BenchLogBox* log_ = nullptr;
  ControllerPanel* controller_ = nullptr;
  ReferencePanel* reference_ = nullptr;
};

}  // namespace vsa::widgets
