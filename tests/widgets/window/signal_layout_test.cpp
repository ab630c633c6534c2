// The free signal layout (issue 16, item 4) as a user makes it: a signal dragged from the Signals
// dock into a panel of the Live plot (onto a right axis of its unit when that is another one),
// below a panel's data into a new panel, the panel's right-click menu (move, plot against a column,
// remove), the signal list's own menu, a refused edit told in the status bar, and the layout
// saved in a session and reopened the same. Drops are the QDropEvents a drag delivers, carrying
// what the list's model gives a drag of that row; menus are the popups a right click opens.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QTemporaryDir>
#include <fstream>
#include <memory>

#include "test_support.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/plots/signal_list.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

using workbench::PlotArea;

// The Signals dock shown, and its row of `column`.
QModelIndex signal_row(MainWindow& w, const char* column) {
  auto* dock = test::find<QDockWidget>(w, "dock.signals");
  dock->show();
  dock->raise();
  auto* list = test::find<QListWidget>(w, "signals.list");
  for (int row = 0; row < list->count(); ++row) {
    if (list->item(row)->data(Qt::UserRole).toString() == QLatin1String(column)) {
      return list->model()->index(row, 0);
    }
  }
  return {};
}

// Drags the list's row of `column` onto `view` at `pos` (view pixels): enter, move, drop.
// False when the view refused the drag.
bool drag_signal(MainWindow& w, PlotView& view, const char* column, QPoint pos) {
  const QModelIndex row = signal_row(w, column);
  if (!row.isValid()) return false;
  auto* list = test::find<QListWidget>(w, "signals.list");
  std::unique_ptr<QMimeData> mime(list->model()->mimeData({row}));
  QDragEnterEvent enter(pos, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &enter);
  if (!enter.isAccepted()) return false;
  QDragMoveEvent move(pos, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &move);
  QDropEvent drop(QPointF(pos), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &drop);
  return drop.isAccepted();
}

// Right-clicks `target` at `pos` and returns the menu that opened (nullptr if none).
QMenu* right_click(QWidget* target, QPoint pos) {
  QContextMenuEvent event(QContextMenuEvent::Mouse, pos, target->mapToGlobal(pos));
  QApplication::sendEvent(target, &event);
  QMenu* menu = nullptr;
  test::wait_until([&] {
    menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    return menu != nullptr && menu->isVisible();
  });
  return menu;
}

// Clicks the entry named `action` of an open menu, as the mouse does (a submenu's entry: its
// action triggered, as a click on it in the opened submenu does).
bool choose(QMenu* menu, const char* action) {
  auto* a = menu->findChild<QAction*>(QLatin1String(action));
  if (a == nullptr || !a->isEnabled()) {
    menu->close();
    return false;
  }
  if (menu->actions().contains(a)) {
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
  } else {
    a->trigger();
    menu->close();
  }
  return true;
}

// The middle of panel `panel`'s data area, in the view's pixels.
QPoint in_panel(PlotView& view, int panel) {
  view.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  return view.axisRect(panel)->rect().center();
}

MainWindow* live_window(std::unique_ptr<MainWindow>& w) {
  w = std::make_unique<MainWindow>();
  w->model().open_default();  // Figure 7: closed loop, six live panels
  test::show_active(*w);
  test::find<PlotTabs>(*w)->setCurrentIndex(0);
  test::shorten(w->model(), 0.2);
  return w.get();
}

TEST(SignalLayout, SignalsOfOtherUnitsDraggedIntoAPanelGetARightAxisEachHoldingTheirData) {
  std::unique_ptr<MainWindow> owner;
  MainWindow& w = *live_window(owner);
  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_EQ(live->panelSpec(0).title, "Angles");
  // T_f [N·m] onto the angles [rad]: the right axis, labelled with it; then K [N·m/rad], a third
  // unit: an axis of its own beside it.
  ASSERT_TRUE(drag_signal(w, *live, "T_f", in_panel(*live, 0))) << test::status(w);
  ASSERT_EQ(live->panelSpec(0).y2, std::vector<std::string>{"T_f"});
  QCPAxis* right = live->axisRect(0)->axis(QCPAxis::atRight);
  EXPECT_TRUE(right->visible());
  EXPECT_EQ(right->label(), QStringLiteral("T_f [N·m]"));
  ASSERT_TRUE(drag_signal(w, *live, "K", in_panel(*live, 0))) << test::status(w);
  ASSERT_EQ(live->panelSpec(0).y2, (std::vector<std::string>{"T_f", "K"}));
  const QList<QCPAxis*> rights = live->axisRect(0)->axes(QCPAxis::atRight);
  ASSERT_EQ(rights.size(), 2);
  right = rights[0];
  QCPAxis* stiffness = rights[1];
  EXPECT_EQ(right->label(), QStringLiteral("T_f [N·m]"));
  EXPECT_TRUE(stiffness->visible());
  EXPECT_EQ(stiffness->label(), QStringLiteral("K [N·m/rad]"));
  // Run to the end: each value axis holds its own traces' data, the left one the angles'.
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().run_state() == workbench::RunState::kReady; },
                               20000));
  QTest::qWait(100);  // the last drain draws
  live->customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  const auto holds = [](QCPAbstractPlottable* trace, QCPAxis* axis) {
    EXPECT_EQ(trace->valueAxis(), axis) << axis->label().toStdString();
    bool found = false;
    const QCPRange values = trace->getValueRange(found);
    ASSERT_TRUE(found);
    EXPECT_LE(axis->range().lower, values.lower) << axis->label().toStdString();
    EXPECT_GE(axis->range().upper, values.upper) << axis->label().toStdString();
    // Fitted to them, not to another unit's range (a constant, K: within 0.1 % of its value).
    const double span = std::max(values.size(), 2e-3 * std::abs(values.center()));
    EXPECT_LT(axis->range().size(), 10.0 * std::max(1e-6, span)) << axis->label().toStdString();
  };
  holds(live->plottable(0, 0, 0), live->axisRect(0)->axis(QCPAxis::atLeft));  // θ
  holds(live->plottable(0, 0, 3), right);      // θ, θ_pm, θd on the left, then T_f
  holds(live->plottable(0, 0, 4), stiffness);  // then K
  // The second right axis is drawn beside the first, not over it, and the legend right of both.
  EXPECT_GT(stiffness->offset(), right->offset());
  QCPLegend* legend = live->legend(0);
  ASSERT_NE(legend, nullptr);
  EXPECT_GE(legend->outerRect().left(), live->axisRect(0)->outerRect().right());
}

TEST(SignalLayout, BelowAPanelsDataADropMakesANewPanelAndARefusedDropIsTold) {
  std::unique_ptr<MainWindow> owner;
  MainWindow& w = *live_window(owner);
  auto* live = test::find<PlotView>(w, "plot.live");
  const std::size_t panels = live->panelCount();
  // The tick labels under panel 1's data (Velocity): a new panel below it.
  const QPoint middle = in_panel(*live, 1);
  const QPoint below(middle.x(), live->axisRect(1)->rect().bottom() + 6);
  ASSERT_EQ(live->panelAt(below), 1);
  ASSERT_TRUE(drag_signal(w, *live, "T_g", below)) << test::status(w);
  ASSERT_EQ(live->panelCount(), panels + 1);
  EXPECT_EQ(live->panelSpec(2).y, std::vector<std::string>{"T_g"});
  EXPECT_EQ(live->panelSpec(3).title, "Torques");  // pushed down
  // θ is in the Angles panel already.
  const PlotSpec before = live->panelSpec(0);
  EXPECT_TRUE(drag_signal(w, *live, "theta", in_panel(*live, 0)));  // taken, then refused
  EXPECT_EQ(live->panelSpec(0), before);
  EXPECT_NE(test::status(w).find("Layout not changed"), std::string::npos) << test::status(w);
  EXPECT_NE(test::status(w).find("already in panel 1"), std::string::npos) << test::status(w);
  // Something that is not a signal is not taken at all.
  QMimeData text;
  text.setText(QStringLiteral("theta"));
  QDragEnterEvent enter(in_panel(*live, 0), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(live, &enter);
  EXPECT_FALSE(enter.isAccepted());
}

TEST(SignalLayout, APanelsMenuMovesItPlotsItAgainstAColumnAndTakesASignalOut) {
  std::unique_ptr<MainWindow> owner;
  MainWindow& w = *live_window(owner);
  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_EQ(live->panelSpec(3).title, "Error e1");
  // Move "Error e1" up, above "Torques".
  QMenu* menu = right_click(live->customPlot(), in_panel(*live, 3));
  ASSERT_NE(menu, nullptr);
  ASSERT_TRUE(choose(menu, "layout.up"));
  ASSERT_EQ(live->panelSpec(2).title, "Error e1");
  EXPECT_EQ(live->panelSpec(3).title, "Torques");
  // The angles against the load velocity: an X–Y panel, its traces curves with ω on x.
  menu = right_click(live->customPlot(), in_panel(*live, 0));
  ASSERT_NE(menu, nullptr);
  ASSERT_TRUE(choose(menu, "layout.x.omega"));
  EXPECT_EQ(live->panelSpec(0).x, "omega");
  EXPECT_NE(qobject_cast<QCPCurve*>(live->plottable(0, 0, 0)), nullptr);
  EXPECT_EQ(live->axisRect(0)->axis(QCPAxis::atBottom)->label(), QStringLiteral("dθ/dt [rad/s]"));
  // It fills as the live run goes: every sample of this short run, θ against ω.
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().run_state() == workbench::RunState::kReady; },
                               20000));
  const workbench::TraceStore& run = w.model().live_samples();
  ASSERT_TRUE(test::wait_until([&] {
    return static_cast<QCPCurve*>(live->plottable(0, 0, 0))->dataCount() ==
           static_cast<int>(run.size());
  })) << static_cast<QCPCurve*>(live->plottable(0, 0, 0))->dataCount()
      << " of " << run.size();
  const auto newest =
      std::prev(static_cast<QCPCurve*>(live->plottable(0, 0, 0))->data()->constEnd());
  EXPECT_EQ(newest->key, run.back().omega);
  EXPECT_EQ(newest->value, run.back().theta);
  // θ_pm out of it.
  menu = right_click(live->customPlot(), in_panel(*live, 0));
  ASSERT_NE(menu, nullptr);
  ASSERT_TRUE(choose(menu, "layout.remove.theta_pm"));
  EXPECT_EQ(live->panelSpec(0).y, (std::vector<std::string>{"theta", "theta_d"}));
  // The last panel cannot move down; Reset brings the default panels back.
  const int last = static_cast<int>(live->panelCount()) - 1;
  menu = right_click(live->customPlot(), in_panel(*live, last));
  ASSERT_NE(menu, nullptr);
  EXPECT_FALSE(choose(menu, "layout.down"));
  menu = right_click(live->customPlot(), in_panel(*live, last));
  ASSERT_NE(menu, nullptr);
  ASSERT_TRUE(choose(menu, "layout.reset"));
  EXPECT_EQ(live->panelSpec(0), workbench::live_panels(w.model().scenario()).front());
  EXPECT_EQ(live->panelSpec(3).title, "Error e1");
}

TEST(SignalLayout, TheSignalListsMenuPutsASignalIntoAPanelOfTheShownPlot) {
  std::unique_ptr<MainWindow> owner;
  MainWindow& w = *live_window(owner);
  auto* tabs = test::find<PlotTabs>(w);
  auto* study = test::find<PlotView>(w, "plot.study");
  tabs->setCurrentWidget(study);
  auto* list = test::find<QListWidget>(w, "signals.list");
  const QModelIndex row = signal_row(w, "omega_pm");
  ASSERT_TRUE(row.isValid());
  const QPoint at = list->visualRect(row).center();
  QMenu* menu = right_click(list->viewport(), at);
  ASSERT_NE(menu, nullptr);
  ASSERT_TRUE(choose(menu, "signals.new"));
  ASSERT_TRUE(test::wait_until([&] {
    return study->panelCount() > 0 &&
           study->panelSpec(static_cast<int>(study->panelCount()) - 1).y ==
               std::vector<std::string>{"omega_pm"};
  })) << test::status(w);
  EXPECT_TRUE(w.model().layout_edited(PlotArea::kStudy));
  EXPECT_FALSE(w.model().layout_edited(PlotArea::kLive));
  // On a tab without a free layout the menu says where to go.
  tabs->setCurrentIndex(2);  // X–Y
  menu = right_click(list->viewport(), at);
  ASSERT_NE(menu, nullptr);
  ASSERT_EQ(menu->actions().size(), 1);
  EXPECT_FALSE(menu->actions().front()->isEnabled());
  EXPECT_TRUE(menu->actions().front()->text().contains(QStringLiteral("Live or the Study")));
  menu->close();
}

TEST(SignalLayout, ALayoutSavedInASessionIsTheSameLayoutWhenReopened) {
  QTemporaryDir dir;
  const QString session = dir.filePath(QStringLiteral("layout.vsa.json"));
  workbench::PanelLayout live_layout, study_layout;
  QString right_label;
  {
    std::unique_ptr<MainWindow> owner;
    MainWindow& w = *live_window(owner);
    auto* live = test::find<PlotView>(w, "plot.live");
    ASSERT_TRUE(drag_signal(w, *live, "omega", in_panel(*live, 0)));
    QMenu* menu = right_click(live->customPlot(), in_panel(*live, 4));
    ASSERT_NE(menu, nullptr);
    ASSERT_TRUE(choose(menu, "layout.remove_panel"));
    auto* study = test::find<PlotView>(w, "plot.study");
    test::find<PlotTabs>(w)->setCurrentWidget(study);
    ASSERT_TRUE(drag_signal(w, *study, "K", QPoint(study->width() / 2, 4)));  // the title row
    test::find<PlotTabs>(w)->setCurrentIndex(0);  // saved with the Live tab shown
    ASSERT_TRUE(w.model().save_session(session.toStdString())) << test::status(w);
    for (std::size_t i = 0; i < live->panelCount(); ++i) {
      live_layout.push_back(live->panelSpec(static_cast<int>(i)));
    }
    for (std::size_t i = 0; i < study->panelCount(); ++i) {
      study_layout.push_back(study->panelSpec(static_cast<int>(i)));
    }
    right_label = live->axisRect(0)->axis(QCPAxis::atRight)->label();
  }
  ASSERT_EQ(study_layout.back().y, std::vector<std::string>{"K"});
  MainWindow w;
  ASSERT_TRUE(w.openAtStart(QString(), session)) << test::status(w);
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  auto* live = test::find<PlotView>(w, "plot.live");
  auto* study = test::find<PlotView>(w, "plot.study");
  ASSERT_EQ(live->panelCount(), live_layout.size());
  for (std::size_t i = 0; i < live_layout.size(); ++i) {
    EXPECT_EQ(live->panelSpec(static_cast<int>(i)), live_layout[i]) << "live panel " << i;
  }
  ASSERT_EQ(study->panelCount(), study_layout.size());
  for (std::size_t i = 0; i < study_layout.size(); ++i) {
    EXPECT_EQ(study->panelSpec(static_cast<int>(i)), study_layout[i]) << "study panel " << i;
  }
  EXPECT_EQ(test::find<PlotTabs>(w)->currentIndex(), 0);  // the tab it was saved with
  EXPECT_EQ(live->axisRect(0)->axis(QCPAxis::atRight)->label(), right_label);
  EXPECT_EQ(right_label, QStringLiteral("dθ/dt [rad/s]"));
}

}  // namespace
}  // namespace vsa::widgets
