#include "vsa/widgets/sim_panel.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QVBoxLayout>
#include <cmath>

#include "vsa/widgets/param_slider.hpp"

namespace vsa::widgets {

SimPanel::SimPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  speed_ = new QComboBox(this);
  for (const auto& [label, factor] :
       {std::pair{tr("0.01× (slow motion)"), 0.01}, std::pair{tr("0.1×"), 0.1},
        std::pair{tr("0.5×"), 0.5}, std::pair{tr("1× (real time)"), 1.0},
        std::pair{tr("As fast as possible"), 0.0}}) {
    speed_->addItem(label, factor);
  }
  speed_->setToolTip(tr("Simulated time per wall-clock time of the live run"));
  form->addRow(tr("Speed"), speed_);
  connect(speed_, &QComboBox::activated, this,
          [this] { emit speedChanged(speed_->currentData().toDouble()); });

  integrator_ = new QComboBox(this);
  integrator_->addItem(tr("RK4, fixed step (paper)"), static_cast<int>(IntegratorType::kRk4));
  integrator_->addItem(tr("DOPRI5, adaptive"), static_cast<int>(IntegratorType::kDopri5));
  integrator_->setToolTip(tr("Integrator of Eq. 1 (changing it restarts the run)"));
  form->addRow(tr("Integrator"), integrator_);
  connect(integrator_, &QComboBox::activated, this, [this] {
    const auto i = static_cast<IntegratorType>(integrator_->currentData().toInt());
    emit edited({tr("integrator: %1").arg(integrator_->currentText()),
                 [i](Scenario& s) { s.sim.integrator = i; }, true});
  });

  dt_ = new ParamSlider(
      {QStringLiteral("h"), QStringLiteral("s"),
       tr("Integration step (initial step for DOPRI5); restarts the run"), 1e-7, 1e-3, true, 8},
      this);
  output_dt_ =
      new ParamSlider({QStringLiteral("Δt_out"), QStringLiteral("s"),
                       tr("Spacing of the output samples; restarts the run"), 1e-5, 0.1, true, 6},
                      this);
  duration_ = new ParamSlider({QStringLiteral("t_end"), QStringLiteral("s"),
                               tr("Length of the run; restarts the run"), 0.01, 60.0, true, 3},
                              this);
  using Setter = void (*)(SimSettings&, double);
  const std::pair<ParamSlider*, Setter> fields[] = {
      {dt_, [](SimSettings& s, double v) { s.dt = v; }},
      {output_dt_, [](SimSettings& s, double v) { s.output_dt = v; }},
      {duration_, [](SimSettings& s, double v) { s.duration = v; }},
  };
  for (const auto& [slider, set] : fields) {
    layout->addWidget(slider);
    connect(slider, &ParamSlider::valueChanged, this,
            [this, set, symbol = slider->spec().symbol](double v) {
              emit edited({QStringLiteral("%1 = %2").arg(symbol).arg(v, 0, 'g', 4),
                           [set, v](Scenario& s) { set(s.sim, v); }, true});
            });
  }
  layout->addStretch(1);
}

void SimPanel::setScenario(const Scenario& s) {
  integrator_->setCurrentIndex(integrator_->findData(static_cast<int>(s.sim.integrator)));
  dt_->setValue(s.sim.dt);
  output_dt_->setValue(s.sim.output_dt);
  duration_->setValue(s.sim.duration);
}

void SimPanel::setSpeed(double realtime_factor) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i) {
    if (std::abs(speed_->itemData(i).toDouble() - realtime_factor) <
        std::abs(speed_->itemData(best).toDouble() - realtime_factor)) {
      best = i;
    }
  }
  speed_->setCurrentIndex(best);
}

double SimPanel::speed() const {
  return speed_->currentData().toDouble();
}

}  // namespace vsa::widgets
