#include "vsa/widgets/plant_panel.hpp"

#include <QCheckBox>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <array>
#include <cmath>

namespace vsa::widgets {

namespace {

struct Row {
  const char* symbol;
  const char* unit;
  const char* tip;
  double& (*ref)(Scenario&);
};

const std::array<Row, 14>& rows() {
  static const std::array<Row, 14> r = {{
      {"J", "kg·m²", "Load inertia (Eq. 1)", [](Scenario& s) -> double& { return s.plant.J; }},
      {"C", "N·m·s/rad", "Load damping (Eq. 1)", [](Scenario& s) -> double& { return s.plant.C; }},
      {"m", "kg", "Mass of the lower leg (Table 1)",
       [](Scenario& s) -> double& { return s.plant.m; }},
      {"L1", "m", "Axis to centre of mass", [](Scenario& s) -> double& { return s.plant.L1; }},
      {"J_pm", "kg·m²", "Position-motor inertia (Table 1)",
       [](Scenario& s) -> double& { return s.plant.J_pm; }},
      {"C_pm", "N·m·s/rad", "Position-motor damping (Table 1)",
       [](Scenario& s) -> double& { return s.plant.C_pm; }},
      {"K_a", "N·m/rad", "Transmission stiffness (Table 1)",
       [](Scenario& s) -> double& { return s.plant.K_a; }},
      {"C_a", "N·m·s/rad", "Transmission damping (Table 1)",
       [](Scenario& s) -> double& { return s.plant.C_a; }},
      {"δ0", "N·m/rad", "LuGre bristle stiffness (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.delta0; }},
      {"δ1", "N·m·s/rad", "LuGre bristle damping (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.delta1; }},
      {"δ2", "N·m·s/rad", "LuGre viscous coefficient (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.delta2; }},
      {"T_c1", "N·m", "Coulomb torque (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.T_c; }},
      {"T_s1", "N·m", "Static torque (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.T_s; }},
      {"θ̇_s", "rad/s", "Stribeck velocity (Eq. 3)",
       [](Scenario& s) -> double& { return s.friction.v_s; }},
  }};
  return r;
}

}  // namespace

PlantPanel::PlantPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  friction_ = new QCheckBox(tr("LuGre friction T_f1 (Eq. 3)"), this);
  gravity_ = new QCheckBox(tr("Gravity m·g·L1·sin θ"), this);
  friction_->setToolTip(tr("Friction on the load: T_d = T_dd + T_f1"));
  gravity_->setToolTip(tr("Gravity torque on the lower leg (Eq. 1)"));
  layout->addWidget(friction_);
  layout->addWidget(gravity_);
  connect(friction_, &QCheckBox::clicked, this, [this](bool on) {
    emit edited({on ? tr("friction on") : tr("friction off"),
                 [on](Scenario& s) { s.friction.enabled = on; }, false});
  });
  connect(gravity_, &QCheckBox::clicked, this, [this](bool on) {
    emit edited(
        {on ? tr("gravity on") : tr("gravity off"), [on](Scenario& s) { s.gravity = on; }, false});
  });

  table_ = new QTableWidget(static_cast<int>(rows().size()), 2, this);
  table_->setHorizontalHeaderLabels({tr("value"), tr("unit")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(20);
  for (int i = 0; i < static_cast<int>(rows().size()); ++i) {
    const Row& r = rows()[static_cast<std::size_t>(i)];
    auto* head = new QTableWidgetItem(QString::fromUtf8(r.symbol));
    head->setToolTip(tr(r.tip));
    table_->setVerticalHeaderItem(i, head);
    auto* unit = new QTableWidgetItem(QString::fromUtf8(r.unit));
    unit->setFlags(Qt::ItemIsEnabled);
    table_->setItem(i, 1, unit);
    table_->setItem(i, 0, new QTableWidgetItem);
    table_->item(i, 0)->setToolTip(tr(r.tip));
  }
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (loading_ || column != 0) return;
    const Row& r = rows()[static_cast<std::size_t>(row)];
    bool ok = false;
    const double v = table_->item(row, 0)->text().toDouble(&ok);
    const QString what =
        QStringLiteral("%1 = %2").arg(QString::fromUtf8(r.symbol), table_->item(row, 0)->text());
    if (!ok) {
      // Not a number: the window reports it through the validation of a NaN value.
      emit edited({what, [ref = r.ref](Scenario& s) { ref(s) = std::nan(""); }, false});
      return;
    }
    emit edited({what, [ref = r.ref, v](Scenario& s) { ref(s) = v; }, false});
  });

  reset_ = new QPushButton(tr("Reset to the paper's values"), this);
  reset_->setToolTip(tr("Table 1 and the defaults documented in docs/model.md"));
  layout->addWidget(reset_);
  connect(reset_, &QPushButton::clicked, this, [this] {
    emit edited({tr("plant parameters reset to %1").arg(paper_label_),
                 [plant = paper_plant_, friction = paper_friction_](Scenario& s) {
                   const bool on = s.friction.enabled;
                   s.plant = plant;
                   s.friction = friction;
                   s.friction.enabled = on;
                 },
                 false});
  });
}

void PlantPanel::setPaperValues(const Scenario& s, const QString& label) {
  paper_plant_ = s.plant;
  paper_friction_ = s.friction;
  paper_label_ = label;
  reset_->setText(tr("Reset to %1").arg(label));
  reset_->setToolTip(tr("The plant and friction parameters of %1 (Table 1 where the paper gives "
                        "them; docs/model.md for the others)")
                         .arg(label));
}

void PlantPanel::setScenario(const Scenario& s) {
  loading_ = true;
  friction_->setChecked(s.friction.enabled);
  gravity_->setChecked(s.gravity);
  Scenario copy = s;
  for (int i = 0; i < static_cast<int>(rows().size()); ++i) {
    table_->item(i, 0)->setText(
        QString::number(rows()[static_cast<std::size_t>(i)].ref(copy), 'g', 6));
  }
  loading_ = false;
}

}  // namespace vsa::widgets
