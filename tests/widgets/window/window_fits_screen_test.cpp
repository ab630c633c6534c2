// The main window fits the 1500 × 950 screen of the README's screenshots (and a 1600 × 900
// laptop): no tab may make it wider. The triggered capture's row once did (the Bench tab's page
// asked 1035 px, the window 2066 px) and the right docks fell off the screen.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

TEST(MainWindowSize, EveryTabFitsAWindowOf1500By950) {
  MainWindow w;
  w.resize(1500, 950);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  EXPECT_LE(w.minimumSizeHint().width(), 1500);
  EXPECT_LE(w.minimumSizeHint().height(), 950);
  auto* tabs = w.findChild<PlotTabs*>();
  ASSERT_NE(tabs, nullptr);
  for (int i = 0; i < tabs->count(); ++i) {
    tabs->setCurrentIndex(i);
    QCoreApplication::processEvents();
    SCOPED_TRACE(tabs->tabText(i).toStdString());
    // What a user sees: the window keeps its size, and the tab's page is inside it.
    EXPECT_EQ(w.width(), 1500);
    const QRect page(tabs->widget(i)->mapTo(&w, QPoint(0, 0)), tabs->widget(i)->size());
    EXPECT_TRUE(w.rect().contains(page))
        << page.x() << "," << page.y() << " " << page.width() << "x" << page.height();
  }
}

}  // namespace
}  // namespace vsa::widgets
