// BenchPanel: construction and layout (the link logic is in bench_panel_link.cpp).
#include "vsa/widgets/bench_panel.hpp"

#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "vsa/hardware/ports.hpp"
#include "vsa/widgets/controller_panel.hpp"
#include "vsa/widgets/param_slider.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/reference_panel.hpp"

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

BenchPanel::BenchPanel(QWidget* parent) : QWidget(parent), scenario_(defaultScenario()) {
  auto* controls = new QWidget;
  auto* col = new QVBoxLayout(controls);
  col->addWidget(buildLinkBox());
  col->addWidget(buildStatusBox());
  auto* tabs = new QTabWidget;
  controller_ = new ControllerPanel;
  reference_ = new ReferencePanel;
  tabs->addTab(controller_, tr("Controller"));
  tabs->addTab(reference_, tr("Reference"));
  tabs->addTab(buildLimitsBox(), tr("Limits"));
  tabs->addTab(buildLogBox(), tr("Log"));
  col->addWidget(tabs, 1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(controls);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(controls->sizeHint().width() + 24);

  buildPlots();
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(scroll);
  split->addWidget(plot_);
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);

  // The law list has no "open loop" in bench mode: there is no input signal to play on a rig.
  controller_->setScenario(scenario_);
  reference_->setScenario(scenario_);
  if (const int none = controller_->type()->findData(static_cast<int>(ControllerType::kNone));
      none >= 0) {
    controller_->type()->removeItem(none);
  }
  connect(controller_, &ControllerPanel::edited, this, &BenchPanel::onControllerEdit);
  connect(reference_, &ReferencePanel::edited, this, &BenchPanel::onReferenceEdit);

  poll_timer_.setInterval(kPollIntervalMs);
  connect(&poll_timer_, &QTimer::timeout, this, &BenchPanel::poll);
  qApp->installEventFilter(this);  // the E-STOP keys work wherever the focus is
  refreshPorts();
  updateStatus(status_);
}

QWidget* BenchPanel::buildLinkBox() {
  auto* box = new QGroupBox(tr("Link"));
  auto* form = new QFormLayout(box);
  link_ = new QComboBox;
  link_->setToolTip(
      tr("The in-process virtual rig (the core plant behind the rig protocol on a "
         "pseudo-terminal), a USB serial port or a SocketCAN interface"));
  refresh_ = new QPushButton(tr("Rescan"));
  refresh_->setToolTip(tr("Look for serial ports and CAN interfaces again"));
  auto* row = new QHBoxLayout;
  row->addWidget(link_, 1);
  row->addWidget(refresh_);
  form->addRow(tr("Port"), row);
  framing_ = new QComboBox;
  framing_->addItem(tr("Rig protocol (COBS frames)"), static_cast<int>(BenchLinkKind::kSerial));
  framing_->addItem(tr("SLCAN USB–CAN adapter"), static_cast<int>(BenchLinkKind::kSlcan));
  form->addRow(tr("Framing"), framing_);
  baud_ = new QComboBox;
  baud_->setEditable(true);
  for (const char* b : {"3000000", "2000000", "1000000", "921600", "460800", "115200"}) {
    baud_->addItem(QString::fromLatin1(b));
  }
  baud_->setToolTip(tr("Serial baud rate, any up to 3000000"));
  form->addRow(tr("Baud"), baud_);
  can_bitrate_ = new QComboBox;
  for (const char* b : {"1000000", "500000", "250000", "125000"}) {
    can_bitrate_->addItem(QString::fromLatin1(b));
  }
  can_bitrate_->setToolTip(tr("CAN bus bit rate the SLCAN adapter is set to"));
  form->addRow(tr("CAN bit/s"), can_bitrate_);
  rate_ = new QSpinBox;
  rate_->setRange(100, 20000);
  rate_->setValue(1000);
  rate_->setSuffix(tr(" Hz"));
  rate_->setToolTip(tr("Telemetry rate asked for in the handshake: the control-loop rate"));
  form->addRow(tr("Loop rate"), rate_);
  watchdog_ = new QSpinBox;
  watchdog_->setRange(2, 5000);
  watchdog_->setValue(200);
  watchdog_->setSuffix(tr(" periods"));
  watchdog_->setToolTip(
      tr("Host watchdog: no valid telemetry for this many periods → zero "
         "torque, disarm. Generous by default: a loaded PC can stall a thread "
         "for tens of ms"));
  form->addRow(tr("Watchdog"), watchdog_);
  lockstep_ = new QCheckBox(tr("Lockstep (the plant waits for each command)"));
  lockstep_->setChecked(true);
  lockstep_->setToolTip(
      tr("Virtual rig: exactly the sampled loop of the simulation however "
         "loaded the machine is; off for real-time behaviour"));
  form->addRow(QString(), lockstep_);
  connect_ = new QPushButton(tr("Connect"));
  disconnect_ = new QPushButton(tr("Disconnect"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(connect_);
  buttons->addWidget(disconnect_);
  form->addRow(buttons);
  connect(refresh_, &QPushButton::clicked, this, &BenchPanel::refreshPorts);
  connect(link_, &QComboBox::currentIndexChanged, this, &BenchPanel::onLinkChoice);
  connect(framing_, &QComboBox::currentIndexChanged, this, &BenchPanel::onLinkChoice);
  connect(connect_, &QPushButton::clicked, this, [this] { connectLink(); });
  connect(disconnect_, &QPushButton::clicked, this, &BenchPanel::disconnectLink);
  return box;
}

QWidget* BenchPanel::buildStatusBox() {
  auto* box = new QGroupBox(tr("Rig"));
  auto* v = new QVBoxLayout(box);
  banner_ = new QLabel;
  banner_->setWordWrap(true);
  banner_->setVisible(false);
  banner_->setStyleSheet(QStringLiteral(
      "QLabel { background: #c0392b; color: white; padding: 6px; border-radius: 3px; }"));
  v->addWidget(banner_);
  state_label_ = new QLabel;
  QFont bold = state_label_->font();
  bold.setBold(true);
  state_label_->setFont(bold);
  state_label_->setWordWrap(true);
  v->addWidget(state_label_);
  rig_label_ = new QLabel;
  rig_label_->setWordWrap(true);
  v->addWidget(rig_label_);
  link_label_ = new QLabel;
  link_label_->setWordWrap(true);
  v->addWidget(link_label_);

  estop_ = new QPushButton(tr("E-STOP  (Esc / F1)"));
  estop_->setToolTip(
      tr("Zero torque now and latch: the rig stays disarmed until Clear. Keys: Esc "
         "or F1, anywhere in the window"));
  estop_->setMinimumHeight(64);
  QFont big = estop_->font();
  big.setPointSizeF(big.pointSizeF() * 1.8);
  big.setBold(true);
  estop_->setFont(big);
  estop_->setStyleSheet(
      QStringLiteral("QPushButton { background: #d0021b; color: white; border: 3px solid #7a0010; "
                     "border-radius: 6px; } QPushButton:pressed { background: #8b0000; }"));
  estop_->setFocusPolicy(Qt::NoFocus);
  v->addWidget(estop_);
  arm_ = new QPushButton(tr("Arm"));
  arm_->setToolTip(tr("Let the controller drive the rig (the reference time starts at 0)"));
  disarm_ = new QPushButton(tr("Disarm"));
  clear_estop_ = new QPushButton(tr("Clear E-STOP"));
  auto* row = new QHBoxLayout;
  row->addWidget(arm_);
  row->addWidget(disarm_);
  row->addWidget(clear_estop_);
  v->addLayout(row);
  connect(estop_, &QPushButton::pressed, this, &BenchPanel::estop);  // on press, not release
  connect(arm_, &QPushButton::clicked, this, [this] { arm(); });
  connect(disarm_, &QPushButton::clicked, this, &BenchPanel::disarm);
  connect(clear_estop_, &QPushButton::clicked, this, &BenchPanel::clearEstop);
  return box;
}

QWidget* BenchPanel::buildLimitsBox() {
  auto* w = new QWidget;
  auto* form = new QFormLayout(w);
  auto spin = [](double max, double value, const QString& suffix, const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(0.01, max);
    s->setDecimals(2);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setToolTip(tip);
    return s;
  };
  torque_limit_ = spin(130.0, 10.0, tr(" N·m"),
                       tr("|T_pm| commanded is clamped to this. Live (the controller's clamp); "
                          "the loop's own clamp takes the value at Connect"));
  angle_limit_ = spin(10.0, 3.5, tr(" rad"), tr("|θ| beyond this disarms (set at Connect)"));
  velocity_limit_ =
      spin(1000.0, 100.0, tr(" rad/s"), tr("|dθ/dt| beyond this disarms (set at Connect)"));
  form->addRow(tr("Torque |T_pm| ≤"), torque_limit_);
  form->addRow(tr("Angle |θ| ≤"), angle_limit_);
  form->addRow(tr("Velocity |dθ/dt| ≤"), velocity_limit_);
  unverified_gains_ = new QCheckBox(tr("Arm without verifying the gains (expert)"));
  unverified_gains_->setToolTip(
      tr("Before arming, the host simulates the gains at the rig's rate and refuses those that "
         "diverge or saturate. This skips that check (set at Connect, written to the log); the "
         "sustained-saturation disarm still applies."));
  form->addRow(QString(), unverified_gains_);
  connect(torque_limit_, &QDoubleSpinBox::valueChanged, this, [this] { pushGains(); });
  connect(unverified_gains_, &QCheckBox::toggled, this, [this](bool on) {
    if (!on) return;
    const auto answer = QMessageBox::warning(
        this, tr("Arm without verifying the gains?"),
        tr("The host will not simulate these gains through the sampled loop at the rig's rate "
           "before arming. Gains that diverge there drive the motor to its torque limit until "
           "the sustained-saturation disarm trips (0.25 s).\n\nUse this only with the rig "
           "restrained and the E-STOP at hand. The choice is written to the log."),
        QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Yes) unverified_gains_->setChecked(false);
  });
  return w;
}

QWidget* BenchPanel::buildLogBox() {
  auto* w = new QWidget;
  auto* v = new QVBoxLayout(w);
  log_ = new QCheckBox(tr("Log every cycle (CSV + JSON sidecar)"));
  log_path_ = new QLineEdit(QDir::temp().filePath(QStringLiteral("vsa-bench.csv")));
  log_browse_ = new QPushButton(tr("…"));
  log_browse_->setToolTip(tr("Choose the CSV file"));
  auto* row = new QHBoxLayout;
  row->addWidget(log_path_, 1);
  row->addWidget(log_browse_);
  log_label_ = new QLabel;
  log_label_->setWordWrap(true);
  v->addWidget(log_);
  v->addLayout(row);
  v->addWidget(log_label_);
  log_open_ = new QPushButton(tr("Open a log: replay with the simulation over it…"));
  log_open_->setToolTip(
      tr("Theory against experiment (Figure 12): the rig's armed rows and the "
         "simulation of the same scenario, reference and gains"));
  v->addWidget(log_open_);
  v->addStretch(1);
  connect(log_open_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open a bench log"), log_path_->text(),
                                                   tr("CSV (*.csv)"));
    if (!f.isEmpty()) openLog(f);
  });
  connect(log_, &QCheckBox::clicked, this, [this](bool on) { setLogging(on); });
  connect(log_browse_, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Bench log"), log_path_->text(), tr("CSV (*.csv)"));
    if (!f.isEmpty()) log_path_->setText(f);
  });
  return w;
}

void BenchPanel::buildPlots() {
  plot_ = new PlotView;
  // T_meas rides in Sample::T_a (the plot column is renamed below): what the rig reports applying.
  plot_->setPanels({{"Load angle", {"theta", "theta_d"}},
                    {"Tracking error", {"e1"}},
                    {"Torque", {"T_pm", "T_a", "T_d_hat"}}});
  series_ = plot_->addSeries(QString(), SeriesRole::kRun);
  QCustomPlot* cp = plot_->customPlot();
  for (int i = 0; i < cp->plottableCount(); ++i) {
    QCPAbstractPlottable* p = cp->plottable(i);
    if (p->name() == QStringLiteral("T_pm")) p->setName(QStringLiteral("T_cmd"));
    if (p->name() == QStringLiteral("T_a")) p->setName(QStringLiteral("T_meas"));
  }
  plot_->setTimeRange(0.0, kWindowS);
}

void BenchPanel::refreshPorts() {
  const QSignalBlocker block(link_);
  link_->clear();
  link_->addItem(tr("Virtual rig (in-process)"),
                 QVariantList{static_cast<int>(BenchLinkKind::kVirtualRig), QString()});
  link_->addItem(tr("Virtual rig over SLCAN"),
                 QVariantList{static_cast<int>(BenchLinkKind::kVirtualRig), QString(), true});
  for (const hw::PortInfo& p : hw::list_ports()) {
    const QString path = QString::fromStdString(p.path);
    const QString desc = QString::fromStdString(p.description);
    const bool can = p.kind == hw::PortInfo::Kind::kCan;
    const QString label = (can ? tr("SocketCAN %1") : tr("Serial %1")).arg(path) +
                          (desc.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(desc));
    link_->addItem(label, QVariantList{static_cast<int>(can ? BenchLinkKind::kSocketCan
                                                            : BenchLinkKind::kSerial),
                                       path});
  }
  onLinkChoice();
}

void BenchPanel::onLinkChoice() {
  updateEnabled();
}

}  // namespace vsa::widgets
