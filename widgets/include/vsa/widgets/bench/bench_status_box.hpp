#pragma once
// The bench panel's "Rig" box: the banner (alarms in red, notes in blue), the state, rig and link
// statistics in words, the large E-STOP and Arm / Disarm / Clear E-STOP. It shows what it is given
// and says what was clicked; the E-STOP acts on press, not release.
#include <QGroupBox>
#include <string>

#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/on_rig_session.hpp"

class QLabel;
class QPushButton;

namespace vsa::widgets {

class BenchStatusBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit BenchStatusBox(QWidget* parent = nullptr);

  void showBanner(const QString& text, bool alarm);  // empty text hides it
  QString bannerText() const;                        // empty while hidden
  // `describe`: the link in words; `live` false shows the not-connected hints.
  void showStatus(const hw::BenchStatus& st, bool live, bool closing, const std::string& describe);
  // A live on-rig link: the session's state and reason, the rig's last Ack, the gains in force.
  // `shown` is the panel's state (kEStopped while its e-stop latch holds the rig disarmed).
  void showOnRigStatus(const hw::OnRigStatus& st, hw::BenchState shown, bool closing,
                       const std::string& describe, const hw::OnRigSettings& settings);

  QPushButton* estopButton() const { return estop_; }
  QPushButton* armButton() const { return arm_; }

 signals:
  void estopPressed();
  void armClicked();
  void disarmClicked();
  void clearEstopClicked();

 private:
  void showState(QString state, hw::BenchState shown, bool closing);

  QLabel* banner_ = nullptr;
  QLabel* state_label_ = nullptr;
  QLabel* rig_label_ = nullptr;
  QLabel* link_label_ = nullptr;
  QPushButton* estop_ = nullptr;
  QPushButton* arm_ = nullptr;
  QPushButton* disarm_ = nullptr;
  QPushButton* clear_estop_ = nullptr;
};

}  // namespace vsa::widgets
