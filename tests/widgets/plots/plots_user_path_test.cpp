// The plots as a newcomer meets them (issue 11, the plots' items): a click is not a zoom, Run and
// autoscale show the whole run, the ghost of the previous study result, one colour per variant,
// legends beside the data, labels that fit at 1024 × 700, the X–Y tab's deflection and reference,
// PNG export at the size shown without the cursor, the read-out kept inside the plot. Everything
// goes through the window's mouse, keys, tabs, panels and toolbar.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QImage>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <cmath>
#include <set>
#include <vector>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

// Clicks the toolbar button of an action, as a user does.
void click_tool(MainWindow& w, const char* action) {
  auto* bar = test::find<QToolBar>(w, "toolbar.run");
  QWidget* button = bar->widgetForAction(test::find<QAction>(w, action));
  ASSERT_NE(button, nullptr) << action;
  QTest::mouseClick(button, Qt::LeftButton);
}

void click_tab(MainWindow& w, const char* view) {
  auto* tabs = test::find<PlotTabs>(w);
  const int index = tabs->indexOf(test::find<PlotView>(w, view));
  QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(index).center());
  ASSERT_EQ(tabs->currentIndex(), index);
}

// Waits until the live run has finished and the live plot shows every sample.
void wait_run_shown(MainWindow& w) {
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 20000));
  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_TRUE(test::wait_until(
      [&] { return live->pointCount(0, 0, 0) == int(w.model().live_samples().size()); }));
  QTest::qWait(50);  // the queued replot
}

bool results_in(const MainWindow& w) {
  const auto& r = w.model().document().results();
  return r.size() == w.model().document().study().variants.size() &&
         std::all_of(r.begin(), r.end(), [](const auto& x) { return !x.samples.empty(); });
}

QPoint centre_of(const PlotView& view, int panel) {
  return view.axisRect(panel)->rect().center();
}

// Every panel's axes hold the data of the traces drawn in view, and the data fill most of the
// value axis (a flat trace on an axis a million times too wide "contains" its data, too).
void expect_axes_fit_the_data(const PlotView& view) {
  for (int p = 0; p < int(view.panelCount()); ++p) {
    QCPAxisRect* rect = view.axisRect(p);
    const QCPRange y = rect->axis(QCPAxis::atLeft)->range();
    const QCPRange x = rect->axis(QCPAxis::atBottom)->range();
    bool any = false;
    QCPRange data;
    for (int i = 0; i < view.customPlot()->plottableCount(); ++i) {
      QCPAbstractPlottable* plottable = view.customPlot()->plottable(i);
      if (plottable->keyAxis()->axisRect() != rect || !plottable->visible()) continue;
      bool found = false;
      const QCPRange r = plottable->getValueRange(found, QCP::sdBoth, x);
      if (!found) continue;
      if (!any) data = r;
      data.expand(r);
      any = true;
    }
    if (!any) continue;
    SCOPED_TRACE(rect->axis(QCPAxis::atLeft)->label().toStdString());
    EXPECT_LE(y.lower, data.lower);
    EXPECT_GE(y.upper, data.upper);
    if (data.size() > 0.0) {
      EXPECT_GE(data.size(), 0.5 * y.size());
    }
  }
}

TEST(PlotsUserPath, AClickBeforeRunIsNotAZoomAndRunFitsEveryAxis) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));
  auto* live = test::find<PlotView>(w, "plot.live");
  QTest::mouseClick(live->customPlot(), Qt::LeftButton, {}, centre_of(*live, 2));
  ASSERT_NO_FATAL_FAILURE(click_tool(w, "action.run"));
  ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
  expect_axes_fit_the_data(*live);
  const auto [t0, t1] = live->timeRange();
  EXPECT_LE(t0, 0.0);
  EXPECT_GE(t1, w.model().live_samples().back().t);
}

TEST(PlotsUserPath, RunAfterADragShowsTheWholeRunAgain) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));
  auto* live = test::find<PlotView>(w, "plot.live");
  QCustomPlot* plot = live->customPlot();
  const QPoint from = centre_of(*live, 0);
  QTest::mousePress(plot, Qt::LeftButton, {}, from);
  QTest::mouseMove(plot, from + QPoint(60, 30));
  QTest::mouseRelease(plot, Qt::LeftButton, {}, from + QPoint(60, 30));
  ASSERT_FALSE(live->autoscale());  // the drag panned: a zoom of the user's
  ASSERT_NO_FATAL_FAILURE(click_tool(w, "action.run"));
  ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
  expect_axes_fit_the_data(*live);
  EXPECT_LE(live->timeRange().first, 0.0);
}

// Zooms into the middle of the live plot's time axis with the wheel, as a user does.
void wheel_zoom(PlotView& view, int panel) {
  QCustomPlot* plot = view.customPlot();
  const QPointF at = view.axisRect(panel)->rect().center();
  for (int i = 0; i < 3; ++i) {
    QWheelEvent wheel(at, plot->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot, &wheel);
  }
}

TEST(PlotsUserPath, AutoscaleByKeyAndDoubleClickUndoesATimeZoomToo) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));
  QTest::keyClick(&w, Qt::Key_Space);  // Run
  ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
  auto* live = test::find<PlotView>(w, "plot.live");
  const double duration = w.model().scenario().sim.duration;
  for (int how = 0; how < 2; ++how) {
    SCOPED_TRACE(how == 0 ? "key A" : "double click");
    wheel_zoom(*live, 1);
    const auto zoomed = live->timeRange();
    ASSERT_GT(zoomed.first, 0.0);
    ASSERT_LT(zoomed.second, duration);
    if (how == 0) {
      QTest::keyClick(&w, Qt::Key_A);
    } else {
      QTest::mouseDClick(live->customPlot(), Qt::LeftButton, {}, centre_of(*live, 1));
    }
    QTest::qWait(30);
    const auto shown = live->timeRange();
    EXPECT_DOUBLE_EQ(shown.first, 0.0);
    EXPECT_DOUBLE_EQ(shown.second, duration);
    expect_axes_fit_the_data(*live);
  }
}

// The pixels of the study plot with its ghost series drawn and with them hidden differ: the user
// sees the ghost.
int ghost_pixels(PlotView& study) {
  std::vector<QCPAbstractPlottable*> ghost;
  for (int s = 0; s < study.seriesCount(); ++s) {
    if (study.seriesRole(s) != SeriesRole::kGhost) continue;
    for (int p = 0; p < int(study.panelCount()); ++p) ghost.push_back(study.plottable(s, p, 0));
  }
  if (ghost.empty()) return 0;
  const QImage with = study.customPlot()->toPixmap().toImage();
  for (QCPAbstractPlottable* g : ghost) g->setVisible(false);
  const QImage without = study.customPlot()->toPixmap().toImage();
  for (QCPAbstractPlottable* g : ghost) g->setVisible(true);
  int differ = 0;
  for (int y = 0; y < with.height(); ++y) {
    for (int x = 0; x < with.width(); ++x) differ += with.pixel(x, y) != without.pixel(x, y);
  }
  return differ;
}

TEST(PlotsUserPath, TheStudyTabShowsTheGhostOfThePreviousResultAfterAnEdit) {
  MainWindow w;
  ASSERT_TRUE(w.model().open_study(resource_dir() / "studies" / "fig2_friction_constant_k.json"));
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.2));
  ASSERT_TRUE(test::wait_until([&] { return results_in(w); }, 20000));
  ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.study"));
  auto* study = test::find<PlotView>(w, "plot.study");

  // Friction off, by its check box in the plant panel.
  QSignalSpy results(&w, &MainWindow::studyResultsChanged);
  QCheckBox* friction = nullptr;
  for (QCheckBox* box : w.findChildren<QCheckBox*>()) {
    if (box->text().contains(QStringLiteral("friction"))) friction = box;
  }
  ASSERT_NE(friction, nullptr);
  QTest::mouseClick(friction, Qt::LeftButton, {}, QPoint(8, friction->height() / 2));
  ASSERT_TRUE(results.wait(20000));
  QTest::qWait(50);
  EXPECT_GT(ghost_pixels(*study), 100);

  // The stiffness K0 typed into its field.
  auto* k0 = w.findChild<KeySlider*>(QStringLiteral("stiffness.K0"));
  ASSERT_NE(k0, nullptr);
  auto* spin = k0->findChild<QDoubleSpinBox*>();
  spin->selectAll();
  QTest::keyClicks(spin, QStringLiteral("30"));
  QTest::keyClick(spin, Qt::Key_Return);
  ASSERT_TRUE(results.wait(20000));
  QTest::qWait(50);
  EXPECT_GT(ghost_pixels(*study), 100);
}

TEST(PlotsUserPath, StudyVariantsHaveOneColourEachALegendClickHidesAndShowsACurve) {
  MainWindow w;
  ASSERT_TRUE(
      w.model().open_study(resource_dir() / "studies" / "fig8_motor_torque_constant_k.json"));
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.2));
  ASSERT_TRUE(test::wait_until([&] { return results_in(w); }, 30000));
  ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.study"));
  QTest::qWait(50);
  auto* study = test::find<PlotView>(w, "plot.study");
  const auto& variants = w.model().document().study().variants;
  std::set<QRgb> colours;
  for (int s = 0; s < study->seriesCount(); ++s) {
    if (study->seriesRole(s) != SeriesRole::kRun) continue;
    const QColor colour = study->plottable(s, 0, 0)->pen().color();
    for (int p = 0; p < int(study->panelCount()); ++p) {
      EXPECT_EQ(study->plottable(s, p, 0)->pen().color(), colour) << "variant " << s;
    }
    colours.insert(colour.rgb());
  }
  EXPECT_EQ(colours.size(), variants.size());

  // Panel 1 shows T_d and its estimate; plain SMC has no observer: its estimate is not drawn.
  QCPLegend* legend = study->legend(1);
  for (int s = 0; s < study->seriesCount(); ++s) {
    if (study->seriesRole(s) != SeriesRole::kRun) continue;
    const bool observer =
        variants[std::size_t(s)].scenario.controller.type == ControllerType::kDobSmc;
    QCPAbstractPlottable* estimate = study->plottable(s, 1, 1);
    EXPECT_EQ(estimate->visible(), observer) << variants[std::size_t(s)].label;
    EXPECT_EQ(legend->hasItemWithPlottable(estimate), observer) << variants[std::size_t(s)].label;
  }

  QCustomPlot* plot = study->customPlot();
  QCPAbstractLegendItem* entry = legend->item(0);
  auto* curve = qobject_cast<QCPPlottableLegendItem*>(entry)->plottable();
  ASSERT_TRUE(curve->visible());
  QTest::mouseClick(plot, Qt::LeftButton, {}, entry->outerRect().center());
  EXPECT_FALSE(curve->visible());
  QTest::qWait(400);  // not a double click
  QTest::mouseClick(plot, Qt::LeftButton, {}, entry->outerRect().center());
  EXPECT_TRUE(curve->visible());
}

// The legends sit beside the data: outside every axis rect, within their panel's row, apart.
void expect_legends_beside_the_data(const PlotView& view) {
  std::vector<QRect> legends;
  for (int p = 0; p < int(view.panelCount()); ++p) {
    QCPLegend* legend = view.legend(p);
    if (legend->itemCount() == 0) continue;
    const QRect box = legend->outerRect();
    SCOPED_TRACE("panel " + std::to_string(p));
    for (int q = 0; q < int(view.panelCount()); ++q) {
      EXPECT_FALSE(box.intersects(view.axisRect(q)->rect())) << "covers the data of panel " << q;
    }
    const QRect row = view.axisRect(p)->outerRect();
    EXPECT_GE(box.top(), row.top());
    EXPECT_LE(box.bottom(), row.bottom()) << "hangs below its panel";
    EXPECT_LE(box.right(), view.customPlot()->width());
    for (const QRect& other : legends) EXPECT_FALSE(box.intersects(other));
    legends.push_back(box);
  }
}

// Every y label (each of its lines) fits its panel's height, so it runs into no neighbour's.
void expect_labels_fit(const PlotView& view) {
  for (int p = 0; p < int(view.panelCount()); ++p) {
    QCPAxis* y = view.axisRect(p)->axis(QCPAxis::atLeft);
    const int widest = QFontMetrics(y->labelFont()).boundingRect(QRect(), 0, y->label()).width();
    EXPECT_LE(widest, view.axisRect(p)->rect().height()) << y->label().toStdString();
  }
}

TEST(PlotsUserPath, LegendsBesideTheDataAndLabelsThatFitAtBothWindowSizes) {
  for (const QSize size : {QSize(1500, 950), QSize(1024, 700)}) {
    SCOPED_TRACE(std::to_string(size.width()));
    MainWindow w;
    w.model().open_default();
    ASSERT_NO_FATAL_FAILURE(test::show_active(w, size));
    ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.2));
    QTest::keyClick(&w, Qt::Key_Space);
    ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
    QTest::keyClick(&w, Qt::Key_P);  // pin: the reference doubles every legend
    QTest::qWait(100);
    auto* live = test::find<PlotView>(w, "plot.live");
    live->customPlot()->replot();
    expect_legends_beside_the_data(*live);
    expect_labels_fit(*live);
    ASSERT_TRUE(test::wait_until([&] { return results_in(w); }, 30000));
    ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.study"));
    auto* study = test::find<PlotView>(w, "plot.study");
    QTest::qWait(50);
    study->customPlot()->replot();
    expect_legends_beside_the_data(*study);
    expect_labels_fit(*study);
    ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.xy"));
    auto* xy = test::find<PlotView>(w, "plot.xy");
    QTest::qWait(50);
    xy->customPlot()->replot();
    expect_legends_beside_the_data(*xy);
    expect_labels_fit(*xy);
  }
}

TEST(PlotsUserPath, TheXYTabPlotsTheTransmissionTorqueAgainstTheDeflectionWithThePin) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.1));
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
  QTest::keyClick(&w, Qt::Key_P);
  ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.xy"));
  auto* xy = test::find<PlotView>(w, "plot.xy");
  EXPECT_TRUE(
      xy->axisRect(1)->axis(QCPAxis::atBottom)->label().startsWith(QStringLiteral("θ_pm − θ")))
      << xy->axisRect(1)->axis(QCPAxis::atBottom)->label().toStdString();
  const std::vector<Sample> samples =
      w.model().live_samples().read(0, w.model().live_samples().size());
  auto* curve = static_cast<QCPCurve*>(xy->plottable(0, 1, 0));
  ASSERT_EQ(curve->dataCount(), int(samples.size()));
  const std::size_t mid = samples.size() / 2;
  EXPECT_DOUBLE_EQ(curve->data()->at(int(mid))->key, samples[mid].theta_pm - samples[mid].theta);
  EXPECT_DOUBLE_EQ(curve->data()->at(int(mid))->value, samples[mid].T_a);
  // The pinned run, in both panels.
  ASSERT_EQ(xy->seriesCount(), 2);
  EXPECT_EQ(xy->seriesRole(1), SeriesRole::kReference);
  EXPECT_EQ(xy->pointCount(1, 1, 0), int(w.model().document().reference()->samples.size()));
}

// Answers the export dialog (Ctrl+E) by typing `path` into its name field, once it shows it.
void export_by_keyboard(MainWindow& w, const QString& path) {
  QTimer answer;
  int ticks = 0;
  QObject::connect(&answer, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))->setText(path);
    if (dialog->selectedFiles().value(0) != path && ++ticks < 250) return;
    answer.stop();
    static_cast<QDialog*>(dialog)->accept();
  });
  answer.start(20);
  QApplication::setActiveWindow(&w);  // back from the previous dialog
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier);
  ASSERT_TRUE(test::wait_until([&] { return QFileInfo::exists(path); })) << test::status(w);
}

TEST(PlotsUserPath, PngExportIsAtTheShownSizeWithoutTheCursorAndItsReadout) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w, {1024, 700}));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.1));
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_NO_FATAL_FAILURE(wait_run_shown(w));
  auto* live = test::find<PlotView>(w, "plot.live");
  const QString plain = dir.filePath(QStringLiteral("plain.png"));
  ASSERT_NO_FATAL_FAILURE(export_by_keyboard(w, plain));

  QTest::mouseMove(live->customPlot(), centre_of(*live, 0));
  ASSERT_TRUE(test::wait_until([&] { return live->hoverLabel()->visible(); }));
  const QString hovered = dir.filePath(QStringLiteral("hovered.png"));
  ASSERT_NO_FATAL_FAILURE(export_by_keyboard(w, hovered));
  const QImage a(plain), b(hovered);
  EXPECT_EQ(a.size(), live->customPlot()->size() * PlotView::kPngScale);
  EXPECT_TRUE(a == b) << "the cursor or its read-out is in the file";
}

// The read-out's box in pixels.
QRect hover_box(const PlotView& view) {
  return QRectF(view.hoverLabel()->topLeft->pixelPosition(),
                view.hoverLabel()->bottomRight->pixelPosition())
      .toAlignedRect();
}

TEST(PlotsUserPath, TheMultiVariantReadoutStaysInsideThePlotBesideTheCursor) {
  MainWindow w;
  ASSERT_TRUE(w.model().open_study(resource_dir() / "studies" / "fig7_tracking_constant_k.json"));
  ASSERT_NO_FATAL_FAILURE(test::show_active(w, {1024, 700}));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.2));
  ASSERT_TRUE(test::wait_until([&] { return results_in(w); }, 30000));
  ASSERT_NO_FATAL_FAILURE(click_tab(w, "plot.study"));
  auto* study = test::find<PlotView>(w, "plot.study");
  QTest::qWait(50);
  const QRect area = study->axisRect(0)->rect();
  for (const int x : {area.left() + 5, area.right() - 5}) {
    SCOPED_TRACE(x);
    QTest::mouseMove(study->customPlot(), QPoint(x, area.center().y()));
    ASSERT_TRUE(test::wait_until([&] { return study->hoverLabel()->visible(); }));
    study->customPlot()->replot();
    const QRect box = hover_box(*study);
    EXPECT_TRUE(study->hoverLabel()->text().count(QLatin1Char('\n')) >= 3);  // t and 3 variants
    EXPECT_GE(box.left(), area.left());
    EXPECT_LE(box.right(), area.right());
    EXPECT_TRUE(box.left() > x || box.right() < x) << "covers the cursor";
  }
}

}  // namespace
}  // namespace vsa::widgets
