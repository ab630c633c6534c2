// Help → About shows the version and the paper; Help → User guide shows docs/user-guide.md, or
// where it looked for it (issue 17).
#include <gtest/gtest.h>

#include <QLabel>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <cstdlib>

#include "test_support.hpp"
#include "vsa/core/version.hpp"
#include "vsa/widgets/window/help_menu.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

TEST(HelpMenu, IsTheLastMenuOfTheWindow) {
  MainWindow w;
  const QList<QAction*> menus = w.menuBar()->actions();
  ASSERT_FALSE(menus.isEmpty());
  EXPECT_EQ(menus.back()->text(), QStringLiteral("&Help"));
}

TEST(HelpMenu, AboutShowsTheVersionAndThePapersCitation) {
  MainWindow w;
  test::trigger(w, "action.help.about");
  auto* about = test::find<AboutDialog>(w);
  ASSERT_NE(about, nullptr);
  EXPECT_TRUE(about->isVisible());
  const QString version = test::find<QLabel>(*about, "about.version")->text();
  EXPECT_TRUE(version.contains(QString::fromUtf8(vsa::version()))) << version.toStdString();
  EXPECT_TRUE(version.contains(QRegularExpression(QStringLiteral("\\b\\d+\\.\\d+\\.\\d+\\b"))));
  const QString citation = test::find<QLabel>(*about, "about.citation")->text();
  EXPECT_TRUE(
      citation.contains(QStringLiteral("Variable Stiffness Actuator System Based on "
                                       "Two-Inertial-System")))
      << citation.toStdString();
  EXPECT_TRUE(citation.contains(QStringLiteral("Mathematics, 2023")));
}

TEST(HelpMenu, UserGuideShowsTheGuide) {
  MainWindow w;
  test::trigger(w, "action.help.guide");
  auto* guide = test::find<UserGuideDialog>(w);
  ASSERT_NE(guide, nullptr);
  const QString text = guide->browser()->toPlainText();
  EXPECT_TRUE(text.contains(QStringLiteral("Reproduce a figure of the paper")))
      << text.left(300).toStdString();
}

TEST(HelpMenu, AGuideThatIsNotThereSaysWhereItLooked) {
  QTemporaryDir empty;  // a resource folder with no docs next to it
  ASSERT_TRUE(empty.isValid());
  ASSERT_EQ(::setenv("VSA_RESOURCE_DIR", qPrintable(empty.path()), 1), 0);
  UserGuideDialog guide;
  ::unsetenv("VSA_RESOURCE_DIR");
  const QString text = guide.browser()->toPlainText();
  EXPECT_TRUE(text.contains(QStringLiteral("user guide not found: tried"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("doc/vsa-workbench/user-guide.md")));
}

}  // namespace
}  // namespace vsa::widgets
