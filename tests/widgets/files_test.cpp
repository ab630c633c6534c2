// Files the workbench writes and reads: exports, sessions, lessons.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QPushButton>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/lesson.hpp"
#include "vsa/widgets/lessons_panel.hpp"
#include "vsa/widgets/main_window.hpp"
#include "vsa/widgets/session.hpp"

namespace vsa::widgets {
namespace {

QString temp_file(const QTemporaryDir& dir, const char* name) {
  return dir.filePath(QString::fromLatin1(name));
}

void run_short(MainWindow& w, double duration) {
  ASSERT_TRUE(w.applyEdit(
      {QStringLiteral("duration"), [duration](Scenario& s) { s.sim.duration = duration; }, true}));
  w.setSpeed(0.0);
  w.runPause();
  ASSERT_TRUE(test::wait_until([&] { return w.worker().finished(); }));
  test::wait_until(
      [&] { return !w.liveSamples().empty() && w.liveSamples().back().t >= duration - 1e-12; });
}

TEST(Export, WritesValidPngSvgPdfAndCsv) {
  QTemporaryDir dir;
  MainWindow w;
  w.resize(1000, 700);
  w.openDefault();
  run_short(w, 0.02);

  const QString png = temp_file(dir, "plots.png");
  ASSERT_TRUE(w.exportTo(png)) << w.lastMessage().toStdString();
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 800);

  const QString svg = temp_file(dir, "plots.svg");
  ASSERT_TRUE(w.exportTo(svg)) << w.lastMessage().toStdString();
  QSvgRenderer renderer(svg);
  EXPECT_TRUE(renderer.isValid());

  const QString pdf = temp_file(dir, "plots.pdf");
  ASSERT_TRUE(w.exportTo(pdf)) << w.lastMessage().toStdString();
  QFile pdf_file(pdf);
  ASSERT_TRUE(pdf_file.open(QIODevice::ReadOnly));
  EXPECT_TRUE(pdf_file.read(5).startsWith("%PDF-"));
  EXPECT_GT(pdf_file.size(), 1000);

  const QString csv = temp_file(dir, "data.csv");
  ASSERT_TRUE(w.exportTo(csv)) << w.lastMessage().toStdString();
  std::ifstream in(csv.toStdString());
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,theta,", 0), 0u) << header;
  EXPECT_NE(header.find("e1"), std::string::npos);
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, w.liveSamples().size());

  EXPECT_FALSE(w.exportTo(temp_file(dir, "plots.bmp")));
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("bmp")));

  w.tabs()->setCurrentWidget(w.benchPanel());
  EXPECT_FALSE(w.exportTo(temp_file(dir, "bench.png")));
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("Live, Study")));
}

TEST(Session, RoundTripsThroughAFile) {
  QTemporaryDir dir;
  const QString path = temp_file(dir, "s.vsa.json");
  nlohmann::json saved;
  {
    MainWindow w;
    w.openDefault();
    ASSERT_TRUE(w.applyEdit({QStringLiteral("kp2"), [](Scenario& s) { s.controller.kp2 = 77.0; }}));
    ASSERT_TRUE(
        w.applyEdit({QStringLiteral("friction"), [](Scenario& s) { s.friction.enabled = false; }}));
    w.setSpeed(0.1);
    ASSERT_TRUE(w.saveSession(path)) << w.lastMessage().toStdString();
    saved = vsa::to_json(w.scenario());
  }
  MainWindow w;
  ASSERT_TRUE(w.openSession(path)) << w.lastMessage().toStdString();
  EXPECT_EQ(w.scenario().controller.kp2, 77.0);
  EXPECT_FALSE(w.scenario().friction.enabled);
  EXPECT_EQ(vsa::to_json(w.scenario()), saved);
  EXPECT_DOUBLE_EQ(w.worker().speed(), 0.1);
}

TEST(Session, BadFilesGiveAMessageAndLeaveTheSessionIntact) {
  QTemporaryDir dir;
  MainWindow w;
  w.openDefault();
  ASSERT_TRUE(w.applyEdit({QStringLiteral("kp2"), [](Scenario& s) { s.controller.kp2 = 12.5; }}));
  const nlohmann::json before = vsa::to_json(w.scenario());
  const QString study_before = w.studyPath();

  Session good;
  good.scenario = w.scenario();
  nlohmann::json bad_key = to_json(good);
  bad_key["scenario"]["plant"]["J"] = -1.0;
  nlohmann::json bad_format = to_json(good);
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
    EXPECT_FALSE(w.openSession(path));
    EXPECT_TRUE(w.lastMessage().startsWith(QStringLiteral("Session not opened")));
    EXPECT_EQ(vsa::to_json(w.scenario()), before);
    EXPECT_EQ(w.studyPath(), study_before);
  }
  EXPECT_FALSE(w.openSession(temp_file(dir, "bad_key.vsa.json")));
  EXPECT_TRUE(w.lastMessage().contains(QStringLiteral("plant.J"))) << w.lastMessage().toStdString();
}

TEST(Lessons, AtLeastFourShipAndEachNamesAShippedStudy) {
  const std::vector<Lesson> lessons = load_lessons(resource_dir() / "lessons");
  ASSERT_GE(lessons.size(), 4u);
  for (const Lesson& l : lessons) {
    SCOPED_TRACE(l.file);
    EXPECT_FALSE(l.title.empty());
    EXPECT_FALSE(l.predict.empty());
    EXPECT_FALSE(l.explain.empty());
    const Study st = load_study(resource_dir() / "studies" / l.study);
    EXPECT_LT(static_cast<std::size_t>(l.variant), st.variants.size());
  }
}

TEST(Lessons, AMissingKeyIsNamed) {
  QTemporaryDir dir;
  const QString path = temp_file(dir, "l.json");
  std::ofstream(path.toStdString())
      << R"({"title": "t", "study": "fig2_friction_constant_k.json"})";
  try {
    load_lesson(path.toStdString());
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("intro"), std::string::npos) << e.what();
  }
}

TEST(Lessons, EachOpensItsStudyRunsAndExplains) {
  MainWindow w;
  LessonsPanel* panel = w.lessonsPanel();
  ASSERT_GE(panel->lessons().size(), 4u);
  for (int i = 0; i < static_cast<int>(panel->lessons().size()); ++i) {
    const Lesson& l = panel->lessons()[static_cast<std::size_t>(i)];
    SCOPED_TRACE(l.file);
    panel->select(i);
    EXPECT_FALSE(panel->text()->toPlainText().contains(QStringLiteral("What the plots show")));
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    EXPECT_TRUE(w.studyPath().endsWith(QString::fromStdString(l.study)));
    EXPECT_TRUE(w.running());
    ASSERT_TRUE(w.applyEdit(
        {QStringLiteral("duration"), [](Scenario& s) { s.sim.duration = 0.02; }, true}));
    w.setSpeed(0.0);
    ASSERT_TRUE(test::wait_until([&] { return w.worker().finished(); }));
    EXPECT_TRUE(test::wait_until([&] {
      return panel->text()->toPlainText().contains(QStringLiteral("What the plots show"));
    }));
  }
}

}  // namespace
}  // namespace vsa::widgets
