// The workbench as a newcomer meets it (issue 11): start-up with a bad file, the status bar after
// the state it described is gone, the question before edits or a pin are thrown away, the Studies
// menu's order, Step's visible time, the docks at a small window and back, the export folder.
// Everything goes through the window's menus, keys, mouse and dialogs.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <cmath>
#include <fstream>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/panels/plant_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/workbench/session.hpp"

namespace vsa::widgets {
namespace {

constexpr const char* kRed = "#c0392b";  // StatusLine's error colour

bool shows_red(const MainWindow& w) {
  return test::find<QLabel>(w, "status.message")->styleSheet().contains(QLatin1String(kRed));
}

// Opens a menu of the menu bar as a user does and clicks the entry whose text starts with
// `text`; false when there is none.
bool click_menu_entry(MainWindow& w, const QString& menu_title, const QString& text) {
  QMenu* menu = nullptr;
  for (QAction* a : w.menuBar()->actions()) {
    if (a->text().remove(u'&') == menu_title) menu = a->menu();
  }
  if (menu == nullptr) return false;
  menu->popup(w.mapToGlobal(QPoint(40, 40)));
  if (!QTest::qWaitForWindowExposed(menu)) return false;
  for (QAction* a : menu->actions()) {
    if (!a->text().startsWith(text)) continue;
    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
    return true;
  }
  menu->close();
  return false;
}

// The entries of a menu of the menu bar, as shown when it opens.
QStringList menu_entries(MainWindow& w, const QString& menu_title) {
  QStringList texts;
  for (QAction* a : w.menuBar()->actions()) {
    if (a->text().remove(u'&') != menu_title) continue;
    a->menu()->popup(w.mapToGlobal(QPoint(40, 40)));
    if (!QTest::qWaitForWindowExposed(a->menu())) return texts;
    for (QAction* e : a->menu()->actions()) texts << e->text();
    a->menu()->close();
  }
  return texts;
}

// Answers the next modal message box with `button` once it shows; records its text and buttons.
struct MessageBoxAnswer {
  QString text;
  QList<QMessageBox::StandardButton> buttons;
  bool seen = false;
};
// The timer belongs to `owner` (the window): it stops with it even when no box ever showed.
void answer_message_box(QObject& owner, QMessageBox::StandardButton button,
                        MessageBoxAnswer& seen) {
  auto* timer = new QTimer(&owner);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, button, &seen] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr) return;
    timer->deleteLater();
    timer->stop();
    seen.seen = true;
    seen.text = box->text();
    for (QAbstractButton* b : box->buttons()) seen.buttons << box->standardButton(b);
    if (QAbstractButton* b = box->button(button)) {
      QTest::mouseClick(b, Qt::LeftButton);
    } else {
      box->reject();  // the wanted button is missing: the test's expectations say so
    }
  });
  timer->start(20);
}

// Types a value into a key's spin box and presses Enter, as a user tunes a gain.
void type_value(MainWindow& w, const char* key, double value) {
  auto* slider = test::find<QDockWidget>(w, "dock.controller")
                     ->findChild<KeySlider*>(QString::fromLatin1(key));
  ASSERT_NE(slider, nullptr) << key;
  auto* spin = slider->findChild<QDoubleSpinBox*>();
  ASSERT_NE(spin, nullptr);
  spin->selectAll();
  QTest::keyClicks(spin, QString::number(value));
  QTest::keyClick(spin, Qt::Key_Return);
}

TEST(StartUp, ABadSessionFileShowsItsErrorAndOpensTheDefaultStudyFullyBuilt) {
  QTemporaryDir dir;
  const QString garbage = dir.filePath(QStringLiteral("garbage.vsa.json"));
  std::ofstream(garbage.toStdString()) << "{ not a session";
  for (const QString& bad : {garbage, dir.filePath(QStringLiteral("missing.vsa.json"))}) {
    SCOPED_TRACE(bad.toStdString());
    MainWindow w;
    EXPECT_FALSE(w.openAtStart(QString(), bad));
    ASSERT_NO_FATAL_FAILURE(test::show_active(w));
    // The error stays readable, in red, and says what opened instead.
    EXPECT_TRUE(test::status_message(w).startsWith(QStringLiteral("Session not opened")))
        << test::status(w);
    EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("default study")));
    EXPECT_TRUE(shows_red(w));
    // The default study, every part built: title, variant box, plant table, every slider.
    EXPECT_TRUE(w.model().document().path().ends_with("fig7_tracking_constant_k.json"));
    EXPECT_TRUE(
        w.windowTitle().contains(QString::fromStdString(w.model().document().study().title)));
    auto* variants = test::find<QComboBox>(w, "variant");
    EXPECT_EQ(variants->count(), static_cast<int>(w.model().document().study().variants.size()));
    EXPECT_FALSE(variants->currentText().isEmpty());
    QTableWidget* plant = test::find<PlantPanel>(w)->table();
    ASSERT_GT(plant->rowCount(), 0);
    for (int r = 0; r < plant->rowCount(); ++r) {
      bool has_text = false;
      for (int c = 0; c < plant->columnCount(); ++c)
        has_text |= plant->item(r, c) != nullptr && !plant->item(r, c)->text().isEmpty();
      EXPECT_TRUE(has_text) << "plant row " << r;
    }
    std::vector<KeySlider*> sliders;  // the docked panels' (the Bench tab has its own gains)
    for (QDockWidget* dock : w.findChildren<QDockWidget*>())
      for (KeySlider* slider : dock->findChildren<KeySlider*>()) sliders.push_back(slider);
    ASSERT_GT(sliders.size(), 10u);
    for (KeySlider* slider : sliders) {
      auto* spin = slider->findChild<QDoubleSpinBox*>();
      const double want = slider->key().get(w.model().scenario());
      // Equal to what the spin box can show (its decimals), not stuck at its minimum.
      EXPECT_NEAR(spin->value(), want, 0.5 * std::pow(10.0, -spin->decimals()) + 1e-9 * want)
          << slider->objectName().toStdString();
    }
    // Run draws the live plot.
    QTest::keyClick(&w, Qt::Key_Space);
    auto* live = test::find<PlotView>(w, "plot.live");
    EXPECT_TRUE(test::wait_until([&] { return live->pointCount(0, 0, 0) > 10; }));
  }
}

TEST(StatusBar, AnOldRedErrorAndTheReadoutGoWithTheStateTheyDescribed) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  // An export the window refuses (an unknown format): the error is shown in red.
  QTemporaryDir dir;
  QString unused;
  test::answer_file_dialog(w, dir.filePath(QStringLiteral("plots.bmp")), unused);
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier);
  ASSERT_TRUE(test::wait_until([&] { return shows_red(w); })) << test::status(w);
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("bmp"))) << test::status(w);
  QApplication::setActiveWindow(&w);  // back from the dialog (offscreen does not do it)
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_Space);  // the user goes on: Run; the old error goes
  EXPECT_FALSE(shows_red(w)) << test::status(w);
  EXPECT_FALSE(test::status_message(w).contains(QStringLiteral("bmp")));

  auto* live = test::find<PlotView>(w, "plot.live");
  ASSERT_TRUE(test::wait_until([&] {
    return !w.model().live_samples().empty() && w.model().live_samples().back().t > 0.1;
  }));
  QTest::keyClick(&w, Qt::Key_Space);  // pause
  auto* readout = test::find<QLabel>(w, "status.readout");
  auto* time = test::find<QLabel>(w, "status.time");
  auto hover = [&](int dx_px) {  // a move to a new point over the first panel
    QCustomPlot* plot = live->customPlot();
    const QRect r = plot->axisRect(0)->rect();
    QTest::mouseMove(plot,
                     QPoint(r.left() + r.width() / 100 + dx_px, r.center().y()));  // t ≈ 0.04 s
    return test::wait_until([&] { return !readout->text().isEmpty(); });
  };
  ASSERT_TRUE(hover(0));
  ASSERT_NE(time->text(), QStringLiteral("t = 0.0000 s"));
  QTest::keyClick(&w, Qt::Key_R);  // reset: the run they read is gone
  EXPECT_TRUE(readout->text().isEmpty()) << readout->text().toStdString();
  EXPECT_EQ(time->text(), QStringLiteral("t = 0.0000 s"));

  QTest::keyClick(&w, Qt::Key_Space);  // a new run to read
  ASSERT_TRUE(test::wait_until([&] {
    return !w.model().live_samples().empty() && w.model().live_samples().back().t > 0.1;
  }));
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_TRUE(hover(3));
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig2_")));
  EXPECT_TRUE(w.model().document().path().ends_with("fig2_friction_constant_k.json"));
  EXPECT_TRUE(readout->text().isEmpty()) << readout->text().toStdString();
}

TEST(DiscardQuestion, OpeningAStudyAsksBeforeThrowingTunedValuesAwayAndCancelKeepsThem) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  const std::string fig7 = w.model().document().path();
  ASSERT_NO_FATAL_FAILURE(type_value(w, "controller.kp2", 41.0));
  ASSERT_EQ(w.model().scenario().controller.kp2, 41.0) << test::status(w);

  MessageBoxAnswer cancel;
  answer_message_box(w, QMessageBox::Cancel, cancel);
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig2_")));
  ASSERT_TRUE(test::wait_until([&] { return cancel.seen; }));
  EXPECT_TRUE(cancel.text.contains(QStringLiteral("edits"))) << cancel.text.toStdString();
  EXPECT_TRUE(cancel.buttons.contains(QMessageBox::Save));
  EXPECT_TRUE(cancel.buttons.contains(QMessageBox::Discard));
  EXPECT_EQ(w.model().document().path(), fig7);  // Cancel keeps everything
  EXPECT_EQ(w.model().scenario().controller.kp2, 41.0);

  MessageBoxAnswer discard;
  answer_message_box(w, QMessageBox::Discard, discard);
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig2_")));
  ASSERT_TRUE(test::wait_until([&] { return discard.seen; }));
  EXPECT_TRUE(w.model().document().path().ends_with("fig2_friction_constant_k.json"));

  // Nothing edited since: no question.
  MessageBoxAnswer none;
  answer_message_box(w, QMessageBox::Cancel, none);
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig3_")));
  QTest::qWait(100);
  EXPECT_FALSE(none.seen);
  EXPECT_TRUE(w.model().document().path().ends_with("fig3_gravity_constant_k.json"));
}

TEST(DiscardQuestion, SaveKeepsTheEditsInASessionThenOpens) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(type_value(w, "controller.kp2", 42.0));
  const QString session = dir.filePath(QStringLiteral("kept.vsa.json"));
  MessageBoxAnswer save;
  answer_message_box(w, QMessageBox::Save, save);
  QString unused;
  test::answer_file_dialog(w, session, unused);  // no session yet: "Save as" asks where
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig2_")));
  ASSERT_TRUE(test::wait_until([&] { return save.seen; }));
  ASSERT_TRUE(test::wait_until(
      [&] { return w.model().document().path().ends_with("fig2_friction_constant_k.json"); }));
  EXPECT_EQ(workbench::load_session(session.toStdString()).scenario.controller.kp2, 42.0);
}

TEST(DiscardQuestion, APinIsAskedForAndALessonOrClosingAsksToo) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  QTest::keyClick(&w, Qt::Key_Space);
  ASSERT_TRUE(test::wait_until([&] { return w.model().live_samples().size() > 20; }));
  QTest::keyClick(&w, Qt::Key_Space);
  QTest::keyClick(&w, Qt::Key_P);
  ASSERT_TRUE(w.model().document().reference().has_value()) << test::status(w);

  MessageBoxAnswer pin;
  answer_message_box(w, QMessageBox::Cancel, pin);
  ASSERT_TRUE(click_menu_entry(w, QStringLiteral("Studies"), QStringLiteral("fig2_")));
  ASSERT_TRUE(test::wait_until([&] { return pin.seen; }));
  EXPECT_TRUE(pin.text.contains(QStringLiteral("pinned reference"))) << pin.text.toStdString();
  EXPECT_FALSE(pin.buttons.contains(QMessageBox::Save));  // sessions do not keep a pin
  EXPECT_TRUE(w.model().document().reference().has_value());

  MessageBoxAnswer closing;
  answer_message_box(w, QMessageBox::Cancel, closing);
  EXPECT_FALSE(w.close());
  EXPECT_TRUE(closing.seen);
  EXPECT_TRUE(w.isVisible());
}

TEST(StudiesMenu, ListsTheFiguresInNumberOrderThenTheOthers) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  const QStringList entries = menu_entries(w, QStringLiteral("Studies"));
  const QRegularExpression fig(QStringLiteral("^fig(\\d+)_"));
  std::vector<int> numbers;
  bool others_started = false;
  for (const QString& e : entries) {
    const auto m = fig.match(e);
    if (!m.hasMatch()) {
      others_started = true;
      continue;
    }
    EXPECT_FALSE(others_started) << e.toStdString() << " after a non-figure entry";
    numbers.push_back(m.captured(1).toInt());
  }
  ASSERT_GE(numbers.size(), 3u) << entries.join(u'\n').toStdString();
  EXPECT_TRUE(std::is_sorted(numbers.begin(), numbers.end())) << entries.join(u'\n').toStdString();
  EXPECT_EQ(entries.size(),
            static_cast<qsizetype>(workbench::list_studies(resource_dir() / "studies").size()));
}

TEST(StepKey, EachPressVisiblyAdvancesTheShownTimeByOneOutputSample) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  const double dt = w.model().scenario().sim.output_dt;
  ASSERT_LT(dt, 1e-3);  // finer than milliseconds: where the issue was
  auto* time = test::find<QLabel>(w, "status.time");
  QString before = time->text();
  for (int press = 1; press <= 3; ++press) {
    QTest::keyClick(&w, Qt::Key_Period);
    ASSERT_TRUE(test::wait_until([&] { return time->text() != before; }))
        << "press " << press << " still shows " << before.toStdString();
    before = time->text();
    const auto m = QRegularExpression(QStringLiteral("t = ([0-9.]+) s")).match(before);
    ASSERT_TRUE(m.hasMatch()) << before.toStdString();
    EXPECT_NEAR(m.captured(1).toDouble(), press * dt, 1e-12) << before.toStdString();
  }
  EXPECT_TRUE(test::find<QAction>(w, "action.step")->toolTip().contains(QStringLiteral("0.1 ms")));
}

// The left dock area's tab bar (Plant, Stiffness, Reference, Simulation).
QTabBar* dock_tab_bar(const MainWindow& w, const QString& tab) {
  for (QTabBar* bar : w.findChildren<QTabBar*>()) {
    if (bar->parentWidget() != &w || !bar->isVisible()) continue;
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == tab) return bar;
  }
  return nullptr;
}

TEST(Docks, TabTitlesAreWholeAt1024x700AndTheDocksGrowBackAt1600x1000) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  auto* controller = test::find<QDockWidget>(w, "dock.controller");
  auto* lessons = test::find<QDockWidget>(w, "dock.lessons");
  QTest::qWait(50);
  const int controller_width = controller->width(), lessons_width = lessons->width();

  w.resize(1024, 700);
  QTest::qWait(100);
  for (const QString& name : {QStringLiteral("Plant"), QStringLiteral("Metrics")}) {
    QTabBar* bar = dock_tab_bar(w, name);
    ASSERT_NE(bar, nullptr) << name.toStdString();
    const int padding = bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, bar);
    for (int i = 0; i < bar->count(); ++i) {
      EXPECT_LE(bar->fontMetrics().horizontalAdvance(bar->tabText(i)) + padding,
                bar->tabRect(i).width())
          << bar->tabText(i).toStdString() << " at 1024×700";
    }
    EXPECT_LE(bar->tabRect(bar->count() - 1).right(), bar->width()) << "last tab cut off";
  }

  w.resize(1600, 1000);
  QTest::qWait(100);
  EXPECT_GE(controller->width(), controller_width);
  EXPECT_GE(lessons->width(), lessons_width);
}

TEST(ExportDialog, OpensWhereTheUserLastExportedAcrossRestartsElseInTheSessionsFolder) {
  QTemporaryDir exports, sessions;
  QSettings().remove(QStringLiteral("export/last"));
  {
    MainWindow w;
    w.model().open_default();
    ASSERT_NO_FATAL_FAILURE(test::show_active(w));
    const QString session = sessions.filePath(QStringLiteral("s.vsa.json"));
    ASSERT_TRUE(w.model().save_session(session.toStdString())) << test::status(w);
    QString opened_in;
    const QString png = exports.filePath(QStringLiteral("first.png"));
    test::answer_file_dialog(w, png, opened_in);
    QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier);
    ASSERT_TRUE(test::wait_until([&] { return QFileInfo::exists(png); })) << test::status(w);
    EXPECT_EQ(opened_in, QDir(sessions.path()).absolutePath());  // nothing exported before
  }
  MainWindow w;  // a restart
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  QString opened_in;
  test::answer_file_dialog(w, QString(), opened_in);
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier);
  ASSERT_TRUE(test::wait_until([&] { return !opened_in.isEmpty(); }));
  EXPECT_EQ(opened_in, QDir(exports.path()).absolutePath());
}

}  // namespace
}  // namespace vsa::widgets
