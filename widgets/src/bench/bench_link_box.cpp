#include "vsa/widgets/bench/bench_link_box.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSpinBox>
#include <optional>

#include "vsa/hardware/ports.hpp"

namespace vsa::widgets {

namespace {
// The virtual rig's own command watchdog: generous, as a loaded desktop stalls the GUI process's
// threads (the loop's among them) for tens of ms.
constexpr double kVirtualRigWatchdogS = 0.2;
}  // namespace

BenchLinkBox::BenchLinkBox(QWidget* parent) : QGroupBox(tr("Link"), parent) {
  auto* form = new QFormLayout(this);
  mode_ = new QComboBox;
  mode_->setObjectName(QStringLiteral("bench.mode"));
  mode_->addItem(tr("Controller on this computer"), false);
  mode_->addItem(tr("Controller on the rig"), true);
  mode_->setToolTip(
      tr("On this computer: the host's loop (1 kHz) computes each torque; it cannot run the "
         "paper's gains, so it starts at a tenth of them. On the rig: the controller is uploaded "
         "and runs on the rig at 10 kHz with the paper's gains; the host checks every sample "
         "against its limits and disarms on anything wrong. Chosen before Connect"));
  form->addRow(tr("Mode"), mode_);
  link_ = new QComboBox;
  link_->setObjectName(QStringLiteral("bench.port"));
  // Editable: a port the scan does not find (the pty vsa-rig-sim prints, a by-id name, ttyAMA0,
  // ttyTHS1, rfcomm0) is typed; the scan's ports are the suggestions.
  link_->setEditable(true);
  link_->setInsertPolicy(QComboBox::NoInsert);
  link_->setToolTip(
      tr("The in-process virtual rig (the core plant behind the rig protocol on a "
         "pseudo-terminal), a serial port or a SocketCAN interface. Pick one the scan found or "
         "type any: the pty vsa-rig-sim prints, /dev/serial/by-id/…, ttyAMA0, rfcomm0, can0"));
  refresh_ = new QPushButton(tr("Rescan"));
  refresh_->setObjectName(QStringLiteral("bench.rescan"));
  refresh_->setToolTip(tr("Look for serial ports and CAN interfaces again"));
  auto* row = new QHBoxLayout;
  row->addWidget(link_, 1);
  row->addWidget(refresh_);
  form->addRow(tr("Port"), row);
  framing_ = new QComboBox;
  framing_->addItem(tr("Rig protocol (COBS frames)"), static_cast<int>(hw::BenchLinkKind::kSerial));
  framing_->addItem(tr("SLCAN USB–CAN adapter"), static_cast<int>(hw::BenchLinkKind::kSlcan));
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
  rate_->setToolTip(
      tr("Telemetry rate asked for in the handshake: the control-loop rate (controller on this "
         "computer; on the rig it runs at 10 kHz)"));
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
  connect_->setObjectName(QStringLiteral("bench.connect"));
  disconnect_ = new QPushButton(tr("Disconnect"));
  disconnect_->setObjectName(QStringLiteral("bench.disconnect"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(connect_);
  buttons->addWidget(disconnect_);
  form->addRow(buttons);
  connect(refresh_, &QPushButton::clicked, this, &BenchLinkBox::refreshPorts);
  connect(link_, &QComboBox::currentIndexChanged, this, &BenchLinkBox::updateEnabled);
  connect(link_, &QComboBox::editTextChanged, this, &BenchLinkBox::updateEnabled);
  connect(framing_, &QComboBox::currentIndexChanged, this, &BenchLinkBox::updateEnabled);
  connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
    updateEnabled();
    emit modeChanged(onRig());
  });
  connect(connect_, &QPushButton::clicked, this, &BenchLinkBox::connectClicked);
  connect(disconnect_, &QPushButton::clicked, this, &BenchLinkBox::disconnectClicked);
  refreshPorts();
}

QVariantList BenchLinkBox::chosenPort() const {
  // A suggestion picked (or typed out in full) is that entry; any other text is a port typed.
  const int picked = link_->findText(link_->currentText());
  if (picked >= 0) return link_->itemData(picked).toList();
  const std::optional<hw::PortInfo> typed = hw::port_from_text(link_->currentText().toStdString());
  if (!typed) return {static_cast<int>(hw::BenchLinkKind::kSerial), QString()};
  const bool can = typed->kind == hw::PortInfo::Kind::kCan;
  return {static_cast<int>(can ? hw::BenchLinkKind::kSocketCan : hw::BenchLinkKind::kSerial),
          QString::fromStdString(typed->path)};
}

hw::BenchLinkKind BenchLinkBox::chosenKind() const {
  return static_cast<hw::BenchLinkKind>(chosenPort().at(0).toInt());
}

bool BenchLinkBox::onRig() const {
  return mode_->currentData().toBool();
}

hw::BenchLinkOptions BenchLinkBox::options() const {
  hw::BenchLinkOptions o;
  o.on_rig = onRig();  // at OnRigSettings' 10 kHz
  o.kind = chosenKind();
  if (o.kind == hw::BenchLinkKind::kSerial) {
    o.kind = static_cast<hw::BenchLinkKind>(framing_->currentData().toInt());
  }
  const QVariantList d = chosenPort();
  if (d.size() > 1) o.device = d[1].toString().toStdString();
  o.virtual_slcan = d.size() > 2 && d[2].toBool();
  o.baud = baud_->currentText().toUInt();
  o.can_bitrate = can_bitrate_->currentText().toUInt();
  o.lockstep = lockstep_->isChecked();
  o.rig_watchdog_s = kVirtualRigWatchdogS;
  o.config.telemetry_rate_hz = static_cast<unsigned>(rate_->value());
  o.config.watchdog_periods = watchdog_->value();
  return o;
}

void BenchLinkBox::refreshPorts() {
  const QSignalBlocker block(link_);
  // A port typed before the rescan stays (the first scan starts at the virtual rig).
  const QString before = link_->count() == 0 ? QString() : link_->currentText();
  link_->clear();
  link_->addItem(tr("Virtual rig (in-process)"),
                 QVariantList{static_cast<int>(hw::BenchLinkKind::kVirtualRig), QString()});
  link_->addItem(tr("Virtual rig over SLCAN"),
                 QVariantList{static_cast<int>(hw::BenchLinkKind::kVirtualRig), QString(), true});
  for (const hw::PortInfo& p : hw::list_ports()) {
    const QString path = QString::fromStdString(p.path);
    const QString desc = QString::fromStdString(p.description);
    const bool can = p.kind == hw::PortInfo::Kind::kCan;
    // The path first, so that typing it completes to the entry.
    const QString label = path + QStringLiteral(" (%1)").arg(can              ? tr("SocketCAN")
                                                             : desc.isEmpty() ? tr("serial")
                                                                              : desc);
    link_->addItem(label, QVariantList{static_cast<int>(can ? hw::BenchLinkKind::kSocketCan
                                                            : hw::BenchLinkKind::kSerial),
                                       path});
  }
  if (!before.isEmpty()) link_->setEditText(before);
  updateEnabled();
}

void BenchLinkBox::setLinkState(bool idle, bool live) {
  idle_ = idle;
  live_ = live;
  updateEnabled();
}

void BenchLinkBox::updateEnabled() {
  const hw::BenchLinkKind kind = chosenKind();
  const bool serial = kind == hw::BenchLinkKind::kSerial;
  const bool slcan = serial && static_cast<hw::BenchLinkKind>(framing_->currentData().toInt()) ==
                                   hw::BenchLinkKind::kSlcan;
  const bool host_loop = !onRig();
  mode_->setEnabled(idle_);
  link_->setEnabled(idle_);
  refresh_->setEnabled(idle_);
  framing_->setEnabled(idle_ && serial);
  baud_->setEnabled(idle_ && serial);
  can_bitrate_->setEnabled(idle_ && slcan);
  // The host loop's own settings: the rig's loop keeps its own time and watches the heartbeats.
  rate_->setEnabled(idle_ && host_loop);
  watchdog_->setEnabled(idle_ && host_loop);
  lockstep_->setEnabled(idle_ && host_loop && kind == hw::BenchLinkKind::kVirtualRig);
  connect_->setEnabled(idle_);
  disconnect_->setEnabled(live_);
}

}  // namespace vsa::widgets
