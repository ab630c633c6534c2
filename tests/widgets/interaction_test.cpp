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
#include "vsa/widgets/main_window.hpp"
#include "vsa/widgets/metrics_panel.hpp"
#include "vsa/widgets/plot_view.hpp"
#include "vsa/widgets/session.hpp"
#include "vsa/widgets/sim_panel.hpp"

namespace vsa::widgets {
namespace {

QString fig2() {
  return QString::fromStdString(
      (resource_dir() / "studies" / "fig2_friction_constant_k.json").string());
}

void shorten(MainWindow& w, double duration) {
  ASSERT_TRUE(w.applyEdit(
      {QStringLiteral("duration"), [duration](Scenario& s) { s.sim.duration = duration; }, true}));
}

// Shows the default window and makes it the active one, so that its shortcuts receive keys.
void show_active(MainWindow& w) {
  w.openDefault();
  w.show();
  QApplication::setActiveWindow(&w);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
}

TEST(Keyboard, SpaceRunsAndPausesRResetsCtrlSSaves) {
  QTemporaryDir dir;
  MainWindow w;
  ASSERT_NO_FATAL_FAILURE(show_active(w));
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_TRUE(w.running());
  ASSERT_TRUE(test::wait_until([&] { return w.liveSamples().size() > 5; }));
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_FALSE(w.running());
  QTest::keyClick(&w, Qt::Key_R);
  test::wait_until([&] { return !w.liveSamples().empty(); });
  EXPECT_EQ(w.liveSamples().size(), 1u);  // back to the t = 0 sample

  const QString path = dir.filePath(QStringLiteral("k.vsa.json"));
  ASSERT_TRUE(w.saveSession(path));
  ASSERT_TRUE(w.applyEdit({QStringLiteral("kp2"), [](Scenario& s) { s.controller.kp2 = 33.0; }}));
  QTest::keyClick(&w, Qt::Key_S, Qt::ControlModifier);  // saves to the session's file, no dialog
  EXPECT_EQ(load_session(path.toStdString()).scenario.controller.kp2, 33.0);
}

TEST(Keyboard, CtrlEAsksWhereAndExportsTheCurrentTab) {
  QTemporaryDir dir;
  MainWindow w;
  ASSERT_NO_FATAL_FAILURE(show_active(w));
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
      << "dialog shows " << shown.toStdString() << "; " << w.lastMessage().toStdString();
  QFile svg(path);
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  EXPECT_TRUE(svg.readAll().contains("<svg"));
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("Exported the plots")));
}

TEST(Readout, HoveringAPanelShowsTheValuesAtTheCursor) {
  MainWindow w;
  w.resize(1200, 800);
  w.openDefault();
  w.show();
  shorten(w, 0.05);
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.worker().finished(); }));
  test::wait_until(
      [&] { return w.liveSamples().size() >= 2 && w.liveSamples().back().t >= 0.05 - 1e-12; });
  QTest::qWait(50);
  const QString text = w.livePlot()->readoutAt(0, 0.025);
  EXPECT_TRUE(text.startsWith(QStringLiteral("t = 0.0250 s"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("θ = "))) << text.toStdString();
  EXPECT_TRUE(text.endsWith(QStringLiteral("[rad]"))) << text.toStdString();

  QCustomPlot* plot = w.livePlot()->customPlot();
  const QRect r = plot->axisRect(0)->rect();
  QTest::mouseMove(plot, r.center());
  EXPECT_TRUE(test::wait_until([&] {
    return w.readoutLabel()->text().startsWith(QStringLiteral("t = "));
  })) << w.readoutLabel()->text().toStdString();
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
  w.openDefault();
  shorten(w, 0.05);
  ASSERT_TRUE(test::wait_until(
      [&] {
        return !w.studyResults().empty() && w.studyResults().front().samples.size() > 1 &&
               w.studyResults().front().samples.back().t >= 0.05 - 1e-12;
      },
      20000));
  QTableWidget* t = w.metricsPanel()->table();
  EXPECT_EQ(t->columnCount(), static_cast<int>(w.study().variants.size()));
  QStringList rows;
  for (int i = 0; i < t->rowCount(); ++i) rows << t->verticalHeaderItem(i)->text();
  EXPECT_TRUE(rows.contains(QStringLiteral("tracking.rms_e1"))) << rows.join(',').toStdString();
  EXPECT_TRUE(rows.contains(QStringLiteral("theta.max")));
}

TEST(RecentFiles, OpenedStudiesAreRememberedAcrossWindows) {
  {
    MainWindow w;
    ASSERT_TRUE(w.openStudy(fig2()));
  }
  EXPECT_EQ(QSettings().value(QStringLiteral("recent")).toStringList().value(0), fig2());
  MainWindow w;
  ASSERT_FALSE(w.recentMenu()->actions().isEmpty());
  EXPECT_EQ(w.recentMenu()->actions().front()->text(), fig2());
}

TEST(SimPanel, FastSettingSwitchesToDopri5AndRestartsTheRun) {
  MainWindow w;
  w.openDefault();
  ASSERT_TRUE(w.applyEdit(SimPanel::fastSetting())) << w.lastMessage().toStdString();
  EXPECT_EQ(w.scenario().sim.integrator, IntegratorType::kDopri5);
  EXPECT_EQ(w.scenario().sim.rtol, 1e-5);
  EXPECT_EQ(w.scenario().loop.sample_period, 1e-4);  // closed loop needs a controller period
  for (const Variant& v : w.study().variants)
    EXPECT_EQ(v.scenario.sim.integrator, IntegratorType::kDopri5);
  EXPECT_TRUE(w.liveSamples().empty());
}

TEST(XYView, ShowsTorqueAgainstDeflectionOfTheLiveRun) {
  MainWindow w;
  w.openDefault();
  shorten(w, 0.02);
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.worker().finished(); }));
  test::wait_until([&] { return w.liveSamples().size() >= 21; });
  auto* xy = qobject_cast<PlotView*>(w.tabs()->widget(2));
  ASSERT_NE(xy, nullptr);
  EXPECT_EQ(xy->pointCount(0, 0, 0), static_cast<int>(w.liveSamples().size()));
}

}  // namespace
}  // namespace vsa::widgets
