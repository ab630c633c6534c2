#pragma once
// The bench panel's "Rig" box: the banner (alarms in red, notes in blue), the state, rig and link
// statistics in words, the large E-STOP and Arm / Disarm / Clear E-STOP. It shows what it is given
// and says what was clicked; the E-STOP acts on press, not release.
#include <QGroupBox>
#include <string>

#include "vsa/hardware/bench.hpp"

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

  QPushButton* estopButton() const { return estop_; }
  QPushButton* armButton() const { return arm_; }

 signals:
  void estopPressed();
  void armClicked();
  void disarmClicked();
  void clearEstopClicked();

 private:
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
