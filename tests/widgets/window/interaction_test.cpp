// Keyboard, read-outs, palette, metrics, recent files and the X–Y view.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/metrics_panel.hpp"
#include "vsa/widgets/panels/sim_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"
#include "vsa/workbench/session.hpp"

namespace vsa::widgets {
namespace {

QString fig2() {
  return QString::fromStdString(
      (resource_dir() / "studies" / "fig2_friction_constant_k.json").string());
}

TEST(Keyboard, SpaceRunsAndPausesRResetsCtrlSSaves) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w, QSize()));  // at the window's own size
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_TRUE(w.model().worker().running());
  ASSERT_TRUE(test::wait_until([&] { return w.model().live_samples().size() > 5; }));
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_FALSE(w.model().worker().running());
  QTest::keyClick(&w, Qt::Key_R);
  test::wait_until([&] { return !w.model().live_samples().empty(); });
  EXPECT_EQ(w.model().live_samples().size(), 1u);  // back to the t = 0 sample

  const QString path = dir.filePath(QStringLiteral("k.vsa.json"));
  ASSERT_TRUE(w.model().save_session(path.toStdString()));
  ASSERT_TRUE(test::applied(w.model(), {"kp2", [](Scenario& s) { s.controller.kp2 = 33.0; }}));
  QTest::keyClick(&w, Qt::Key_S, Qt::ControlModifier);  // saves to the session's file, no dialog
  EXPECT_EQ(workbench::load_session(path.toStdString()).scenario.controller.kp2, 33.0);
}

TEST(Keyboard, CtrlEAsksWhereAndExportsTheCurrentTab) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w, QSize()));  // at the window's own size
  const QString path = dir.filePath(QStringLiteral("ctrl-e.svg"));
  bool dialog_seen = false;
  int ticks = 0;
  QString shown;
  // The save dialog is modal: answer it from the event loop it runs, once it shows our file.
  QTimer answer;
  QObject::connect(&answer, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    if (!dialog_seen) {
      dialog_seen = true;
      EXPECT_EQ(dialog->acceptMode(), QFileDialog::AcceptSave);
    }
    // Typed into the file name field, as a user does (selectFile leaves a focused field alone).
    if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) {
      name->setText(path);
    }
    shown = dialog->selectedFiles().value(0);
    if (shown != path && ++ticks < 250) return;  // 5 s, then give up rather than hang in exec()
    answer.stop();
    if (shown != path) {
      dialog->reject();
      return;
    }
    static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept, through the public base
  });
  answer.start(20);
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier);
  ASSERT_TRUE(test::wait_until([&] { return dialog_seen; }));
  ASSERT_TRUE(test::wait_until([&] { return QFileInfo::exists(path); }))
      << "dialog shows " << shown.toStdString() << "; " << test::status(w);
  QFile svg(path);
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  EXPECT_TRUE(svg.readAll().contains("<svg"));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("Exported the plots")));
}

TEST(Readout, HoveringAPanelShowsTheValuesAtTheCursor) {
  MainWindow w;
  w.resize(1200, 800);
  w.model().open_default();
  w.show();
  test::shorten(w.model(), 0.05);
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }));
  test::wait_until([&] {
    return w.model().live_samples().size() >= 2 &&
           w.model().live_samples().back().t >= 0.05 - 1e-12;
  });
  QTest::qWait(50);
  const QString text = test::find<PlotView>(w, "plot.live")->readoutAt(0, 0.025);
  EXPECT_TRUE(text.startsWith(QStringLiteral("t = 0.0250 s"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("θ = "))) << text.toStdString();
  EXPECT_TRUE(text.endsWith(QStringLiteral("[rad]"))) << text.toStdString();

  QCustomPlot* plot = test::find<PlotView>(w, "plot.live")->customPlot();
  const QRect r = plot->axisRect(0)->rect();
  QTest::mouseMove(plot, r.center());
  EXPECT_TRUE(test::wait_until([&] {
    return test::find<QLabel>(w, "status.readout")->text().startsWith(QStringLiteral("t = "));
  })) << test::find<QLabel>(w, "status.readout")->text().toStdString();
}

TEST(Palette, PlotsFollowADarkPalette) {
  PlotView view;
  view.setPanels({PlotSpec{"Angles", {"theta"}, "t"}});
  QPalette dark;
  dark.setColor(QPalette::Base, QColor(30, 30, 30));
  dark.setColor(QPalette::Text, QColor(230, 230, 230));
  view.setPalette(dark);
  EXPECT_EQ(view.customPlot()->axisRect(0)->backgroundBrush().color(), QColor(30, 30, 30));
  EXPECT_EQ(view.customPlot()->axisRect(0)->axis(QCPAxis::atLeft)->tickLabelColor(),
            QColor(230, 230, 230));
}

TEST(Metrics, OneColumnPerVariantWithTheTrackingMetrics) {
  MainWindow w;
  w.model().open_default();
  test::shorten(w.model(), 0.05, test::LiveSpeed::kKept);
  ASSERT_TRUE(test::wait_until(
      [&] {
        return !w.model().document().results().empty() &&
               w.model().document().results().front().samples.size() > 1 &&
               w.model().document().results().front().samples.back().t >= 0.05 - 1e-12;
      },
      20000));
  QTableWidget* t = test::find<MetricsPanel>(w)->table();
  EXPECT_EQ(t->columnCount(), static_cast<int>(w.model().document().study().variants.size()));
  QStringList rows;
  for (int i = 0; i < t->rowCount(); ++i) rows << t->verticalHeaderItem(i)->text();
  EXPECT_TRUE(rows.contains(QStringLiteral("tracking.rms_e1"))) << rows.join(',').toStdString();
  EXPECT_TRUE(rows.contains(QStringLiteral("theta.max")));
}

TEST(RecentFiles, OpenedStudiesAreRememberedAcrossWindows) {
  {
    MainWindow w;
    ASSERT_TRUE(w.model().open_study(fig2().toStdString()));
  }
  EXPECT_EQ(QSettings().value(QStringLiteral("recent")).toStringList().value(0), fig2());
  MainWindow w;
  ASSERT_FALSE(test::find<QMenu>(w, "menu.recent")->actions().isEmpty());
  EXPECT_EQ(test::find<QMenu>(w, "menu.recent")->actions().front()->text(), fig2());
}

TEST(SimPanel, FastSettingSwitchesToDopri5AndRestartsTheRun) {
  MainWindow w;
  w.model().open_default();
  ASSERT_TRUE(test::applied(w.model(), to_model(SimPanel::fastSetting()))) << test::status(w);
  EXPECT_EQ(w.model().scenario().sim.integrator, IntegratorType::kDopri5);
  EXPECT_EQ(w.model().scenario().sim.rtol, 1e-5);
  EXPECT_EQ(w.model().scenario().loop.sample_period,
            1e-4);  // closed loop needs a controller period
  for (const Variant& v : w.model().document().study().variants)
    EXPECT_EQ(v.scenario.sim.integrator, IntegratorType::kDopri5);
  EXPECT_TRUE(w.model().live_samples().empty());
}

TEST(XYView, ShowsTorqueAgainstDeflectionOfTheLiveRun) {
  MainWindow w;
  w.model().open_default();
  test::shorten(w.model(), 0.02);
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }));
  test::wait_until([&] { return w.model().live_samples().size() >= 21; });
  auto* xy = test::find<PlotView>(w, "plot.xy");
  ASSERT_NE(xy, nullptr);
  EXPECT_EQ(xy->pointCount(0, 0, 0), static_cast<int>(w.model().live_samples().size()));
}

}  // namespace
}  // namespace vsa::widgets
