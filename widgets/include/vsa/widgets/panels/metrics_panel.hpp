#pragma once
// Metrics panel: the step, tracking and chattering metrics of each run side by side (one column per
// run), the same numbers `vsa-sim run --summary` prints; for the Table 2 study this is Table 2.
// In a narrow dock the metric names give way (the full name in their tooltip) so that the first
// run's values stay in view; the other runs scroll.
#include <QWidget>
#include <vector>

#include "vsa/workbench/run_result.hpp"

class QTableWidget;

namespace vsa::widgets {

class MetricsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MetricsPanel(QWidget* parent = nullptr);
  // One column per run: its label and its vsa::summarize.
  void setColumns(const std::vector<workbench::MetricsColumn>& columns);
  QTableWidget* table() const { return table_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitNames();

  QTableWidget* table_ = nullptr;
};

}  // namespace vsa::widgets
