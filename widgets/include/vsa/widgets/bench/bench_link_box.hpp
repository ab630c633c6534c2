#pragma once
// The bench panel's "Link" box: where the controller runs (on the rig, protocol v2 at 10 kHz, or
// on this computer, the host's 1 kHz loop), the port (virtual rig, the serial ports and CAN
// interfaces the scan found, or any port typed into the editable box), framing, baud and CAN rates,
// loop rate, host watchdog, lockstep, Connect / Disconnect. Its settings are read at Connect and
// locked while a link is live or closing.
#include <QGroupBox>
#include <QVariantList>

#include "vsa/hardware/bench_connection.hpp"

class QCheckBox;
class QComboBox;
class QPushButton;
class QSpinBox;

namespace vsa::widgets {

class BenchLinkBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit BenchLinkBox(QWidget* parent = nullptr);

  // The link and loop settings chosen (limits, reference and model are the caller's).
  hw::BenchLinkOptions options() const;
  void refreshPorts();
  // idle: no link live or closing (settings editable, Connect); live: a link to disconnect.
  void setLinkState(bool idle, bool live);

  // The controller on the rig (an on-rig session) rather than on this computer (the host loop).
  bool onRig() const;
  QComboBox* modeBox() const { return mode_; }
  QComboBox* linkBox() const { return link_; }
  QPushButton* connectButton() const { return connect_; }
  QSpinBox* watchdogPeriods() const { return watchdog_; }

 signals:
  void connectClicked();
  void disconnectClicked();
  void modeChanged(bool on_rig);  // the user chose where the controller runs

 private:
  // {kind, device[, virtual SLCAN]}: the suggestion the box's text names, or the port typed.
  QVariantList chosenPort() const;
  hw::BenchLinkKind chosenKind() const;  // kSerial for any serial port, whatever its framing
  void updateEnabled();

  QComboBox* mode_ = nullptr;
  QComboBox* link_ = nullptr;
  QComboBox* framing_ = nullptr;  // serial ports: rig protocol (COBS) or SLCAN adapter
  QComboBox* baud_ = nullptr;
  QComboBox* can_bitrate_ = nullptr;
  QSpinBox* rate_ = nullptr;
  QSpinBox* watchdog_ = nullptr;
  QCheckBox* lockstep_ = nullptr;
  QPushButton* refresh_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* disconnect_ = nullptr;
  bool idle_ = true;
  bool live_ = false;
};

}  // namespace vsa::widgets
