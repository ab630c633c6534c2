#pragma once
// Plant panel: friction (LuGre, Eq. 3) and gravity on/off, the editable parameter table of Eq. 1
// and Table 1, and a button that restores the paper's values.
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/scenario_edit.hpp"

class QCheckBox;
class QTableWidget;

namespace vsa::widgets {

class PlantPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlantPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);

  QCheckBox* friction() const { return friction_; }
  QCheckBox* gravity() const { return gravity_; }
  QTableWidget* table() const { return table_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  QCheckBox* friction_ = nullptr;
  QCheckBox* gravity_ = nullptr;
  QTableWidget* table_ = nullptr;
  bool loading_ = false;
};

}  // namespace vsa::widgets
