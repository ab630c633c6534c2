#pragma once
// The signals a plot can draw (issue 16, a free layout): every column of vsa::Sample, which the
// runs and the pinned reference all carry, and each imported log those of its file. A signal is
// dragged into a panel of the Live or Study plot (PlotView::kSignalMime), or put there from its
// context menu: into one of the shown plot's panels, or into a new one.
#include <QString>
#include <QWidget>
#include <vector>

#include "vsa/workbench/imported_log.hpp"
#include "vsa/workbench/plot_layout.hpp"

class QLabel;
class QListWidget;

namespace vsa::widgets {

class SignalList : public QWidget {
  Q_OBJECT

 public:
  explicit SignalList(QWidget* parent = nullptr);

  // Which sources carry the columns (the tooltips say): the runs always, the reference when one
  // is pinned, each log its own columns.
  void setSources(bool reference, const std::vector<workbench::LogOverlay>& logs);
  // The plot the menu puts signals into ("Live", "Study") with its panels; an empty name: the
  // shown tab has no free layout.
  void setTarget(const QString& plot, const workbench::PanelLayout& panels);
  // Its drags carry the column (list()->model()->mimeData of the row, as a drag takes it).
  QListWidget* list() const { return list_; }

 signals:
  void editRequested(const vsa::workbench::LayoutEdit& edit);

 private:
  void showMenu(const QPoint& pos);

  QLabel* hint_ = nullptr;
  QListWidget* list_ = nullptr;
  QString plot_;
  workbench::PanelLayout panels_;
};

}  // namespace vsa::widgets
