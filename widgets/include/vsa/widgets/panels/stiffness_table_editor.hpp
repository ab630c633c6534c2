#pragma once
// Editor of a piecewise-linear stiffness table: K over time or over the load angle, one row per
// point, with rows added and removed. Emits a table only when it is valid (at least two points,
// strictly increasing x, finite x, K ≥ 0); otherwise it says what is wrong and emits nothing.
#include <QWidget>

#include "vsa/core/stiffness.hpp"

class QComboBox;
class QLabel;
class QTableWidget;

namespace vsa::widgets {

class StiffnessTableEditor : public QWidget {
  Q_OBJECT

 public:
  explicit StiffnessTableEditor(QWidget* parent = nullptr);

  // Shows `table` (no signal).
  void setTable(const StiffnessTable& table);
  QTableWidget* grid() const { return grid_; }
  QComboBox* over() const { return over_; }
  // Empty while the table is valid; else what is wrong with it.
  QString problem() const;

 signals:
  void tableEdited(const vsa::StiffnessTable& table);

 private:
  void onEdited();
  void setRow(int row, double x, double K);  // cells only; the caller sets filling_ and emits
  void updateHeaders();

  QComboBox* over_ = nullptr;
  QTableWidget* grid_ = nullptr;
  QLabel* problem_ = nullptr;
  bool filling_ = false;  // setTable is writing the cells
};

// A table that reproduces `profile` at `points` points: over the load angle (±1 rad) for an
// angle-dependent profile, else over time [0, duration_s]. The start of a table the user edits.
StiffnessTable sample_table(const StiffnessProfile& profile, double duration_s, int points = 9);

}  // namespace vsa::widgets
