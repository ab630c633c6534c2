#pragma once
// Plant panel: friction (LuGre, Eq. 3) and gravity on/off, the editable parameter table of Eq. 1
// and Table 1, and a button that restores the paper's values.
#include <QWidget>

#include "vsa/core/scenario.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

class QCheckBox;
class QPushButton;
class QTableWidget;

namespace vsa::widgets {

class PlantPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlantPanel(QWidget* parent = nullptr);
  void setScenario(const Scenario& s);
  // What "Reset" restores: the plant and friction of the open study (named `label`, e.g.
  // "Figure 7's values"); by default Table 1 and the defaults of docs/model.md.
  void setPaperValues(const Scenario& s, const QString& label);

  QCheckBox* friction() const { return friction_; }
  QCheckBox* gravity() const { return gravity_; }
  QTableWidget* table() const { return table_; }
  QPushButton* resetButton() const { return reset_; }

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  QCheckBox* friction_ = nullptr;
  QCheckBox* gravity_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* reset_ = nullptr;
  PlantParams paper_plant_{};
  FrictionParams paper_friction_{};
  QString paper_label_ = tr("the paper's values");
  bool loading_ = false;
};

}  // namespace vsa::widgets
