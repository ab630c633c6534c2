#include "vsa/widgets/plots/signal_list.hpp"

#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QVBoxLayout>
#include <algorithm>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

namespace {

// A list whose drags carry the column's CSV name as PlotView::kSignalMime.
class DragList : public QListWidget {
 public:
  using QListWidget::QListWidget;

 protected:
  QStringList mimeTypes() const override { return {QLatin1String(PlotView::kSignalMime)}; }
  QMimeData* mimeData(const QList<QListWidgetItem*>& items) const override {
    if (items.isEmpty()) return nullptr;
    auto* mime = new QMimeData;
    mime->setData(QLatin1String(PlotView::kSignalMime),
                  items.front()->data(Qt::UserRole).toString().toUtf8());
    mime->setText(items.front()->text());
    return mime;
  }
};

}  // namespace

SignalList::SignalList(QWidget* parent) : QWidget(parent) {
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("signals.hint"));
  hint_->setWordWrap(true);
  list_ = new DragList(this);
  list_->setObjectName(QStringLiteral("signals.list"));
  list_->setDragEnabled(true);
  list_->setDragDropMode(QAbstractItemView::DragOnly);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  list_->setContextMenuPolicy(Qt::CustomContextMenu);
  // Each row whole at the dock's width: its meaning wraps instead of running off the side.
  list_->setWordWrap(true);
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setResizeMode(QListView::Adjust);
  for (const SampleColumn& c : kSampleColumns) {
    if (c.name == "t") continue;  // the time axis
    auto* item = new QListWidgetItem(
        QStringLiteral("%1 [%2] — %3").arg(utf8(c.symbol), utf8(c.unit), utf8(c.doc)), list_);
    item->setData(Qt::UserRole, utf8(c.name));
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(hint_);
  layout->addWidget(list_, 1);
  connect(list_, &QWidget::customContextMenuRequested, this, &SignalList::showMenu);
  setSources(false, {});
  setTarget(QString(), {});
}

void SignalList::setSources(bool reference, const std::vector<workbench::LogOverlay>& logs) {
  for (int row = 0; row < list_->count(); ++row) {
    QListWidgetItem* item = list_->item(row);
    const std::string name = item->data(Qt::UserRole).toString().toStdString();
    QStringList in{tr("the live run and the study's runs")};
    if (reference) in << tr("the pinned reference");
    for (const workbench::LogOverlay& o : logs) {
      const auto& cols = o.log.columns;
      if (std::find(cols.begin(), cols.end(), name) != cols.end()) {
        in << QString::fromStdString(o.log.label);
      }
    }
    item->setToolTip(
        tr("%1 (%2) in %3")
            .arg(item->text(), QString::fromStdString(name), in.join(QStringLiteral(", "))));
  }
}

void SignalList::setTarget(const QString& plot, const workbench::PanelLayout& panels) {
  plot_ = plot;
  panels_ = panels;
  hint_->setText(plot.isEmpty()
                     ? tr("Show the Live or the Study tab, then drag a signal into a panel of "
                          "its plot, or right-click a signal.")
                     : tr("Drag a signal into a panel of the %1 plot (below a panel's data: a new "
                          "panel), or right-click it. Right-click a panel for its own menu.")
                           .arg(plot));
}

void SignalList::showMenu(const QPoint& pos) {
  QListWidgetItem* item = list_->itemAt(pos);
  if (item == nullptr) return;
  const std::string column = item->data(Qt::UserRole).toString().toStdString();
  auto* menu = new QMenu(this);
  menu->setObjectName(QStringLiteral("signals.menu"));
  menu->setAttribute(Qt::WA_DeleteOnClose);
  if (plot_.isEmpty()) {
    QAction* none = menu->addAction(tr("Show the Live or the Study tab first"));
    none->setEnabled(false);
  } else {
    using Kind = workbench::LayoutEdit::Kind;
    for (std::size_t i = 0; i < panels_.size(); ++i) {
      const PlotSpec& p = panels_[i];
      QAction* a = menu->addAction(
          tr("Into %1 panel %2 (%3)").arg(plot_).arg(i + 1).arg(QString::fromStdString(p.title)));
      a->setObjectName(QStringLiteral("signals.add.%1").arg(i));
      connect(a, &QAction::triggered, this, [this, i, column] {
        emit editRequested({Kind::kAddSignal, i, 0, column});
      });
    }
    QAction* fresh =
        menu->addAction(tr("Into a new panel at the bottom of the %1 plot").arg(plot_));
    fresh->setObjectName(QStringLiteral("signals.new"));
    connect(fresh, &QAction::triggered, this, [this, column] {
      emit editRequested({Kind::kNewPanel, 0, panels_.size(), column});
    });
  }
  menu->popup(list_->viewport()->mapToGlobal(pos));
}

}  // namespace vsa::widgets
