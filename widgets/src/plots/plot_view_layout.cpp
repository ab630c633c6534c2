// PlotView's free layout (issue 16, item 4): the panel's context menu and the signals dropped on
// it. The view asks for an edit; the model applies it and the view is laid out again.
#include <qcustomplot.h>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMenu>
#include <QMimeData>
#include <string>

#include "vsa/core/sample.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

namespace {

using Kind = workbench::LayoutEdit::Kind;

QString column_text(const SampleColumn& c) {
  return QStringLiteral("%1 [%2] — %3").arg(utf8(c.symbol), utf8(c.unit), utf8(c.doc));
}

std::string signal_of(const QMimeData* mime) {
  if (mime == nullptr || !mime->hasFormat(QLatin1String(PlotView::kSignalMime))) return {};
  const std::string name = mime->data(QLatin1String(PlotView::kSignalMime)).toStdString();
  return find_sample_column(name) != nullptr ? name : std::string();
}

}  // namespace

void PlotView::setLayoutEditable(bool on) {
  editable_ = on;
  setAcceptDrops(on);
  plot_->setContextMenuPolicy(on ? Qt::CustomContextMenu : Qt::DefaultContextMenu);
  disconnect(plot_, &QWidget::customContextMenuRequested, this, nullptr);
  if (on) {
    connect(plot_, &QWidget::customContextMenuRequested, this, &PlotView::showPanelMenu);
  }
}

int PlotView::panelAt(const QPoint& pos) const {
  const QPoint at = plot_->mapFrom(this, pos);
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const QRect row = panels_[i].rect->outerRect();
    if (at.y() >= row.top() && at.y() <= row.bottom()) return static_cast<int>(i);
  }
  return -1;
}

workbench::LayoutEdit PlotView::dropEdit(const QPoint& pos, const std::string& column) const {
  const int panel = panelAt(pos);
  if (panel < 0) return {Kind::kNewPanel, 0, panels_.size(), column};
  const QPoint at = plot_->mapFrom(this, pos);
  const std::size_t p = static_cast<std::size_t>(panel);
  // Below the data (the time axis's ticks and label): a panel of its own under this one.
  if (at.y() > panels_[p].rect->rect().bottom()) return {Kind::kNewPanel, 0, p + 1, column};
  return {Kind::kAddSignal, p, 0, column};
}

void PlotView::dragEnterEvent(QDragEnterEvent* event) {
  if (editable_ && !signal_of(event->mimeData()).empty()) {
    event->acceptProposedAction();
  } else {
    event->ignore();
  }
}

void PlotView::dragMoveEvent(QDragMoveEvent* event) {
  if (editable_ && !signal_of(event->mimeData()).empty()) {
    event->acceptProposedAction();
  } else {
    event->ignore();
  }
}

void PlotView::dropEvent(QDropEvent* event) {
  const std::string column = editable_ ? signal_of(event->mimeData()) : std::string();
  if (column.empty()) {
    event->ignore();
    return;
  }
  event->acceptProposedAction();
  emit layoutEditRequested(dropEdit(event->position().toPoint(), column));
}

void PlotView::showPanelMenu(const QPoint& plot_pos) {
  const QPoint pos = plot_->mapTo(this, plot_pos);
  const int panel = panelAt(pos);
  auto* menu = new QMenu(this);
  menu->setObjectName(QStringLiteral("plot.panel_menu"));
  menu->setAttribute(Qt::WA_DeleteOnClose);
  const auto ask = [this](const workbench::LayoutEdit& edit) { emit layoutEditRequested(edit); };
  const auto named = [](QAction* a, const QString& name) {
    a->setObjectName(name);
    return a;
  };
  if (panel >= 0) {
    const std::size_t p = static_cast<std::size_t>(panel);
    const PlotSpec& spec = panels_[p].spec;
    QMenu* add = menu->addMenu(tr("Add signal"));
    QMenu* remove = menu->addMenu(tr("Remove signal"));
    QMenu* below = menu->addMenu(tr("New panel below with"));
    QMenu* against = menu->addMenu(tr("Plot against"));
    const QString time = tr("t [s] — time (a time panel)");
    QAction* t = named(against->addAction(time), QStringLiteral("layout.x.t"));
    t->setCheckable(true);
    t->setChecked(spec.x == "t");
    connect(t, &QAction::triggered, this, [ask, p] { ask({Kind::kSetX, p, 0, "t"}); });
    for (const SampleColumn& c : kSampleColumns) {
      if (c.name == "t") continue;
      const std::string name(c.name);
      const QString id = utf8(c.name);
      const QString text = column_text(c);
      if (workbench::panel_draws(spec, c.name)) {
        connect(named(remove->addAction(text), QStringLiteral("layout.remove.") + id),
                &QAction::triggered, this, [ask, p, name] {
                  ask({Kind::kRemoveSignal, p, 0, name});
                });
      } else {
        connect(named(add->addAction(text), QStringLiteral("layout.add.") + id),
                &QAction::triggered, this, [ask, p, name] {
                  ask({Kind::kAddSignal, p, 0, name});
                });
        QAction* x = named(against->addAction(text), QStringLiteral("layout.x.") + id);
        x->setCheckable(true);
        x->setChecked(spec.x == c.name);
        connect(x, &QAction::triggered, this, [ask, p, name] { ask({Kind::kSetX, p, 0, name}); });
      }
      connect(named(below->addAction(text), QStringLiteral("layout.new.") + id),
              &QAction::triggered, this, [ask, p, name] {
                ask({Kind::kNewPanel, 0, p + 1, name});
              });
    }
    menu->addSeparator();
    QAction* up = named(menu->addAction(tr("Move panel up")), QStringLiteral("layout.up"));
    up->setEnabled(p > 0);
    connect(up, &QAction::triggered, this, [ask, p] { ask({Kind::kMovePanel, p, p - 1, {}}); });
    QAction* down = named(menu->addAction(tr("Move panel down")), QStringLiteral("layout.down"));
    down->setEnabled(p + 1 < panels_.size());
    connect(down, &QAction::triggered, this, [ask, p] { ask({Kind::kMovePanel, p, p + 1, {}}); });
    QAction* drop =
        named(menu->addAction(tr("Remove panel")), QStringLiteral("layout.remove_panel"));
    drop->setEnabled(panels_.size() > 1);
    connect(drop, &QAction::triggered, this, [ask, p] { ask({Kind::kRemovePanel, p, 0, {}}); });
    menu->addSeparator();
  }
  connect(named(menu->addAction(tr("Reset layout")), QStringLiteral("layout.reset")),
          &QAction::triggered, this, [this] { emit layoutResetRequested(); });
  menu->popup(mapToGlobal(pos));
}

}  // namespace vsa::widgets
