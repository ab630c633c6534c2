// The bench panel with the controller on the rig (issue 12, part 4): the mode choice, the paper's
// gains at 10 kHz on the virtual rig, arming by a click, live gains uploaded off the GUI thread
// and refused with the reason, the e-stop disarming the rig's loop, the choice locked while
// connected.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench_wait.hpp"
#include "test_support.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/hardware/on_rig_session.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/panels/controller_panel.hpp"
#include "vsa/widgets/panels/param_slider.hpp"
#include "vsa/widgets/panels/reference_panel.hpp"

namespace vsa::widgets {
namespace {

using hw::BenchState;
using hw::OnRigState;

// Generous: the machine is loaded (2 cores shared with builds).
constexpr int kOnRigTimeoutMs = 20000;

void choose_on_rig(BenchPanel& p) {
  const int on_rig = p.modeBox()->findData(true);
  ASSERT_GE(on_rig, 0);
  p.modeBox()->setCurrentIndex(on_rig);  // as a user picks it
  ASSERT_TRUE(p.onRig());
}

hw::OnRigState session_state(BenchPanel& p) {
  return p.connection()->session().state();
}

void connect_ready(BenchPanel& p) {
  ASSERT_NO_FATAL_FAILURE(choose_on_rig(p));
  QTest::mouseClick(p.connectButton(), Qt::LeftButton);
  ASSERT_TRUE(p.connected()) << p.bannerText().toStdString();
  ASSERT_TRUE(p.connection()->on_rig());
  ASSERT_TRUE(test::wait_until(
      [&] { return p.state() == BenchState::kDisarmed || p.state() == BenchState::kError; },
      kOnRigTimeoutMs));
  ASSERT_EQ(session_state(p), OnRigState::kReady) << p.lastOnRigStatus().reason;
}

void arm_by_click(BenchPanel& p) {
  QTest::mouseClick(p.armButton(), Qt::LeftButton);
  ASSERT_TRUE(test::wait_until(
      [&] { return p.state() == BenchState::kArmed || p.state() == BenchState::kError; },
      kOnRigTimeoutMs));
  ASSERT_EQ(session_state(p), OnRigState::kArmed) << p.lastOnRigStatus().reason;
}

QString state_label(BenchPanel& p) {
  return p.findChild<QLabel*>(QStringLiteral("bench.state"))->text();
}

// Some label of the panel shows `text`.
bool shows(BenchPanel& p, const QString& text) {
  const QList<QLabel*> labels = p.findChildren<QLabel*>();
  return std::any_of(labels.begin(), labels.end(),
                     [&](const QLabel* l) { return l->text().contains(text); });
}

TEST(BenchOnRig, ThePapersGainsRunOnTheVirtualRigArmedByAClick) {
  BenchPanel p;
  EXPECT_FALSE(p.onRig()) << "the host loop stays the default";
  EXPECT_DOUBLE_EQ(p.controllerPanel()->kp1()->value(), 150.0);  // a tenth, host loop
  ASSERT_NO_FATAL_FAILURE(choose_on_rig(p));
  // Table 2, as in resources/studies/fig7_tracking_constant_k.json, unscaled.
  EXPECT_DOUBLE_EQ(p.controllerPanel()->kp1()->value(), 1500.0);
  EXPECT_DOUBLE_EQ(p.controllerPanel()->kp2()->value(), 50.0);
  EXPECT_DOUBLE_EQ(p.controllerPanel()->eta1()->value(), 0.1);
  EXPECT_DOUBLE_EQ(p.controllerPanel()->X()->value(), 3.9);
  EXPECT_DOUBLE_EQ(p.torqueLimit()->value(), BenchPanel::kOnRigTorqueLimitNm);
  EXPECT_GE(p.torqueLimit()->value(), 100.0);  // Figure 7's loop peaks at 77 N·m
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  const hw::OnRigStatus ready = p.connection()->session().status();
  EXPECT_DOUBLE_EQ(ready.gains.kp1, 1500.0);  // what the rig runs
  EXPECT_DOUBLE_EQ(ready.gains.kp2, 50.0);
  EXPECT_EQ(p.connection()->on_rig_settings().control_rate_hz, 10000u);
  EXPECT_LE(ready.limits.torque_Nm, BenchPanel::kOnRigTorqueLimitNm);  // the host's limit holds
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  EXPECT_TRUE(state_label(p).contains(QStringLiteral("ARMED"))) << state_label(p).toStdString();
  const std::uint64_t at_arm = p.samplesReceived();
  ASSERT_TRUE(test::wait_until(
      [&] { return p.lastSample().armed && p.samplesReceived() > at_arm + 500; }, kOnRigTimeoutMs));
  EXPECT_GT(p.plotted().size(), 500u);
  // The rig's last Ack and the gains in force are in the status box.
  const std::string ack = p.lastOnRigStatus().last_ack;
  ASSERT_FALSE(ack.empty());
  EXPECT_TRUE(
      shows(p, QStringLiteral("last Ack: ") +
                   QString::fromStdString(ack.substr(0, std::min<std::size_t>(20, ack.size())))));
  EXPECT_TRUE(shows(p, QStringLiteral("gains in force: k_p1 1500 · k_p2 50")));
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, AGainOutsideTheLmiBandIsRefusedAndTheGainsInForceStay) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  ParamSlider* X = p.controllerPanel()->X();
  X->setSliderPosition(ParamSlider::kSteps);  // X = 100, far above the LMI band (as a user drags)
  ASSERT_TRUE(test::wait_until(
      [&] { return p.bannerText().contains(QStringLiteral("keeps the gains in force")); },
      kOnRigTimeoutMs))
      << p.bannerText().toStdString();
  EXPECT_TRUE(p.bannerText().contains(QStringLiteral("controller.X")))
      << p.bannerText().toStdString();
  const hw::OnRigStatus st = p.connection()->session().status();
  EXPECT_DOUBLE_EQ(st.gains.X, 3.9);
  EXPECT_DOUBLE_EQ(st.gains.kp1, 1500.0);
  EXPECT_EQ(st.state, OnRigState::kReady);
  // The panel shows the gains in force again; a good edit then goes through.
  ASSERT_TRUE(test::wait_until([&] { return X->value() == 3.9; }, kOnRigTimeoutMs));
  ParamSlider* kp2 = p.controllerPanel()->kp2();
  kp2->setSliderPosition(kp2->sliderPosition() - 50);
  const double wanted = p.scenario().controller.kp2;
  ASSERT_NE(wanted, 50.0);
  ASSERT_TRUE(test::wait_until(
      [&] { return p.connection()->session().status().gains.kp2 == wanted; }, kOnRigTimeoutMs));
  EXPECT_TRUE(test::wait_until(
      [&] { return p.bannerText().contains(QStringLiteral("Gains accepted")); }, kOnRigTimeoutMs))
      << p.bannerText().toStdString();
  EXPECT_DOUBLE_EQ(p.connection()->session().status().gains.X, 3.9);
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, TheEStopDisarmsTheRigsLoopAndLatches) {
  BenchPanel p;
  p.show();
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  auto* rig = p.connection()->virtual_rig();
  ASSERT_NE(rig, nullptr);
  ASSERT_TRUE(test::wait_until([&] { return rig->rig().status().enabled; }, kOnRigTimeoutMs));
  QTest::keyClick(p.controllerPanel(), Qt::Key_Escape);  // focus anywhere in the window
  ASSERT_TRUE(
      test::wait_until([&] { return session_state(p) == OnRigState::kReady; }, kOnRigTimeoutMs))
      << hw::to_string(session_state(p));
  EXPECT_TRUE(test::wait_until([&] { return !rig->rig().status().enabled; }, kOnRigTimeoutMs));
  EXPECT_TRUE(
      test::wait_until([&] { return p.state() == BenchState::kEStopped; }, kOnRigTimeoutMs));
  EXPECT_FALSE(p.armButton()->isEnabled());
  EXPECT_FALSE(p.arm()) << "latched until Clear E-STOP";
  EXPECT_EQ(session_state(p), OnRigState::kReady);
  p.clearEstop();
  EXPECT_EQ(p.state(), BenchState::kDisarmed);
  // The button works as well as the key, and again after a clear.
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  QTest::mousePress(p.estopButton(), Qt::LeftButton);
  EXPECT_TRUE(
      test::wait_until([&] { return session_state(p) == OnRigState::kReady; }, kOnRigTimeoutMs));
  QTest::mouseRelease(p.estopButton(), Qt::LeftButton);
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, ARigThatDiesIsReportedWithTheSessionsReasonAndCannotBeArmed) {
  BenchPanel p;
  QString alarm;
  QObject::connect(&p, &BenchPanel::alarm, [&](const QString& m) { alarm = m; });
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  p.connection()->virtual_rig()->stop();  // the rig dies
  ASSERT_TRUE(test::wait_until([&] { return p.state() == BenchState::kError; }, kOnRigTimeoutMs));
  EXPECT_EQ(session_state(p), OnRigState::kFailed);
  const std::string reason = p.connection()->session().status().reason;
  ASSERT_FALSE(reason.empty());
  EXPECT_EQ(p.bannerText(), alarm);
  EXPECT_TRUE(p.bannerText().contains(QString::fromStdString(reason)))
      << p.bannerText().toStdString();
  EXPECT_TRUE(state_label(p).contains(QStringLiteral("failed"))) << state_label(p).toStdString();
  EXPECT_FALSE(p.armButton()->isEnabled());
  EXPECT_FALSE(p.arm());
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, AReferenceEditWhileConnectedWaitsForTheNextConnect) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  // Protocol v2 takes the reference with the uploads: the edit is the panel's until Connect.
  p.referencePanel()->amplitude()->findChild<QDoubleSpinBox*>()->setValue(0.1);
  EXPECT_DOUBLE_EQ(p.scenario().reference.amplitude, 0.1);
  const std::uint64_t before = p.samplesReceived();
  EXPECT_TRUE(
      test::wait_until([&] { return p.samplesReceived() > before + 500; }, kOnRigTimeoutMs));
  EXPECT_EQ(session_state(p), OnRigState::kArmed);
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, TheLogHasTheSessionsSamplesAndSaysOnRig) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString csv = dir.filePath(QStringLiteral("on_rig.csv"));
  BenchPanel p;
  p.logPath()->setText(csv);
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  ASSERT_TRUE(p.setLogging(true)) << p.bannerText().toStdString();
  ASSERT_NO_FATAL_FAILURE(arm_by_click(p));
  ASSERT_TRUE(test::wait_until([&] { return p.lastSample().t > 0.2; }, kOnRigTimeoutMs));
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
  const hw::BenchLog log = hw::read_bench_csv(csv.toStdString());
  ASSERT_GT(log.rows.size(), 1000u);  // 5000 samples/s
  const std::vector<hw::BenchSample> rows = hw::samples_from_log(log);
  EXPECT_TRUE(std::any_of(rows.begin(), rows.end(),
                          [](const hw::BenchSample& r) { return r.armed && r.t > 0.1; }));
  std::ifstream side(csv.toStdString() + ".json");
  const nlohmann::json j = nlohmann::json::parse(side);
  EXPECT_EQ(j.at("mode"), "on-rig");
  EXPECT_EQ(j.at("limits").at("torque_Nm").get<double>(), BenchPanel::kOnRigTorqueLimitNm);
  EXPECT_EQ(j.at("scenario").at("controller").at("kp1").get<double>(), 1500.0);
}

TEST(BenchOnRig, ConnectAndArmArmsTheRigsLoopOnceItIsReady) {
  BenchPanel p;
  ASSERT_NO_FATAL_FAILURE(choose_on_rig(p));
  ASSERT_TRUE(p.connectAndArm()) << p.bannerText().toStdString();
  ASSERT_TRUE(test::wait_until(
      [&] { return p.state() == BenchState::kArmed || p.state() == BenchState::kError; },
      kOnRigTimeoutMs));
  EXPECT_EQ(session_state(p), OnRigState::kArmed) << p.lastOnRigStatus().reason;
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
}

TEST(BenchOnRig, TheModeCannotChangeWhileConnected) {
  BenchPanel p;
  p.show();
  ASSERT_NO_FATAL_FAILURE(choose_on_rig(p));
  EXPECT_FALSE(p.watchdogPeriods()->isEnabled()) << "the host loop's own settings do not apply";
  ASSERT_NO_FATAL_FAILURE(connect_ready(p));
  EXPECT_FALSE(p.modeBox()->isEnabled());
  QTest::keyClick(p.modeBox(), Qt::Key_Up);  // a disabled box takes no key
  EXPECT_TRUE(p.onRig());
  EXPECT_DOUBLE_EQ(p.controllerPanel()->kp1()->value(), 1500.0);
  ASSERT_NO_FATAL_FAILURE(test::disconnect_and_wait(p, kOnRigTimeoutMs));
  EXPECT_TRUE(p.modeBox()->isEnabled());
  p.modeBox()->setCurrentIndex(p.modeBox()->findData(false));
  EXPECT_FALSE(p.onRig());
  EXPECT_DOUBLE_EQ(p.controllerPanel()->kp1()->value(), 150.0);  // back to the host loop's
  EXPECT_DOUBLE_EQ(p.torqueLimit()->value(), BenchPanel::kHostLoopTorqueLimitNm);
  EXPECT_TRUE(p.watchdogPeriods()->isEnabled());
}

}  // namespace
}  // namespace vsa::widgets
