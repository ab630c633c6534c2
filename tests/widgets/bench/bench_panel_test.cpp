// Bench mode against the in-process virtual rig: connect, telemetry into the plots, arm and track,
// E-STOP (button and key) while plots and logging run, a rig that dies, live gains, a disconnect
// that never blocks the GUI thread.
#include "vsa/widgets/bench/bench_panel.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "bench_wait.hpp"
#include "test_support.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/widgets/bench/bench_text.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/param_slider.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

using hw::BenchState;

// Generous: the machine is loaded (2 cores shared with builds).
using test::disconnect_and_wait;
using test::kTimeoutMs;

bool wait_state(BenchPanel& p, std::initializer_list<BenchState> wanted, int ms = kTimeoutMs) {
  return test::wait_until(
      [&] { return std::find(wanted.begin(), wanted.end(), p.state()) != wanted.end(); }, ms);
}

void connect_disarmed(BenchPanel& p) {
  // A host watchdog of 1 s instead of 200 ms: under load this VM stalls the test process for
  // 200 ms and more, and the host then rightly disarms on stale telemetry; that is not what these
  // tests are about (the watchdog test below still sees the watchdog, 1 s after the rig falls
  // silent).
  p.watchdogPeriods()->setValue(1000);
  ASSERT_TRUE(p.connectLink()) << p.bannerText().toStdString();
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed, BenchState::kError}));
  ASSERT_EQ(p.state(), BenchState::kDisarmed) << p.lastStatus().message;
}

void arm_and_wait(BenchPanel& p) {
  ASSERT_TRUE(p.arm()) << p.bannerText().toStdString();
  ASSERT_TRUE(wait_state(p, {BenchState::kArmed}));
}

TEST(BenchPanel, ConnectToTheVirtualRigFillsThePlotsAndTheLinkStatus) {
  BenchPanel p;
  EXPECT_EQ(p.linkBox()->currentIndex(), 0);  // the virtual rig is the default link
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_TRUE(test::wait_until([&] { return p.samplesReceived() > 200; }, kTimeoutMs));
  EXPECT_GT(p.plot()->pointCount(0, 0, 0), 200);  // θ
  EXPECT_GT(p.plot()->pointCount(0, 2, 1), 200);  // T_meas
  EXPECT_TRUE(p.lastStatus().handshake);
  EXPECT_EQ(p.lastStatus().rig.telemetry_rate_hz, 1000);
  // Published by the loop's statistics timer, not every cycle: the rig's 1000 Hz (measured
  // 1006–1014 Hz over the first snapshots), at least half of it on a loaded machine.
  EXPECT_TRUE(
      test::wait_until([&] { return p.lastStatus().link.loop_rate_hz > 500.0; }, kTimeoutMs))
      << p.lastStatus().link.loop_rate_hz;
  EXPECT_FALSE(p.connectButton()->isEnabled());
  // The status labels say it in words: handshake, rate, jitter, error counters.
  QStringList labels;
  for (const QLabel* l : p.findChildren<QLabel*>()) labels << l->text();
  const QString all = labels.join(QLatin1Char('\n'));
  for (const char* needle : {"protocol 1", "1000 Hz", "jitter p50/p99/max", "CRC errors 0",
                             "dropped", "out of order", "Connected, disarmed"}) {
    EXPECT_TRUE(all.contains(QString::fromUtf8(needle))) << needle << " in\n" << all.toStdString();
  }
  EXPECT_FALSE(p.lastSample().armed);
  EXPECT_EQ(p.lastSample().T_cmd, 0.0);  // disarmed: zero torque
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  EXPECT_EQ(p.state(), BenchState::kStopped);
  EXPECT_TRUE(p.connectButton()->isEnabled());
}

TEST(BenchPanel, TheVirtualRigOverSlcanConnectsToo) {
  BenchPanel p;
  p.linkBox()->setCurrentIndex(1);
  ASSERT_TRUE(p.linkBox()->currentText().contains(QStringLiteral("SLCAN")));
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  EXPECT_NE(p.connection()->describe().find("SLCAN"), std::string::npos);
  EXPECT_TRUE(test::wait_until([&] { return p.samplesReceived() > 100; }, kTimeoutMs));
  EXPECT_EQ(p.lastStatus().link.crc_errors, 0u);
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, GainsThatDoNotHoldAtTheRigRateAreRefusedWithTheReason) {
  BenchPanel p;
  Scenario sc = BenchPanel::defaultScenario();
  sc.controller.kp1 = 1500.0;  // Table 2's gains: they do not hold through a 1 kHz loop
  sc.controller.kp2 = 50.0;
  p.setScenario(sc);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_TRUE(test::wait_until([&] { return p.lastStatus().gains != hw::GainCheckState::kPending; },
                               kTimeoutMs));
  EXPECT_EQ(p.lastStatus().gains, hw::GainCheckState::kFailed) << p.lastStatus().gains_verdict;
  ASSERT_TRUE(p.armButton()->isEnabled());
  QTest::mouseClick(p.armButton(), Qt::LeftButton);
  const std::string banner = p.bannerText().toStdString();
  EXPECT_EQ(banner.rfind("Cannot arm: ", 0), 0u) << banner;
  EXPECT_NE(banner.find("1000 Hz"), std::string::npos) << "the rig's rate is named: " << banner;
  QTest::qWait(200);
  EXPECT_NE(p.state(), BenchState::kArmed);
  EXPECT_EQ(p.lastSample().T_cmd, 0.0);
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

// Answers the next modal QMessageBox by clicking `which` (from the event loop it runs); false if
// none showed within 5 s.
bool answer_message_box(QMessageBox::StandardButton which, const std::function<void()>& open) {
  bool seen = false;
  int ticks = 0;
  QTimer answer;
  QObject::connect(&answer, &QTimer::timeout, [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr) {
      if (++ticks > 250) answer.stop();
      return;
    }
    seen = true;
    answer.stop();
    QTest::mouseClick(box->button(which), Qt::LeftButton);
  });
  answer.start(20);
  open();
  return seen;
}

TEST(BenchPanel, TheExpertOverrideAsksFirstThenArmsUnverifiedGainsAndLogsIt) {
  BenchPanel p;
  Scenario sc = BenchPanel::defaultScenario();
  sc.controller.kp1 = 1500.0;  // refused by the gain check at 1 kHz (test above)
  sc.controller.kp2 = 50.0;
  p.setScenario(sc);
  p.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&p));
  QCheckBox* box = p.unverifiedGainsBox();
  // It lives on the Limits tab: click that tab first, as a user does.
  for (QTabWidget* tabs : p.findChildren<QTabWidget*>()) {
    for (int i = 0; i < tabs->count(); ++i) {
      if (tabs->tabText(i) == QStringLiteral("Limits")) {
        QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(i).center());
      }
    }
  }
  ASSERT_TRUE(box->isVisible()) << "the user can see it";
  // Cancel in the confirmation: the box stays off.
  EXPECT_TRUE(
      answer_message_box(QMessageBox::Cancel, [&] { QTest::mouseClick(box, Qt::LeftButton); }));
  EXPECT_FALSE(box->isChecked());
  // Yes: on, and the loop arms what the check would refuse; the sidecar says so.
  EXPECT_TRUE(
      answer_message_box(QMessageBox::Yes, [&] { QTest::mouseClick(box, Qt::LeftButton); }));
  ASSERT_TRUE(box->isChecked());
  QTemporaryDir dir;
  p.logPath()->setText(dir.filePath(QStringLiteral("override.csv")));
  p.logBox()->setChecked(true);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  EXPECT_FALSE(box->isEnabled()) << "set at Connect";
  EXPECT_EQ(p.lastStatus().gains, hw::GainCheckState::kOverridden);
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  std::ifstream sidecar(dir.filePath(QStringLiteral("override.csv.json")).toStdString());
  ASSERT_TRUE(sidecar.good());
  const auto meta = nlohmann::json::parse(sidecar);
  EXPECT_EQ(meta.at("allow_unverified_gains"), true) << meta.dump();
}

TEST(BenchPanel, ALogThatFailsMidRunIsReportedAndTheRunGoesOn) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("full.csv"));
  BenchPanel p;
  p.logPath()->setText(csv);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  // A file-size limit stands in for a full disk: writes past 32 KiB fail (EFBIG, not a signal).
  struct FileSizeLimit {
    rlimit old{};
    explicit FileSizeLimit(rlim_t bytes) {
      std::signal(SIGXFSZ, SIG_IGN);
      ::getrlimit(RLIMIT_FSIZE, &old);
      rlimit lim = old;
      lim.rlim_cur = bytes;
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    ~FileSizeLimit() { ::setrlimit(RLIMIT_FSIZE, &old); }
  };
  {
    FileSizeLimit limit(32 * 1024);
    ASSERT_TRUE(p.setLogging(true)) << p.bannerText().toStdString();
    EXPECT_TRUE(test::wait_until(
        [&] { return p.bannerText().startsWith(QStringLiteral("Log stopped, the run goes on")); },
        kTimeoutMs))
        << p.bannerText().toStdString();
  }
  EXPECT_TRUE(p.bannerText().contains(csv))
      << "the path is named: " << p.bannerText().toStdString();
  EXPECT_EQ(p.state(), BenchState::kArmed) << "a failed log does not stop the run";
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  // What was written is whole rows.
  const hw::BenchLog log = hw::read_bench_csv(csv.toStdString());
  EXPECT_GT(log.rows.size(), 10u);
}

TEST(BenchPanel, ConnectAndArmArmsOnceTheHandshakeIsDone) {
  BenchPanel p;
  ASSERT_TRUE(p.connectAndArm());
  EXPECT_TRUE(wait_state(p, {BenchState::kArmed}));
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, ArmedDobSmcTracksTheReference) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  // 1.5 s of reference time (rig time: the lockstep rig may run slower than the wall clock).
  ASSERT_TRUE(test::wait_until([&] { return p.lastSample().t > 1.5; }, 20000))
      << hw::to_string(p.lastStatus().reason) << " " << p.lastStatus().message;
  ASSERT_EQ(p.state(), BenchState::kArmed);
  double max_e1 = 0.0, max_T = 0.0;
  int n = 0;
  const auto& w = p.plotted();
  for (auto it = w.rbegin(); it != w.rend() && n < 500; ++it, ++n) {
    max_e1 = std::max(max_e1, std::abs(it->e1));
    max_T = std::max(max_T, std::abs(it->T_pm));
  }
  EXPECT_EQ(n, 500);
  EXPECT_LT(max_e1, 0.01) << "DOB-SMC should track within 10 mrad after a second";
  EXPECT_GT(max_T, 0.1) << "the controller drives the rig";
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, EStopButtonWhileArmedAndLoggingZerosTheTorque) {
  const QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("bench.csv"));
  BenchPanel p;
  p.logPath()->setText(csv);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_TRUE(p.setLogging(true)) << p.bannerText().toStdString();
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  ASSERT_TRUE(
      test::wait_until([&] { return p.lastSample().armed && p.lastSample().t > 0.2; }, kTimeoutMs));
  QTest::mouseClick(p.estopButton(), Qt::LeftButton);
  ASSERT_TRUE(wait_state(p, {BenchState::kEStopped}));
  EXPECT_EQ(p.lastStatus().reason, hw::DisarmReason::kEStop);
  const std::uint64_t at_estop = p.lastStatus().cycles;
  ASSERT_TRUE(test::wait_until([&] { return p.lastStatus().cycles > at_estop + 5; }, kTimeoutMs));
  EXPECT_FALSE(p.lastSample().armed);
  EXPECT_EQ(p.lastSample().T_cmd, 0.0);
  auto* rig = p.connection()->virtual_rig();
  ASSERT_NE(rig, nullptr);
  EXPECT_TRUE(test::wait_until([&] { return rig->rig().status().T_pm == 0.0; }, kTimeoutMs));
  EXPECT_FALSE(p.arm()) << "latched until Clear E-STOP";
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  // The log is closed intact: every row parses, the sidecar says how it ended.
  const hw::BenchLog log = hw::read_bench_csv(csv.toStdString());
  EXPECT_GT(log.rows.size(), 200u);
  EXPECT_TRUE(std::filesystem::exists(csv.toStdString() + ".json"));
}

TEST(BenchPanel, EscapeKeyIsAnEStop) {
  BenchPanel p;
  p.show();
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  QTest::keyClick(p.controllerPanel(), Qt::Key_Escape);  // focus anywhere in the window
  ASSERT_TRUE(wait_state(p, {BenchState::kEStopped}));
  p.clearEstop();
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed}));
  QTest::keyClick(&p, Qt::Key_F1);
  EXPECT_TRUE(wait_state(p, {BenchState::kEStopped}));
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, ARigThatStopsAnsweringIsReportedAndLeavesTheRigDisarmed) {
  BenchPanel p;
  QString alarm;
  QObject::connect(&p, &BenchPanel::alarm, [&](const QString& m) { alarm = m; });
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  p.connection()->virtual_rig()->stop();  // the rig dies
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed, BenchState::kError}));
  // Its telemetry stops and its port closes: whichever the host sees first disarms.
  EXPECT_TRUE(p.lastStatus().reason == hw::DisarmReason::kWatchdog ||
              p.lastStatus().reason == hw::DisarmReason::kLinkError)
      << hw::to_string(p.lastStatus().reason);
  EXPECT_FALSE(alarm.isEmpty());
  EXPECT_EQ(p.bannerText(), alarm);
  EXPECT_TRUE(p.bannerText().contains(bench_reason_text(p.lastStatus().reason)))
      << p.bannerText().toStdString();
  // And it stays disarmed: the user cannot arm a dead link, by the button or otherwise.
  EXPECT_FALSE(p.armButton()->isEnabled());
  EXPECT_FALSE(p.arm());
  EXPECT_FALSE(wait_state(p, {BenchState::kArmed}, 1000));
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, ASilentRigTripsTheHostWatchdog) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  p.connection()->virtual_rig()->rig().set_silent(true);  // no telemetry, commands ignored
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed, BenchState::kError}));
  EXPECT_EQ(p.lastStatus().reason, hw::DisarmReason::kWatchdog);
  EXPECT_TRUE(p.bannerText().contains(QStringLiteral("watchdog"))) << p.bannerText().toStdString();
  EXPECT_NE(p.state(), BenchState::kArmed);
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, TheAngleLimitDisarmsAndSaysWhy) {
  BenchPanel p;
  QDoubleSpinBox* limit = p.angleLimit();  // the reference climbs to 0.77 rad
  limit->setValue(0.3);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed, BenchState::kError}, 20000));
  EXPECT_EQ(p.lastStatus().reason, hw::DisarmReason::kAngleLimit);
  EXPECT_TRUE(p.bannerText().contains(QStringLiteral("angle limit")))
      << p.bannerText().toStdString();
  EXPECT_FALSE(p.limitsEditable()) << "limits are fixed while connected";
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  EXPECT_TRUE(p.limitsEditable());
}

TEST(BenchPanel, AGainChangedOnThePanelReachesTheLoop) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_TRUE(test::wait_until([&] { return p.lastStatus().cycles > 10; }, kTimeoutMs));
  const std::uint64_t before = p.lastStatus().gain_updates;
  ParamSlider* kp2 = p.controllerPanel()->kp2();
  kp2->setSliderPosition(kp2->sliderPosition() + 50);  // as a user drags it
  EXPECT_NE(p.scenario().controller.kp2, BenchPanel::defaultScenario().controller.kp2);
  EXPECT_TRUE(test::wait_until([&] { return p.lastStatus().gain_updates > before; }, kTimeoutMs));
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, TheLawCanBeSwitchedWhileArmed) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  // DOB-SMC: the observer estimate T̂d is not zero once it runs.
  ASSERT_TRUE(
      test::wait_until([&] { return std::abs(p.lastSample().T_d_hat) > 1e-3; }, kTimeoutMs));
  QComboBox* law = p.controllerPanel()->type();
  law->setFocus();
  QTest::keyClick(law, Qt::Key_Up);  // the user picks SMC (no observer) with the keyboard
  ASSERT_EQ(static_cast<ControllerType>(law->currentData().toInt()), ControllerType::kSmc);
  EXPECT_EQ(p.scenario().controller.type, ControllerType::kSmc);
  // SMC has no observer: T̂d is exactly zero in every later cycle, and the rig stays armed.
  EXPECT_TRUE(test::wait_until(
      [&] {
        const auto& w = p.plotted();
        return w.size() > 100 && std::all_of(w.end() - 100, w.end(),
                                             [](const Sample& s) { return s.T_d_hat == 0.0; });
      },
      kTimeoutMs));
  EXPECT_EQ(p.state(), BenchState::kArmed) << p.lastStatus().message;
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, TorqueLimitAndReferenceChangeLive) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  ASSERT_TRUE(test::wait_until([&] { return p.lastSample().t > 0.3; }, kTimeoutMs));
  // The reference amplitude, as a user drags its slider: θd follows at once.
  ParamSlider* amp = p.referencePanel()->amplitude();
  amp->findChild<QDoubleSpinBox*>()->setValue(0.1);  // rad, as typed by a user
  const double a = p.scenario().reference.amplitude, off = p.scenario().reference.offset;
  ASSERT_LT(a, BenchPanel::defaultScenario().reference.amplitude);
  // Eventually (the GUI thread may lag the loop on a loaded machine) the last 200 cycles follow
  // the new amplitude.
  double max_dev = 0.0;
  const bool follows = test::wait_until(
      [&] {
        const auto& w = p.plotted();
        if (w.size() < 200) return false;
        max_dev = 0.0;
        for (auto it = w.rbegin(); it != w.rbegin() + 200; ++it) {
          max_dev = std::max(max_dev, std::abs(it->theta_d - off));
        }
        return max_dev <= a + 1e-9;
      },
      kTimeoutMs);
  EXPECT_TRUE(follows) << "max |θd − offset| = " << max_dev << " rad";
  // Then a torque limit of 0.5 N·m, below what the reference needs (≈ 2 N·m): the command is
  // clamped to it, and sitting at the limit for most of 0.25 s disarms (sustained saturation).
  p.torqueLimit()->setValue(0.5);
  ASSERT_TRUE(wait_state(p, {BenchState::kDisarmed, BenchState::kError}));
  const auto st = p.lastStatus();
  EXPECT_EQ(st.reason, hw::DisarmReason::kSaturation) << st.reason_text;
  EXPECT_NE(st.reason_text.find("sat at the torque limit"), std::string::npos) << st.reason_text;
  EXPECT_TRUE(p.bannerText().contains(QStringLiteral("torque limit")))
      << p.bannerText().toStdString();
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, ALogOpensAgainWithTheSimulationOverIt) {
  const QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("replay.csv"));
  BenchPanel p;
  p.logPath()->setText(csv);
  p.logBox()->setChecked(true);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  ASSERT_TRUE(test::wait_until([&] { return p.lastSample().t > 1.0; }, 20000));
  EXPECT_FALSE(p.openLog(csv)) << "not while connected";
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  ASSERT_TRUE(p.openLog(csv)) << p.bannerText().toStdString();
  EXPECT_EQ(p.plot()->seriesCount(), 2);  // the rig and the simulation
  EXPECT_GT(p.plot()->pointCount(1, 0, 0), 500);
  // Lockstep virtual rig: the simulation lies on the rig's trace (Figure 12). Measured max
  // residual 8.5e-6 rad (rms 1.8e-6); the bound is 3× of it.
  EXPECT_GT(p.replayOverlay().t.size(), 500u);
  EXPECT_LT(p.replayOverlay().max_abs, 2.5e-5) << "rms " << p.replayOverlay().rms;
}

TEST(BenchPanel, LogOffWhileConnectedClosesTheFile) {
  const QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("off.csv"));
  BenchPanel p;
  p.logPath()->setText(csv);
  p.logBox()->setChecked(true);  // logging starts at Connect
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_TRUE(p.connection()->logging());
  ASSERT_TRUE(test::wait_until([&] { return p.lastStatus().cycles > 100; }, kTimeoutMs));
  ASSERT_TRUE(p.setLogging(false));
  EXPECT_FALSE(p.connection()->logging());
  ASSERT_TRUE(test::wait_until([&] { return !p.disconnecting(); }, kTimeoutMs));
  const std::size_t rows = hw::read_bench_csv(csv.toStdString()).rows.size();
  EXPECT_GT(rows, 50u);
  QTest::qWait(200);  // still connected, no longer logged
  EXPECT_EQ(hw::read_bench_csv(csv.toStdString()).rows.size(), rows);
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
}

TEST(BenchPanel, DisconnectDoesNotBlockTheGuiThread) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  p.disconnectLink();
  // Returned with the teardown still under way: the joins run on a worker thread, whose end is
  // only learnt from the event loop (not run yet). Joined here, nothing would be pending.
  EXPECT_TRUE(p.disconnecting()) << "the joins ran on the GUI thread";
  EXPECT_FALSE(p.connected());
  EXPECT_FALSE(p.connectButton()->isEnabled()) << "until the old link is closed";
  ASSERT_TRUE(test::wait_until([&] { return !p.disconnecting(); }, kTimeoutMs));
  EXPECT_TRUE(p.connectButton()->isEnabled());
}

// Armed with the plots drawing and the log writing, the panel keeps up with the loop: the plot
// gets the samples and the log its rows while the loop stays armed. How late the GUI thread then
// serves its events is a benchmark (BM_EventLoopLatencyBenchArmedWithPlotsAndLog), not a test.
TEST(BenchPanel, ArmedWithPlotsAndLogThePanelKeepsUpWithTheLoop) {
  const QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("busy.csv"));
  BenchPanel p;
  p.resize(1400, 900);
  p.show();
  p.logPath()->setText(csv);
  p.logBox()->setChecked(true);
  ASSERT_NO_FATAL_FAILURE(connect_disarmed(p));
  ASSERT_NO_FATAL_FAILURE(arm_and_wait(p));
  const std::uint64_t cycles = p.lastStatus().cycles;
  ASSERT_TRUE(test::wait_until([&] { return p.lastStatus().cycles > cycles + 1000; }, kTimeoutMs));
  EXPECT_EQ(p.state(), BenchState::kArmed) << p.bannerText().toStdString();
  // The plot has what the loop produced (the ring to the GUI dropped nothing), and drew it.
  EXPECT_TRUE(test::wait_until([&] { return p.samplesReceived() >= cycles + 1000; }, kTimeoutMs));
  EXPECT_EQ(p.lastStatus().samples_dropped, 0u);
  EXPECT_GT(p.plotted().size(), 500u);
  const std::uint64_t shown = p.lastStatus().cycles;  // the last the panel showed before Disconnect
  ASSERT_NO_FATAL_FAILURE(disconnect_and_wait(p));
  // The log, ticked before Connect, holds every cycle of the link from its first.
  const std::size_t rows = hw::read_bench_csv(csv.toStdString()).rows.size();
  EXPECT_GE(rows, shown);
  EXPECT_GT(rows, 1000u);
}

TEST(BenchPanel, EStopWithoutALinkSaysSo) {
  BenchPanel p;
  p.estop();
  EXPECT_TRUE(p.bannerText().contains(QStringLiteral("no rig")));
  EXPECT_TRUE(p.estopButton()->isEnabled());
}

TEST(BenchPanel, TheBenchTabMovesTheSimulationDocksAside) {
  MainWindow w;
  w.model().open_default();
  w.show();
  auto* dock = w.findChild<QDockWidget*>();
  ASSERT_NE(dock, nullptr);
  ASSERT_TRUE(test::wait_until([&] { return dock->isVisible(); }));
  w.tabs()->setCurrentWidget(w.benchPanel());
  EXPECT_TRUE(test::wait_until([&] { return !dock->isVisible(); }));
  w.tabs()->setCurrentIndex(0);  // back to the simulation
  EXPECT_TRUE(test::wait_until([&] { return dock->isVisible(); }));
}

}  // namespace
}  // namespace vsa::widgets
