// The bench tab as a newcomer meets it (issue 11, items 5, 9 and 12), through the real window and
// the mouse and keyboard: a port typed into the Port box (a working rig's pty, one that never
// answers, one that answers garbage, one that cannot be opened, one that does not exist), buttons
// that stay where the hand aims through Connect → Arm → E-STOP → Clear, and the window's dock
// tabs coming back as the user left them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../../port_denied.hpp"
#include "../../scratch.hpp"
#include "bench_wait.hpp"
#include "test_support.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/pty.hpp"
#include "vsa/hardware/virtual_rig.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

using hw::BenchState;

using test::kTimeoutMs;
const QColor kAlarmRed(0xc0, 0x39, 0x2b);

// The window with the Bench tab picked by a click on its tab, as a user opens it.
struct BenchWindow {
  MainWindow window;
  BenchPanel* panel = nullptr;
  std::vector<BenchState> states;  // every state the panel went through

  BenchWindow() {
    window.model().open_default();
    window.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
    panel = window.benchPanel();
    clickTab(window.tabs()->tabBar(), window.tabs()->indexOf(panel));
    // The window's docks step aside (bench_docks.hpp): the panel takes their room.
    EXPECT_TRUE(test::wait_until([&] {
      const auto docks = window.findChildren<QDockWidget*>();
      return panel->isVisible() && std::none_of(docks.begin(), docks.end(),
                                                [](QDockWidget* d) { return d->isVisible(); });
    }));
    QTest::qWait(50);  // the layout settles
    QObject::connect(panel, &BenchPanel::stateChanged,
                     [this](BenchState s) { states.push_back(s); });
    // A host watchdog of 1 s: this loaded VM stalls the test process for 200 ms and more (see
    // bench_panel_test.cpp); not what these tests are about.
    panel->watchdogPeriods()->setValue(1000);
  }

  static void clickTab(QTabBar* bar, int index) {
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
  }
  template <class T>
  T* child(const char* name) const {
    return panel->findChild<T*>(QString::fromLatin1(name));
  }
  QComboBox* port() const { return child<QComboBox>("bench.port"); }
  QLabel* banner() const { return child<QLabel>("bench.banner"); }

  // Selects the Port box's text and types `text` over it.
  void typePort(const std::string& text) const {
    QLineEdit* edit = port()->lineEdit();
    EXPECT_NE(edit, nullptr) << "the Port box is not editable";
    if (edit == nullptr) return;
    QTest::mouseClick(edit, Qt::LeftButton);
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, QString::fromStdString(text));
  }
  void click(QPushButton* button) const {
    ASSERT_TRUE(button->isVisible() && button->isEnabled()) << button->text().toStdString();
    QTest::mouseClick(button, Qt::LeftButton);
  }
  bool waitState(std::initializer_list<BenchState> wanted, int ms = kTimeoutMs) const {
    return test::wait_until(
        [&] { return std::find(wanted.begin(), wanted.end(), panel->state()) != wanted.end(); },
        ms);
  }
  bool everArmed() const {
    return std::find(states.begin(), states.end(), BenchState::kArmed) != states.end() ||
           panel->state() == BenchState::kArmed;
  }
  // The banner's colour as drawn (inside its padding, left of the text).
  QColor bannerColour() const {
    const QImage image = banner()->grab().toImage();
    return image.pixelColor(2, image.height() / 2);
  }
  void disconnect() {
    if (!panel->connected()) return;
    click(child<QPushButton>("bench.disconnect"));
    EXPECT_TRUE(test::wait_until([&] { return !panel->disconnecting(); }, kTimeoutMs));
  }
};

// Expects the banner to show an alarm that contains every one of `words`.
void expect_alarm(const BenchWindow& b, std::initializer_list<const char*> words) {
  const QString text = b.banner()->text();
  EXPECT_TRUE(b.banner()->isVisible()) << text.toStdString();
  for (const char* w : words) {
    EXPECT_TRUE(text.contains(QString::fromUtf8(w)))
        << "no \"" << w << "\" in: " << text.toStdString();
  }
  EXPECT_EQ(b.bannerColour(), kAlarmRed) << b.bannerColour().name().toStdString();
}

TEST(BenchUserPath, ThePtyOfARigTypedIntoThePortBoxConnects) {
  // What vsa-rig-sim does: a rig behind a pty whose path it prints.
  hw::RigOptions ro;
  ro.telemetry_rate_hz = 1000;
  ro.lockstep = true;
  ro.watchdog_s = 0.5;
  hw::VirtualRigOnPty rig(BenchPanel::defaultScenario(), ro);
  BenchWindow b;
  b.typePort(rig.port());
  EXPECT_EQ(b.port()->currentText().toStdString(), rig.port());
  b.click(b.child<QPushButton>("bench.connect"));
  ASSERT_TRUE(b.waitState({BenchState::kDisarmed, BenchState::kError}))
      << b.banner()->text().toStdString();
  EXPECT_EQ(b.panel->state(), BenchState::kDisarmed) << b.panel->lastStatus().message;
  EXPECT_NE(b.panel->connection()->describe().find(rig.port()), std::string::npos)
      << b.panel->connection()->describe();
  EXPECT_TRUE(b.banner()->isHidden()) << b.banner()->text().toStdString();
  b.disconnect();
}

TEST(BenchUserPath, APortThatNeverAnswersSaysNoHandshakeAndNeverArms) {
  hw::PtyPair silent;  // opens, and nobody ever answers on it
  BenchWindow b;
  b.typePort(silent.slave_path());
  b.click(b.child<QPushButton>("bench.connect"));
  // The user reaches for Arm at once: it is not armable before a handshake.
  EXPECT_FALSE(b.child<QPushButton>("bench.arm")->isEnabled());
  QTest::mouseClick(b.child<QPushButton>("bench.arm"), Qt::LeftButton);
  ASSERT_TRUE(b.waitState({BenchState::kError}));
  ASSERT_TRUE(test::wait_until([&] { return b.banner()->isVisible(); }));
  expect_alarm(b, {"No handshake within 2000 ms: check the port and the baud rate",
                   "no answer to the handshake", silent.slave_path().c_str()});
  EXPECT_FALSE(b.everArmed());
  EXPECT_FALSE(b.child<QPushButton>("bench.arm")->isEnabled());
  b.disconnect();
  EXPECT_FALSE(b.everArmed());
}

TEST(BenchUserPath, APortThatAnswersGarbageSaysWhatArrivedAndNeverArms) {
  // A rig at another baud rate, or another device: bytes arrive, none of them a valid frame.
  hw::PtyPair liar;
  QTimer noise;
  QObject::connect(&noise, &QTimer::timeout, [&] {
    static constexpr std::array<char, 12> kJunk{'\x05', '\x31', '\x7f', '\x22', '\x00', '\x13',
                                                '\x55', '\x02', '\x00', '\xaa', '\x10', '\x00'};
    [[maybe_unused]] const ssize_t n = ::write(liar.master_fd(), kJunk.data(), kJunk.size());
  });
  noise.start(20);
  BenchWindow b;
  b.typePort(liar.slave_path());
  b.click(b.child<QPushButton>("bench.connect"));
  ASSERT_TRUE(b.waitState({BenchState::kError}));
  ASSERT_TRUE(test::wait_until([&] { return b.banner()->isVisible(); }));
  expect_alarm(b, {"No handshake within 2000 ms: check the port and the baud rate", "rejected"});
  EXPECT_FALSE(b.everArmed());
  noise.stop();
  b.disconnect();
}

TEST(BenchUserPath, APortThatCannotBeOpenedNamesThePermissionAndTheGroupToJoin) {
  const auto scratch = vsa::test::unique_temp("vsa_bench_denied");
  std::filesystem::create_directories(scratch);
  const std::string denied = vsa::test::path_denied(scratch);
  if (denied.empty()) GTEST_SKIP() << "no path this process is refused (EACCES) here";
  BenchWindow b;
  b.typePort(denied);
  b.click(b.child<QPushButton>("bench.connect"));
  const std::string join = "usermod -aG " + vsa::test::group_to_join(denied);
  expect_alarm(b, {"Could not connect", "Permission denied", join.c_str(), denied.c_str()});
  EXPECT_FALSE(b.panel->connected());
  EXPECT_FALSE(b.everArmed());
  // The user can try again (once the link that never ran is closed, off the GUI thread).
  EXPECT_TRUE(test::wait_until([&] { return b.child<QPushButton>("bench.connect")->isEnabled(); }));
  std::filesystem::remove_all(scratch);
}

TEST(BenchUserPath, APortThatDoesNotExistSaysSo) {
  BenchWindow b;
  b.typePort("/dev/serial/by-id/usb-no-such-rig-if00-port0");
  b.click(b.child<QPushButton>("bench.connect"));
  expect_alarm(b, {"Could not connect", "usb-no-such-rig-if00-port0", "no such port"});
  EXPECT_FALSE(b.panel->connected());
}

// With Log ticked, the log is opened before the port (so that it holds every cycle): a port that
// cannot be opened leaves a log whose sidecar says why the link never ran, and the user can
// connect again.
TEST(BenchUserPath, ALogTickedForAPortThatDoesNotExistSaysWhyItHasNoRows) {
  const auto scratch = vsa::test::unique_temp("vsa_bench_no_port");
  std::filesystem::create_directories(scratch);
  const std::string csv = (scratch / "never.csv").string();
  BenchWindow b;
  // The panel's Log tab, then the file and the tick.
  QTabWidget* tabs = nullptr;
  int index = -1;
  for (QTabWidget* t : b.panel->findChildren<QTabWidget*>()) {
    for (int i = 0; i < t->count(); ++i) {
      if (t->widget(i)->isAncestorOf(b.panel->logBox())) {
        tabs = t;
        index = i;
      }
    }
  }
  ASSERT_NE(tabs, nullptr) << "the Log tab";
  BenchWindow::clickTab(tabs->tabBar(), index);
  ASSERT_TRUE(test::wait_until([&] { return b.panel->logBox()->isVisible(); }));
  b.panel->logPath()->setText(QString::fromStdString(csv));
  QTest::mouseClick(b.panel->logBox(), Qt::LeftButton);
  ASSERT_TRUE(b.panel->logBox()->isChecked());
  b.typePort("/dev/serial/by-id/usb-no-such-rig-if00-port0");
  b.click(b.child<QPushButton>("bench.connect"));
  expect_alarm(b, {"Could not connect", "no such port"});
  EXPECT_FALSE(b.panel->connected());
  // What the Log tab says: closed because the link never ran, not "at Disconnect".
  const QString said = b.child<QLabel>("bench.log_text")->text();
  EXPECT_TRUE(said.contains(QStringLiteral("the link never ran"))) << said.toStdString();
  EXPECT_TRUE(said.contains(QStringLiteral("no such port"))) << said.toStdString();
  EXPECT_FALSE(said.contains(QStringLiteral("Disconnect"))) << said.toStdString();
  EXPECT_TRUE(said.contains(QString::fromStdString(csv))) << said.toStdString();
  ASSERT_TRUE(test::wait_until([&] { return b.child<QPushButton>("bench.connect")->isEnabled(); }));
  const auto log = hw::read_bench_csv(csv);
  EXPECT_TRUE(log.rows.empty());
  std::ifstream sidecar(csv + ".json");
  const nlohmann::json meta = nlohmann::json::parse(sidecar, nullptr, false);
  ASSERT_TRUE(meta.is_object());
  const std::string outcome = meta.value("outcome", std::string());
  EXPECT_NE(outcome.find("could not connect"), std::string::npos) << outcome;
  EXPECT_NE(outcome.find("no such port"), std::string::npos) << outcome;
  std::filesystem::remove_all(scratch);
}

TEST(BenchUserPath, AnEmptyPortSaysSo) {
  BenchWindow b;
  b.typePort("");
  b.click(b.child<QPushButton>("bench.connect"));
  expect_alarm(b, {"Could not connect", "no port"});
  EXPECT_FALSE(b.panel->connected());
}

// Where each button of the bench panel is, in window coordinates, and the tab bar under them.
std::string rect_text(QWidget* w, const QWidget& window) {
  const QPoint p = w->mapTo(&window, QPoint(0, 0));
  return std::to_string(p.x()) + "," + std::to_string(p.y()) + " " + std::to_string(w->width()) +
         "x" + std::to_string(w->height());
}
std::map<std::string, std::string> layout_of(const BenchWindow& b) {
  std::map<std::string, std::string> out;
  for (QPushButton* button : b.panel->findChildren<QPushButton*>()) {
    if (button->isVisible()) out[button->text().toStdString()] = rect_text(button, b.window);
  }
  for (QTabBar* bar : b.panel->findChildren<QTabBar*>()) {
    if (bar->isVisible()) out["tabs"] = rect_text(bar, b.window);
  }
  return out;
}

// Every label of the Rig box shows all of its text (word-wrapped: its height holds all lines).
void expect_rig_text_shown(const BenchWindow& b, const char* when) {
  auto* box = b.child<QLabel>("bench.state")->parentWidget();
  for (QLabel* label : box->findChildren<QLabel*>()) {
    if (!label->isVisible() || label->text().isEmpty()) continue;
    EXPECT_LE(label->heightForWidth(label->width()), label->height())
        << when << ": cut: " << label->text().toStdString();
  }
}

TEST(BenchUserPath, NoButtonMovesThroughConnectArmEStopClearDisconnect) {
  BenchWindow b;
  const std::map<std::string, std::string> before = layout_of(b);
  ASSERT_GE(before.size(), 8u);  // Rescan, Connect, Disconnect, E-STOP, Arm, Disarm, Clear, tabs
  const auto expect_still = [&](const char* when) {
    QTest::qWait(2 * BenchPanel::kPollIntervalMs);  // a poll or two: the status text is shown
    const std::map<std::string, std::string> now = layout_of(b);
    for (const auto& [name, rect] : before) {
      const auto it = now.find(name);
      ASSERT_NE(it, now.end()) << when << ": " << name << " is gone";
      EXPECT_EQ(it->second, rect) << when << ": " << name << " moved";
    }
    expect_rig_text_shown(b, when);
  };
  b.click(b.child<QPushButton>("bench.connect"));  // the virtual rig, the default port
  ASSERT_TRUE(b.waitState({BenchState::kDisarmed, BenchState::kError}));
  ASSERT_EQ(b.panel->state(), BenchState::kDisarmed) << b.panel->lastStatus().message;
  ASSERT_TRUE(test::wait_until([&] { return b.panel->samplesReceived() > 100; }, kTimeoutMs));
  expect_still("connected");
  b.click(b.child<QPushButton>("bench.arm"));
  ASSERT_TRUE(b.waitState({BenchState::kArmed})) << b.banner()->text().toStdString();
  expect_still("armed");
  b.click(b.child<QPushButton>("bench.estop"));
  ASSERT_TRUE(b.waitState({BenchState::kEStopped}));
  EXPECT_TRUE(b.banner()->isVisible());
  expect_still("e-stopped (banner shown)");
  b.click(b.child<QPushButton>("bench.clearEstop"));
  ASSERT_TRUE(b.waitState({BenchState::kDisarmed}));
  expect_still("cleared");
  b.disconnect();
  expect_still("disconnected");
}

// What the window's dock tab bars show: each group's tabs in order, and the one in front.
std::set<std::pair<std::vector<std::string>, std::string>> dock_tabs(const MainWindow& w) {
  std::set<std::pair<std::vector<std::string>, std::string>> out;
  for (QTabBar* bar : w.findChildren<QTabBar*>()) {
    if (bar->parentWidget() != &w || !bar->isVisible()) continue;  // the docks' tab bars only
    std::vector<std::string> texts;
    for (int i = 0; i < bar->count(); ++i) texts.push_back(bar->tabText(i).toStdString());
    out.insert({texts, bar->tabText(bar->currentIndex()).toStdString()});
  }
  return out;
}

std::set<std::string> docks_shown(const MainWindow& w) {
  std::set<std::string> out;
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
    if (d->isVisible()) out.insert(d->windowTitle().toStdString());
  }
  return out;
}

// Clicks the tab titled `title` in the window's dock tab bars.
void click_dock_tab(const MainWindow& w, const char* title) {
  for (QTabBar* bar : w.findChildren<QTabBar*>()) {
    if (bar->parentWidget() != &w || !bar->isVisible()) continue;
    for (int i = 0; i < bar->count(); ++i) {
      if (bar->tabText(i) == QString::fromUtf8(title)) {
        BenchWindow::clickTab(bar, i);
        return;
      }
    }
  }
  ADD_FAILURE() << "no dock tab " << title;
}

TEST(BenchUserPath, TheDockTabsComeBackAsTheUserLeftThem) {
  MainWindow w;
  w.model().open_default();
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  // The user brings other tabs to the front than the window's defaults (Plant, Metrics).
  click_dock_tab(w, "Simulation");
  click_dock_tab(w, "Table 2");
  QTest::qWait(50);
  const auto tabs_before = dock_tabs(w);
  const auto docks_before = docks_shown(w);
  ASSERT_GE(tabs_before.size(), 2u);
  QTabBar* central = w.tabs()->tabBar();
  for (int round = 0; round < 2; ++round) {
    BenchWindow::clickTab(central, w.tabs()->indexOf(w.benchPanel()));
    ASSERT_TRUE(test::wait_until([&] { return docks_shown(w).empty(); }))
        << "the docks stay on the Bench tab";
    BenchWindow::clickTab(central, 0);  // back to Live
    ASSERT_TRUE(test::wait_until([&] { return !docks_shown(w).empty(); }));
    QTest::qWait(50);
    EXPECT_EQ(docks_shown(w), docks_before) << "round " << round;
    EXPECT_EQ(dock_tabs(w), tabs_before) << "round " << round;
  }
}

}  // namespace
}  // namespace vsa::widgets
