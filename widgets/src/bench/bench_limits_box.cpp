#include "vsa/widgets/bench/bench_limits_box.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMessageBox>

namespace vsa::widgets {

BenchLimitsBox::BenchLimitsBox(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  auto spin = [](double max, double value, const QString& suffix, const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(0.01, max);
    s->setDecimals(2);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setToolTip(tip);
    return s;
  };
  torque_ = spin(130.0, 10.0, tr(" N·m"),
                 tr("|T_pm| commanded is clamped to this. Live (the controller's clamp); "
                    "the loop's own clamp takes the value at Connect"));
  angle_ = spin(10.0, 3.5, tr(" rad"), tr("|θ| beyond this disarms (set at Connect)"));
  velocity_ = spin(1000.0, 100.0, tr(" rad/s"), tr("|dθ/dt| beyond this disarms (set at Connect)"));
  form->addRow(tr("Torque |T_pm| ≤"), torque_);
  form->addRow(tr("Angle |θ| ≤"), angle_);
  form->addRow(tr("Velocity |dθ/dt| ≤"), velocity_);
  unverified_gains_ = new QCheckBox(tr("Arm without verifying the gains (expert)"));
  unverified_gains_->setToolTip(
      tr("Before arming, the host simulates the gains at the rig's rate and refuses those that "
         "diverge or saturate. This skips that check (set at Connect, written to the log); the "
         "sustained-saturation disarm still applies."));
  form->addRow(QString(), unverified_gains_);
  connect(torque_, &QDoubleSpinBox::valueChanged, this, &BenchLimitsBox::torqueLimitChanged);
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
}

double BenchLimitsBox::torqueLimitNm() const {
  return torque_->value();
}

void BenchLimitsBox::setTorqueLimitNm(double limit) {
  torque_->setValue(limit);
}

void BenchLimitsBox::applyTo(hw::BenchConfig& config) const {
  config.limits.torque_Nm = torque_->value();
  config.limits.angle_rad = angle_->value();
  config.limits.velocity_rad_s = velocity_->value();
  config.allow_unverified_gains = unverified_gains_->isChecked();
}

void BenchLimitsBox::setIdle(bool idle) {
  angle_->setEnabled(idle);
  velocity_->setEnabled(idle);
  unverified_gains_->setEnabled(idle);
}

bool BenchLimitsBox::editable() const {
  return angle_->isEnabled() && velocity_->isEnabled();
}

}  // namespace vsa::widgets
