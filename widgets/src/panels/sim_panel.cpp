#include "vsa/widgets/panels/sim_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>
#include <utility>

#include "vsa/widgets/panels/key_slider.hpp"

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
    showIntegrator(i);
    emit edited({tr("integrator: %1").arg(integrator_->currentText()),
                 [i](Scenario& s) { s.sim.integrator = i; }, true});
  });

  auto* presets = new QHBoxLayout;
  auto* paper = new QPushButton(tr("Paper setting"), this);
  paper->setToolTip(tr("RK4 with h = 10⁻⁶ s, as in the paper (Section 3)"));
  auto* fast = new QPushButton(tr("Fast setting"), this);
  fast->setToolTip(
      tr("DOPRI5 with rtol 10⁻⁵, atol 10⁻⁷, max step 2·10⁻⁴ s: the same curves "
         "(max |Δθ| ≈ 10⁻⁷ rad on Figure 2) in a fraction of the time (docs/model.md). In closed "
         "loop the controller then runs at 10 kHz with zero-order hold."));
  presets->addWidget(paper);
  presets->addWidget(fast);
  layout->addLayout(presets);
  connect(paper, &QPushButton::clicked, this, [this] {
    showIntegrator(IntegratorType::kRk4);
    emit edited({tr("paper setting"),
                 [](Scenario& s) {
                   s.sim.integrator = IntegratorType::kRk4;
                   s.sim.dt = 1e-6;
                 },
                 true});
  });
  connect(fast, &QPushButton::clicked, this, [this] {
    showIntegrator(IntegratorType::kDopri5);
    emit edited(fastSetting());
  });

  for (auto [slider, path] :
       {std::pair{&dt_, "sim.dt"}, {&output_dt_, "sim.output_dt"}, {&duration_, "sim.duration"}}) {
    *slider = new KeySlider(path, this);
    layout->addWidget(*slider);
    connect(*slider, &KeySlider::edited, this, &SimPanel::edited);
  }
  every_step_ = new QCheckBox(tr("Record every step"), this);
  every_step_->setObjectName(QStringLiteral("sim.every_step"));
  layout->addWidget(every_step_);
  // Through the output step's own edit (sim.output_dt = sim.dt): one sample per RK4 step, so the
  // plots show the SMC torque switching at 1 µs instead of aliasing it away at 10 kHz.
  connect(every_step_, &QCheckBox::clicked, this, [this](bool every) {
    const double coarse = coarse_output_dt_s_;
    emit edited({every ? tr("record every step") : tr("output step %1 s").arg(coarse),
                 [every, coarse](Scenario& s) { s.sim.output_dt = every ? s.sim.dt : coarse; },
                 true});
  });
  layout->addStretch(1);
}

ScenarioEdit SimPanel::fastSetting() {
  return {tr("fast setting"),
          [](Scenario& s) {
            s.sim.integrator = IntegratorType::kDopri5;
            s.sim.rtol = 1e-5;
            s.sim.atol = 1e-7;
            s.sim.max_dt = 2e-4;
            // An error-controlled step needs a controller period: 10 kHz with zero-order hold.
            if (s.closed_loop() && s.loop.sample_period == 0.0) s.loop.sample_period = 1e-4;
          },
          true};
}

ParamSlider* SimPanel::duration() const {
  return duration_;
}

void SimPanel::setScenario(const Scenario& s) {
  integrator_->setCurrentIndex(integrator_->findData(static_cast<int>(s.sim.integrator)));
  for (KeySlider* slider : {dt_, output_dt_, duration_}) slider->setValue(slider->key().get(s));
  if (s.sim.output_dt != s.sim.dt) coarse_output_dt_s_ = s.sim.output_dt;
  every_step_->setChecked(s.sim.output_dt == s.sim.dt);
  showIntegrator(s.sim.integrator);
}

void SimPanel::showIntegrator(IntegratorType integrator) {
  // The window shows the scenario again only on loads and refusals: the panel's own edits of the
  // integrator (the box, the two settings) update the check box here.
  const bool fixed_step = integrator == IntegratorType::kRk4;
  if (!fixed_step) every_step_->setChecked(false);
  every_step_->setEnabled(fixed_step);
  every_step_->setToolTip(
      fixed_step ? tr("One sample per integration step (output step = step): the plots draw the "
                      "band of a chattering torque and show the raw samples when zoomed in; a "
                      "long run keeps its raw samples in a temporary file")
                 : tr("Only for the fixed-step RK4 integrator: DOPRI5's step changes as it goes"));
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
