#pragma once
// The paper's Table 2 beside this model's step responses: response time, stationary error and
// overshoot of LMIDOB+SMC and SMC at constant and variable stiffness. The model's columns are
// measured on the Table 2 study's last run (with the gains in effect); for any other study they are
// empty and a button opens the Table 2 study.
#include <QWidget>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/run_result.hpp"

class QLabel;
class QPushButton;
class QTableWidget;

namespace vsa::widgets {

class Table2View : public QWidget {
  Q_OBJECT

 public:
  explicit Table2View(QWidget* parent = nullptr);
  // runs[i] is the result of study.variants[i].
  void setResults(const Study& study, const std::vector<workbench::RunResult>& runs);
  QTableWidget* table() const { return table_; }
  bool measured() const { return measured_; }

 signals:
  void openTable2Requested();

 private:
  void clearModel(const QString& why);

  QTableWidget* table_ = nullptr;
  QLabel* note_ = nullptr;
  QPushButton* open_ = nullptr;
  bool measured_ = false;
};

// The name of the shipped Table 2 study (resources/studies/table2_step_response.json).
inline constexpr const char* kTable2StudyName = "table2";

}  // namespace vsa::widgets
