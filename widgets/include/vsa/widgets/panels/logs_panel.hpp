#pragma once
// Logs panel (issue 16): imports bench logs and run CSVs to lay beside the study's runs, and for
// each one shows what it holds and sets where it lies in time: an offset typed in seconds, or
// Align (its arm, or its first row, at t = 0). Displays the model's logs and forwards the
// user's requests; the reading and the offsets are the model's (workbench::Workbench).
#include <QWidget>
#include <vector>

#include "vsa/workbench/imported_log.hpp"

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;

namespace vsa::widgets {

class LogsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogsPanel(QWidget* parent = nullptr);
  // One row per log. The same number of logs as shown: the rows are updated in place (an
  // offset being typed keeps its spin box); another number: the rows are made again.
  void setLogs(const std::vector<workbench::LogOverlay>& logs);
  QPushButton* importButton() const { return import_; }

 signals:
  void importRequested(const QString& path);
  void offsetChanged(int index, double offset_s);
  void alignRequested(int index);
  void removeRequested(int index);

 private:
  struct Row {
    QLabel* label = nullptr;
    QDoubleSpinBox* offset = nullptr;
    QPushButton* align = nullptr;
    QPushButton* remove = nullptr;
  };
  void addRow(int index);
  static void fillRow(Row& row, const workbench::LogOverlay& log);

  QPushButton* import_ = nullptr;
  QLabel* empty_ = nullptr;
  QWidget* rows_widget_ = nullptr;
  QGridLayout* grid_ = nullptr;
  std::vector<Row> rows_;
};

}  // namespace vsa::widgets
