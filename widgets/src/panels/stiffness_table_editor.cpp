#include "vsa/widgets/panels/stiffness_table_editor.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <stdexcept>

namespace vsa::widgets {

namespace {

// The user's locale first ("1,5" in German), then the C locale ("1.5" everywhere).
bool parse_number(const QTableWidgetItem* item, double* value) {
  if (item == nullptr) return false;
  const QString text = item->text().trimmed();
  bool ok = false;
  *value = QLocale().toDouble(text, &ok);
  if (!ok) *value = text.toDouble(&ok);
  return ok && std::isfinite(*value);
}

}  // namespace

StiffnessTableEditor::StiffnessTableEditor(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  over_ = new QComboBox(this);
  over_->addItem(tr("K over time t"), true);
  over_->addItem(tr("K over the load angle θ"), false);
  over_->setToolTip(tr("What the first column is: time (s) or the load angle θ (rad)"));
  layout->addWidget(over_);

  grid_ = new QTableWidget(0, 2, this);
  grid_->verticalHeader()->setVisible(false);
  grid_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  grid_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  grid_->setMinimumHeight(120);
  grid_->setToolTip(tr("Points of the piecewise-linear K; K is held constant beyond the ends"));
  layout->addWidget(grid_, 1);

  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add point"), this);
  auto* remove = new QPushButton(tr("Remove point"), this);
  add->setObjectName(QStringLiteral("add_point"));
  remove->setObjectName(QStringLiteral("remove_point"));
  remove->setToolTip(tr("Removes the selected point (the last one when none is selected)"));
  buttons->addWidget(add);
  buttons->addWidget(remove);
  layout->addLayout(buttons);

  problem_ = new QLabel(this);
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #c0392b;"));
  problem_->setVisible(false);
  layout->addWidget(problem_);

  connect(over_, &QComboBox::activated, this, [this] {
    updateHeaders();
    onEdited();
  });
  connect(grid_, &QTableWidget::cellChanged, this, [this] {
    if (!filling_) onEdited();
  });
  connect(add, &QPushButton::clicked, this, [this] {
    // A new last point one step beyond the current last one, with its K.
    const int n = grid_->rowCount();
    double x = 0.0, k = 100.0, step = 1.0;
    if (n > 0 && parse_number(grid_->item(n - 1, 0), &x)) {
      double before = x - 1.0;
      if (n > 1 && parse_number(grid_->item(n - 2, 0), &before)) step = x - before;
      x += step > 0.0 ? step : 1.0;
      parse_number(grid_->item(n - 1, 1), &k);
    }
    filling_ = true;
    grid_->insertRow(n);
    setRow(n, x, k);
    filling_ = false;
    onEdited();
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    const int row = grid_->currentRow() >= 0 ? grid_->currentRow() : grid_->rowCount() - 1;
    if (row < 0) return;
    grid_->removeRow(row);
    onEdited();
  });
  updateHeaders();
}

void StiffnessTableEditor::setTable(const StiffnessTable& table) {
  filling_ = true;
  over_->setCurrentIndex(over_->findData(table.over_time));
  grid_->setRowCount(static_cast<int>(table.x.size()));
  for (std::size_t i = 0; i < table.x.size(); ++i)
    setRow(static_cast<int>(i), table.x[i], table.K[i]);
  filling_ = false;
  updateHeaders();
  problem_->clear();
  problem_->setVisible(false);
}

void StiffnessTableEditor::setRow(int row, double x, double K) {
  grid_->setItem(row, 0, new QTableWidgetItem(QString::number(x, 'g', 6)));
  grid_->setItem(row, 1, new QTableWidgetItem(QString::number(K, 'g', 6)));
}

QString StiffnessTableEditor::problem() const {
  return problem_->text();
}

void StiffnessTableEditor::updateHeaders() {
  const bool over_time = over_->currentData().toBool();
  grid_->setHorizontalHeaderLabels(
      {over_time ? tr("t [s]") : tr("θ [rad]"), QStringLiteral("K [N·m/rad]")});
}

void StiffnessTableEditor::onEdited() {
  StiffnessTable table;
  table.over_time = over_->currentData().toBool();
  QString problem;
  for (int row = 0; row < grid_->rowCount() && problem.isEmpty(); ++row) {
    double x = 0.0, k = 0.0;
    if (!parse_number(grid_->item(row, 0), &x) || !parse_number(grid_->item(row, 1), &k)) {
      problem = tr("Row %1 is not a pair of numbers").arg(row + 1);
    } else if (k < 0.0) {
      problem = tr("Row %1: K must not be negative").arg(row + 1);
    }
    table.x.push_back(x);
    table.K.push_back(k);
  }
  if (problem.isEmpty()) {
    try {
      table = StiffnessProfile::table(table, StiffnessDrive::kLoadAngle).table_data();
    } catch (const std::invalid_argument& e) {
      problem = QString::fromUtf8(e.what());
    }
  }
  problem_->setText(problem.isEmpty() ? QString() : tr("Not applied: %1").arg(problem));
  problem_->setVisible(!problem.isEmpty());
  if (problem.isEmpty()) emit tableEdited(table);
}

StiffnessTable sample_table(const StiffnessProfile& profile, double duration_s, int points) {
  StiffnessTable table;
  table.over_time = !profile.angle_dependent();
  const double lo = table.over_time ? 0.0 : -1.0;  // s or rad
  const double hi = table.over_time ? std::max(duration_s, 1e-3) : 1.0;
  for (int i = 0; i < points; ++i) {
    const double x = lo + (hi - lo) * i / (points - 1);
    table.x.push_back(x);
    table.K.push_back(table.over_time ? profile.stiffness(x, 0.0, 0.0)
                                      : profile.stiffness(0.0, x, x));
  }
  return table;
}

}  // namespace vsa::widgets
