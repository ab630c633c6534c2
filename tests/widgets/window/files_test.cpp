// Files the window writes and reads: exports, sessions, lessons (the model's own file tests are
// in tests/workbench).
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QMessageBox>
#include <QPushButton>
#include <QSvgRenderer>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/panels/lessons_panel.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"
#include "vsa/workbench/session.hpp"

namespace vsa::widgets {
namespace {

QString temp_file(const QTemporaryDir& dir, const char* name) {
  return dir.filePath(QString::fromLatin1(name));
}

void run_short(MainWindow& w, double duration) {
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), duration));
  test::trigger(w, "action.run");
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }));
  test::wait_until([&] {
    return !w.model().live_samples().empty() &&
           w.model().live_samples().back().t >= duration - 1e-12;
  });
}

TEST(Export, WritesValidPngSvgPdfAndCsv) {
  QTemporaryDir dir;
  MainWindow w;
  w.resize(1000, 700);
  w.model().open_default();
  run_short(w, 0.02);

  const QString png = temp_file(dir, "plots.png");
  ASSERT_TRUE(test::find<PlotTabs>(w)->exportTo(png)) << test::status(w);
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 800);

  const QString svg = temp_file(dir, "plots.svg");
  ASSERT_TRUE(test::find<PlotTabs>(w)->exportTo(svg)) << test::status(w);
  QSvgRenderer renderer(svg);
  EXPECT_TRUE(renderer.isValid());

  const QString pdf = temp_file(dir, "plots.pdf");
  ASSERT_TRUE(test::find<PlotTabs>(w)->exportTo(pdf)) << test::status(w);
  QFile pdf_file(pdf);
  ASSERT_TRUE(pdf_file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(pdf_file.read(5).startsWith("%PDF-"));
  EXPECT_GT(pdf_file.size(), 1000);

  const QString csv = temp_file(dir, "data.csv");
  ASSERT_TRUE(test::find<PlotTabs>(w)->exportTo(csv)) << test::status(w);
  std::ifstream in(csv.toStdString());
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,theta,", 0), 0u) << header;
  EXPECT_NE(header.find("e1"), std::string::npos);
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, w.model().live_samples().size());

  EXPECT_FALSE(test::find<PlotTabs>(w)->exportTo(temp_file(dir, "plots.bmp")));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("bmp")));

  test::find<QTabWidget>(w, "tabs.plots")->setCurrentWidget(test::find<BenchPanel>(w));
  EXPECT_FALSE(test::find<PlotTabs>(w)->exportTo(temp_file(dir, "bench.png")));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("Live, Study")));
}

TEST(Session, RoundTripsThroughAFile) {
  QTemporaryDir dir;
  const QString path = temp_file(dir, "s.vsa.json");
  nlohmann::json saved;
  {
    MainWindow w;
    w.model().open_default();
    ASSERT_TRUE(test::applied(w.model(), {"kp2", [](Scenario& s) { s.controller.kp2 = 77.0; }}));
    ASSERT_TRUE(
        test::applied(w.model(), {"friction", [](Scenario& s) { s.friction.enabled = false; }}));
    w.model().set_speed(0.1);
    ASSERT_TRUE(w.model().save_session(path.toStdString())) << test::status(w);
    saved = vsa::to_json(w.model().scenario());
  }
  MainWindow w;
  ASSERT_TRUE(w.model().open_session(path.toStdString())) << test::status(w);
  EXPECT_EQ(w.model().scenario().controller.kp2, 77.0);
  EXPECT_FALSE(w.model().scenario().friction.enabled);
  EXPECT_EQ(vsa::to_json(w.model().scenario()), saved);
  EXPECT_DOUBLE_EQ(w.model().worker().speed(), 0.1);
}

TEST(Session, BadFilesGiveAMessageAndLeaveTheSessionIntact) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_TRUE(test::applied(w.model(), {"kp2", [](Scenario& s) { s.controller.kp2 = 12.5; }}));
  const nlohmann::json before = vsa::to_json(w.model().scenario());
  const std::string study_before = w.model().document().path();

  workbench::Session good;
  good.scenario = w.model().scenario();
  nlohmann::json bad_key = workbench::to_json(good);
  bad_key["scenario"]["plant"]["J"] = -1.0;
  nlohmann::json bad_format = workbench::to_json(good);
  bad_format["format"] = "something else";
  const std::pair<const char*, std::string> cases[] = {
      {"garbage.vsa.json", "{ this is not json"},
      {"bad_key.vsa.json", bad_key.dump()},
      {"bad_format.vsa.json", bad_format.dump()},
      {"missing.vsa.json", ""},
  };
  for (const auto& [name, text] : cases) {
    SCOPED_TRACE(name);
    const QString path = temp_file(dir, name);
    if (!text.empty()) std::ofstream(path.toStdString()) << text;
    EXPECT_FALSE(w.model().open_session(path.toStdString()));
    EXPECT_TRUE(test::status_message(w).startsWith(QStringLiteral("Session not opened")));
    EXPECT_EQ(vsa::to_json(w.model().scenario()), before);
    EXPECT_EQ(w.model().document().path(), study_before);
  }
  EXPECT_FALSE(w.model().open_session(temp_file(dir, "bad_key.vsa.json").toStdString()));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("plant.J"))) << test::status(w);
}

TEST(Lessons, EachOpensItsStudyRunsAndExplains) {
  MainWindow w;
  LessonsPanel* panel = test::find<LessonsPanel>(w);
  ASSERT_GE(panel->lessons().size(), 4u);
  for (int i = 0; i < static_cast<int>(panel->lessons().size()); ++i) {
    const workbench::Lesson& l = panel->lessons()[static_cast<std::size_t>(i)];
    SCOPED_TRACE(l.file);
    panel->select(i);
    EXPECT_FALSE(panel->text()->toPlainText().contains(QStringLiteral("What the plots show")));
    // The previous lesson's shortened duration is an edit: starting the next one asks first.
    QTimer discard(&w);
    QObject::connect(&discard, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
        box->button(QMessageBox::Discard)->click();
    });
    discard.start(20);
    w.model().set_speed(1.0);  // real time, so the run is still going when looked at
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    discard.stop();
    EXPECT_TRUE(w.model().document().path().ends_with(l.study));
    EXPECT_TRUE(w.model().worker().running());
    ASSERT_TRUE(
        test::applied(w.model(), {"duration", [](Scenario& s) { s.sim.duration = 0.02; }, true}));
    w.model().set_speed(0.0);
    ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }));
    EXPECT_TRUE(test::wait_until([&] {
      return panel->text()->toPlainText().contains(QStringLiteral("What the plots show"));
    }));
  }
}

}  // namespace
}  // namespace vsa::widgets
