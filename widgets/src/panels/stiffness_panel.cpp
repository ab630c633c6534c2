#include "vsa/widgets/panels/stiffness_panel.hpp"

#include <qcustomplot.h>
#include <QComboBox>
#include <QVBoxLayout>
#include <utility>

#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/panels/stiffness_table_editor.hpp"

namespace vsa::widgets {

StiffnessPanel::StiffnessPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  mode_ = new QComboBox(this);
  mode_->addItem(tr("Constant K0"), static_cast<int>(StiffnessMode::kConstant));
  mode_->addItem(tr("Sine K0 + A·sin(2πft)"), static_cast<int>(StiffnessMode::kSine));
  mode_->addItem(tr("Cam mechanism K(θ) (Eq. 2)"), static_cast<int>(StiffnessMode::kMechanism));
  mode_->addItem(tr("Table of points K(t) or K(θ)"), static_cast<int>(StiffnessMode::kTable));
  mode_->setToolTip(tr("How the stiffness K of the variable stiffness mechanism varies"));
  layout->addWidget(mode_);
  for (auto [slider, path] : {std::pair{&K0_, "stiffness.K0"},
                              {&amplitude_, "stiffness.amplitude"},
                              {&frequency_, "stiffness.frequency_hz"}}) {
    *slider = new KeySlider(path, this);
    layout->addWidget(*slider);
    // One key changes; the rest of the profile (phase, geometry, table) is kept.
    connect(*slider, &KeySlider::edited, this, [this](const ScenarioEdit& edit) {
      Scenario shown;
      shown.stiffness = loaded_;
      edit.apply(shown);
      loaded_ = shown.stiffness;
      updatePreview();
      emit edited(edit);
    });
  }
  table_ = new StiffnessTableEditor(this);
  layout->addWidget(table_);
  connect(table_, &StiffnessTableEditor::tableEdited, this, [this](const StiffnessTable& t) {
    table_points_ = t;
    emitProfile(tr("stiffness table"));
  });
  connect(mode_, &QComboBox::activated, this, [this] {
    if (currentMode() == StiffnessMode::kTable && loaded_.mode() != StiffnessMode::kTable) {
      // No table yet: start from the profile in use, so that switching changes nothing until
      // the user edits a point.
      table_points_ = sample_table(loaded_, duration_);
      table_->setTable(table_points_);
    }
    updateEnabled();
    emitProfile(tr("stiffness: %1").arg(mode_->currentText()));
  });

  preview_ = new QCustomPlot(this);
  preview_->setMinimumHeight(110);
  preview_->addGraph();
  preview_->graph(0)->setPen(QPen(QColor(44, 160, 44), 1.5));
  preview_->yAxis->setLabel(QStringLiteral("K [N·m/rad]"));
  preview_->setToolTip(tr("Preview of the stiffness profile"));
  layout->addWidget(preview_, 1);
}

ParamSlider* StiffnessPanel::K0() const {
  return K0_;
}
ParamSlider* StiffnessPanel::amplitude() const {
  return amplitude_;
}
ParamSlider* StiffnessPanel::frequency() const {
  return frequency_;
}

void StiffnessPanel::setScenario(const Scenario& s) {
  loaded_ = s.stiffness;
  duration_ = s.sim.duration;
  if (s.stiffness.mode() == StiffnessMode::kTable) {
    table_points_ = s.stiffness.table_data();
    table_->setTable(table_points_);
  }
  mode_->setCurrentIndex(mode_->findData(static_cast<int>(s.stiffness.mode())));
  K0_->setValue(s.stiffness.K0());
  amplitude_->setValue(s.stiffness.amplitude());
  if (s.stiffness.frequency_hz() > 0.0) frequency_->setValue(s.stiffness.frequency_hz());
  updateEnabled();
  updatePreview();
}

StiffnessMode StiffnessPanel::currentMode() const {
  return static_cast<StiffnessMode>(mode_->currentData().toInt());
}

// The profile in use with the chosen mode (and the editor's points for a table): the other
// settings are kept, so switching modes back and forth loses nothing.
StiffnessProfile StiffnessPanel::profileFromControls() const {
  StiffnessSettings k = loaded_.settings();
  k.mode = currentMode();
  if (k.mode == StiffnessMode::kTable) k.table = table_points_;  // the editor checked them
  return StiffnessProfile::from_settings(std::move(k));
}

void StiffnessPanel::emitProfile(const QString& what) {
  const StiffnessProfile p = profileFromControls();
  loaded_ = p;
  updatePreview();
  emit edited({what, [p](Scenario& s) { s.stiffness = p; }, false});
}

void StiffnessPanel::updateEnabled() {
  const StiffnessMode m = currentMode();
  K0_->setEnabled(m == StiffnessMode::kConstant || m == StiffnessMode::kSine);
  amplitude_->setEnabled(m == StiffnessMode::kSine);
  frequency_->setEnabled(m == StiffnessMode::kSine);
  table_->setVisible(m == StiffnessMode::kTable);
}

void StiffnessPanel::updatePreview() {
  constexpr int n = 200;
  QVector<double> x(n), k(n);
  const bool over_angle = loaded_.angle_dependent();
  const double span = over_angle ? 1.0 : duration_;  // rad or s
  for (int i = 0; i < n; ++i) {
    x[i] = over_angle ? -span + 2.0 * span * i / (n - 1) : span * i / (n - 1);
    k[i] = over_angle ? loaded_.stiffness(0.0, x[i], x[i]) : loaded_.stiffness(x[i], 0.0, 0.0);
  }
  preview_->graph(0)->setData(x, k, true);
  preview_->xAxis->setLabel(over_angle ? QStringLiteral("θ [rad]") : QStringLiteral("t [s]"));
  preview_->rescaleAxes();
  const QCPRange r = preview_->yAxis->range();
  preview_->yAxis->setRange(std::min(0.0, r.lower), std::max(r.upper * 1.1, 1.0));
  preview_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace vsa::widgets
