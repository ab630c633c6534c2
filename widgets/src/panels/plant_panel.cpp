#include "vsa/widgets/panels/plant_panel.hpp"

#include <QCheckBox>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <iterator>
#include <string_view>

#include "vsa/core/keys.hpp"
#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

namespace {

// The rows of the table, by key: symbol, unit and tooltip come from the key registry.
constexpr std::string_view kRowKeys[] = {
    "plant.J",         "plant.C",      "plant.m",      "plant.L1",        "plant.J_pm",
    "plant.C_pm",      "plant.K_a",    "plant.C_a",    "friction.delta0", "friction.delta1",
    "friction.delta2", "friction.T_c", "friction.T_s", "friction.v_s"};

const ScenarioKey& row_key(int row) {
  return scenario_key(kRowKeys[static_cast<std::size_t>(row)]);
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

  constexpr int kRows = static_cast<int>(std::size(kRowKeys));
  table_ = new QTableWidget(kRows, 2, this);
  table_->setHorizontalHeaderLabels({tr("value"), tr("unit")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(20);
  for (int i = 0; i < kRows; ++i) {
    const ScenarioKey& k = row_key(i);
    const QString tip = QStringLiteral("%1<br><tt>%2</tt>").arg(utf8(k.doc), utf8(k.path));
    auto* head = new QTableWidgetItem(utf8(k.symbol));
    head->setToolTip(tip);
    table_->setVerticalHeaderItem(i, head);
    auto* unit = new QTableWidgetItem(utf8(k.unit));
    unit->setFlags(Qt::ItemIsEnabled);
    table_->setItem(i, 1, unit);
    table_->setItem(i, 0, new QTableWidgetItem);
    table_->item(i, 0)->setToolTip(tip);
  }
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (loading_ || column != 0) return;
    const ScenarioKey& k = row_key(row);
    bool ok = false;
    const double v = table_->item(row, 0)->text().toDouble(&ok);
    const QString what = QStringLiteral("%1 = %2").arg(utf8(k.path), table_->item(row, 0)->text());
    // Not a number: the window reports it through the validation of a NaN value.
    emit edited({what, [set = k.set, v = ok ? v : std::nan("")](Scenario& s) { set(s, v); },
                 k.restarts_run});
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
  for (int i = 0; i < table_->rowCount(); ++i) {
    table_->item(i, 0)->setText(QString::number(row_key(i).get(s), 'g', 6));
  }
  loading_ = false;
}

}  // namespace vsa::widgets
