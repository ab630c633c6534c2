#pragma once
// The bench panel's "Limits" tab: the host's torque clamp (live, through the controller's gains),
// the angle and velocity limits that disarm (set at Connect), and the expert override that arms
// without the pre-arm gain check (asks for confirmation; set at Connect, written to the log).
#include <QWidget>

#include "vsa/hardware/bench.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace vsa::widgets {

class BenchLimitsBox : public QWidget {
  Q_OBJECT

 public:
  explicit BenchLimitsBox(QWidget* parent = nullptr);

  double torqueLimitNm() const;
  void setTorqueLimitNm(double limit);
  // Writes the limits and the override into a loop configuration.
  void applyTo(hw::BenchConfig& config) const;
  void setIdle(bool idle);  // the set-at-Connect settings are editable only while idle
  bool editable() const;    // angle and velocity limits

  QDoubleSpinBox* torqueLimit() const { return torque_; }
  QDoubleSpinBox* angleLimit() const { return angle_; }
  QCheckBox* unverifiedGainsBox() const { return unverified_gains_; }

 signals:
  void torqueLimitChanged();

 private:
  QDoubleSpinBox* torque_ = nullptr;
  QDoubleSpinBox* angle_ = nullptr;
  QDoubleSpinBox* velocity_ = nullptr;
  QCheckBox* unverified_gains_ = nullptr;
};

}  // namespace vsa::widgets
