#pragma once
// Bench mode: run the controller against the rig (or the in-process virtual rig) with live plots.
// Link choice and settings, Connect / Disconnect, link status, Arm / Disarm, a large E-STOP (also
// on Esc and F1, anywhere in the application), the controller and reference panels tuned live
// through the loop's mailboxes, limits, and logging (CSV + JSON sidecar).
//
// Threads: the GUI thread never waits on the loop. A QTimer drains the loop's SPSC sample ring and
// polls its status snapshot; every blocking step of a disconnect (joins, closing the log) runs on
// a worker thread, and the panel is "disconnecting" until it has finished.
#include <QFutureWatcher>
#include <QPointer>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"
#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/overlay.hpp"
#include "vsa/widgets/bench_connection.hpp"

class QCheckBox;
class QDockWidget;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace vsa::widgets {

class ControllerPanel;
class PlotView;
class ReferencePanel;
struct ScenarioEdit;

class BenchPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BenchPanel(QWidget* parent = nullptr);
  ~BenchPanel() override;  // a live link is shut down (zero torque) before the panel goes

  static constexpr int kPollIntervalMs = 30;  // plot and status refresh
  static constexpr double kWindowS = 10.0;    // s of samples the plots keep

  // The plant of the virtual rig, the gains, reference and nominal model (default:
  // bench_default_scenario()). Takes effect at the next Connect; gains and reference also live.
  void setScenario(const Scenario& s);
  const Scenario& scenario() const { return scenario_; }
  // DOB-SMC with gains stable in a 1 kHz loop (a tenth of Table 2's k_p1, k_p2), the paper's
  // reference, K = 5 N·m/rad (the reference then needs ≈ 4.4 N·m, under the 10 N·m limit).
  static Scenario defaultScenario();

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

  // State, for the window and the tests.
  bool connected() const { return conn_ != nullptr; }
  bool disconnecting() const { return teardowns_ > 0; }
  hw::BenchState state() const { return state_; }
  const hw::BenchStatus& lastStatus() const { return status_; }
  const hw::BenchSample& lastSample() const { return last_sample_; }
  std::uint64_t samplesReceived() const { return samples_received_; }
  // The samples the plots show (the last kWindowS…2·kWindowS s; t is rig time since the first
  // sample: a stalled rig does not draw plateaus; T_meas in Sample::T_a).
  const std::vector<Sample>& plotted() const { return window_; }
  BenchConnection* connection() const { return conn_.get(); }
  QString bannerText() const;
  bool limitsEditable() const;  // angle and velocity limits: set at Connect

  PlotView* plot() const { return plot_; }
  ControllerPanel* controllerPanel() const { return controller_; }
  ReferencePanel* referencePanel() const { return reference_; }
  QComboBox* linkBox() const { return link_; }
  QPushButton* connectButton() const { return connect_; }
  QPushButton* estopButton() const { return estop_; }
  QPushButton* armButton() const { return arm_; }
  QCheckBox* logBox() const { return log_; }
  // Expert override: arm without the pre-arm gain check (asks for confirmation; set at Connect).
  QCheckBox* unverifiedGainsBox() const { return unverified_gains_; }
  QLineEdit* logPath() const { return log_path_; }
  QDoubleSpinBox* torqueLimit() const { return torque_limit_; }
  QDoubleSpinBox* angleLimit() const { return angle_limit_; }
  QSpinBox* watchdogPeriods() const { return watchdog_; }

 signals:
  // The link went down or was disarmed for a reason the user did not ask for.
  void alarm(const QString& message);
  void stateChanged(vsa::hw::BenchState state);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  // Shown as a tab of a QMainWindow, the panel hides the window's (simulation) docks to give the
  // plots room, and shows them again when another tab is picked or the window closes.
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  QWidget* buildLinkBox();
  QWidget* buildStatusBox();
  QWidget* buildLimitsBox();
  QWidget* buildLogBox();
  void buildPlots();
  void onLinkChoice();
  void onControllerEdit(const ScenarioEdit& edit);
  void onReferenceEdit(const ScenarioEdit& edit);
  void pushGains();
  BenchLinkOptions linkOptions() const;
  void poll();
  void drainSamples();
  void updateStatus(const hw::BenchStatus& st);
  void updateEnabled();
  void showBanner(const QString& text, bool alarm);
  void startTeardown(std::shared_ptr<BenchConnection> conn, const QString& outcome);
  void runOffThread(std::function<void()> job, std::function<void()> done);
  void retireLog(const QString& outcome);
  void restoreDocks();
  void hideEmptySimTraces();

  Scenario scenario_;
  // Shared with the worker threads that shut a connection down or close its log.
  std::shared_ptr<BenchConnection> conn_;
  int teardowns_ = 0;  // worker jobs still running
  std::vector<QFutureWatcher<void>*> watchers_;

  hw::BenchState state_ = hw::BenchState::kStopped;
  hw::BenchStatus status_{};
  hw::BenchSample last_sample_{};
  std::uint64_t samples_received_ = 0;
  std::uint64_t estops_ = 0;
  bool arm_when_ready_ = false;
  hw::Overlay replay_overlay_{};
  std::vector<QPointer<QDockWidget>> hidden_docks_;
  std::vector<Sample> window_;  // what the plots show
  double rig_t0_ = 0.0;         // s, rig clock at the first sample: the plots' t = 0
  int series_ = -1;
  QTimer poll_timer_;

  QComboBox* link_ = nullptr;
  QComboBox* framing_ = nullptr;  // serial ports: rig protocol (COBS) or SLCAN adapter
  QComboBox* baud_ = nullptr;
  QComboBox* can_bitrate_ = nullptr;
  QSpinBox* rate_ = nullptr;
  QSpinBox* watchdog_ = nullptr;
  QCheckBox* lockstep_ = nullptr;
  QCheckBox* unverified_gains_ = nullptr;
  QPushButton* refresh_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* disconnect_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* rig_label_ = nullptr;
  QLabel* link_label_ = nullptr;
  QPushButton* arm_ = nullptr;
  QPushButton* disarm_ = nullptr;
  QPushButton* estop_ = nullptr;
  QPushButton* clear_estop_ = nullptr;
  QDoubleSpinBox* torque_limit_ = nullptr;
  QDoubleSpinBox* angle_limit_ = nullptr;
  QDoubleSpinBox* velocity_limit_ = nullptr;
  QCheckBox* log_ = nullptr;
  QLineEdit* log_path_ = nullptr;
  QPushButton* log_browse_ = nullptr;
  QPushButton* log_open_ = nullptr;
  QLabel* log_label_ = nullptr;
  bool log_error_shown_ = false;  // the current log's failure has been reported
  ControllerPanel* controller_ = nullptr;
  ReferencePanel* reference_ = nullptr;
  PlotView* plot_ = nullptr;
};

}  // namespace vsa::widgets
