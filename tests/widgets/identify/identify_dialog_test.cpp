// Tools → Identify… as a user drives it: the finished live run fitted, the estimates in the table,
// Apply to model reaching the live scenario and every variant, Cancel, and a bad log's message.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <string>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/bench/bench_panel.hpp"
#include "vsa/widgets/identify/identify_dialog.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

// The window on Figure 2 without friction, shown.
void show_fig2_without_friction(MainWindow& w) {
  const auto fig2 = resource_dir() / "studies" / "fig2_friction_constant_k.json";
  ASSERT_TRUE(w.model().open_study(fig2));
  w.model().select_variant(1);  // "without friction": an open-loop sine through K alone
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));  // no shortcut is used: exposed is enough
}

// Set-up shortcuts (not the behaviour under test): a 0.2 s run at 1 ms rows made with J × 1.3,
// run to its end with Run, then J set back: the model is 30 % off the record. Returns the true J.
double finished_run_with_heavier_load(MainWindow& w) {
  const double J = w.model().scenario().plant.J;
  EXPECT_TRUE(test::applied(w.model(), {"short",
                                        [](Scenario& s) {
                                          s.sim.duration = 0.2;
                                          s.sim.output_dt = 1e-3;
                                        },
                                        true}));
  EXPECT_TRUE(test::applied(w.model(), {"J x 1.3", [J](Scenario& s) { s.plant.J = 1.3 * J; }}));
  test::trigger(w, "action.run");
  EXPECT_TRUE(test::wait_until(
      [&] {
        return w.model().run_state() == workbench::RunState::kReady &&
               w.model().live_samples().size() == 201;
      },
      15000));
  EXPECT_TRUE(test::applied(w.model(), {"J", [J](Scenario& s) { s.plant.J = J; }}));
  return 1.3 * J;
}

IdentifyDialog* open_dialog(MainWindow& w) {
  test::trigger(w, "identifyAction");
  auto* dialog = w.findChild<IdentifyDialog*>();
  EXPECT_NE(dialog, nullptr);
  if (dialog != nullptr) {
    EXPECT_TRUE(QTest::qWaitForWindowExposed(dialog));
  }
  return dialog;
}

void click(QWidget* w) {
  ASSERT_NE(w, nullptr);
  QTest::mouseClick(w, Qt::LeftButton, Qt::NoModifier, w->rect().center());
}

QCheckBox* key_box(IdentifyDialog& d, const char* key) {
  return d.findChild<QCheckBox*>(QStringLiteral("identify.key.") + QLatin1String(key));
}

// Ticks exactly `keys` among the enabled boxes, with clicks, as a user does.
void tick_only(IdentifyDialog& d, std::initializer_list<const char*> keys) {
  for (QCheckBox* box : d.findChildren<QCheckBox*>()) {
    if (!box->objectName().startsWith(QStringLiteral("identify.key."))) continue;
    const std::string key = box->objectName().mid(13).toStdString();
    const bool wanted = std::find(keys.begin(), keys.end(), key) != keys.end();
    if (box->isEnabled() && box->isChecked() != wanted) click(box);
    EXPECT_EQ(box->isChecked(), wanted && box->isEnabled()) << key;
  }
}

QPushButton* button(IdentifyDialog& d, const char* name) {
  return d.findChild<QPushButton*>(QLatin1String(name));
}

QLabel* message(IdentifyDialog& d) {
  return d.findChild<QLabel*>(QStringLiteral("identify.message"));
}

TEST(IdentifyDialog, FitsTheFinishedRunShowsEstimateAndErrorAndAppliesToEveryVariant) {
  MainWindow w;
  ASSERT_NO_FATAL_FAILURE(show_fig2_without_friction(w));
  const double truth = finished_run_with_heavier_load(w);
  const double before = w.model().scenario().plant.J;
  IdentifyDialog* d = open_dialog(w);
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(key_box(*d, "friction.T_c")->isEnabled());  // friction is off in this variant
  ASSERT_NO_FATAL_FAILURE(tick_only(*d, {"plant.J"}));

  click(button(*d, "identify.fit"));
  ASSERT_TRUE(test::wait_until([&] { return d->result().has_value(); }, 30000))
      << message(*d)->text().toStdString();
  const FittedParameter& p = d->result()->parameters.at(0);
  EXPECT_EQ(p.key, "plant.J");
  EXPECT_NEAR(p.value, truth, 0.01 * truth);
  EXPECT_EQ(p.initial, before);

  // The table shows the result's numbers, as they read.
  auto* table = d->findChild<QTableWidget*>(QStringLiteral("identify.table"));
  ASSERT_EQ(table->rowCount(), 1);
  EXPECT_TRUE(table->item(0, 0)->text().contains(QStringLiteral("plant.J")));
  const QStringList estimate = table->item(0, 2)->text().split(QStringLiteral(" ± "));
  ASSERT_EQ(estimate.size(), 2) << table->item(0, 2)->text().toStdString();
  EXPECT_NEAR(estimate[0].toDouble(), p.value, 1e-5 * p.value);
  EXPECT_NEAR(estimate[1].toDouble(), p.std_error, 1e-5 * p.std_error);
  EXPECT_GT(p.std_error, 0.0);
  EXPECT_EQ(table->item(0, 3)->text(), QStringLiteral("kg·m²"));
  EXPECT_TRUE(d->findChild<QLabel*>(QStringLiteral("identify.nrmse"))
                  ->text()
                  .contains(QStringLiteral("θ_pm")));
  // Finished: the bar is full and says after how many iterations (not "17 of at most 50").
  auto* bar = d->findChild<QProgressBar*>(QStringLiteral("identify.progress"));
  EXPECT_EQ(bar->value(), bar->maximum());
  EXPECT_EQ(bar->text(),
            QStringLiteral("finished after %1 iteration(s)").arg(d->result()->iterations));
  // The residual plot's legend is off the residuals: outside the axis rect.
  auto* residuals = d->findChild<QCustomPlot*>(QStringLiteral("identify.residuals"));
  ASSERT_NE(residuals, nullptr);
  ASSERT_TRUE(residuals->legend->visible());
  EXPECT_FALSE(residuals->legend->outerRect().intersects(residuals->axisRect()->rect()))
      << "the legend covers the residuals";

  click(button(*d, "identify.copy"));
  EXPECT_TRUE(QApplication::clipboard()->text().contains(table->item(0, 2)->text()));

  if (const QByteArray dir = qgetenv("VSA_IDENTIFY_SCREENSHOT"); !dir.isEmpty()) {
    d->grab().save(QString::fromLocal8Bit(dir));  // docs/screenshots/identify.png, under Xvfb
  }

  QSignalSpy applied(d, &IdentifyDialog::applied);
  click(button(*d, "identify.apply"));
  EXPECT_EQ(w.model().scenario().plant.J, p.value);
  ASSERT_EQ(applied.count(), 1);  // the values the bench replay's overlay takes
  const auto values = applied.at(0).at(0).value<std::vector<FittedValue>>();
  ASSERT_EQ(values.size(), 1u);
  EXPECT_EQ(values[0].key, "plant.J");
  EXPECT_EQ(values[0].value, p.value);
  ASSERT_EQ(w.benchPanel()->fittedModel().size(), 1u) << "the bench replay takes the model";
  EXPECT_EQ(w.benchPanel()->fittedModel()[0].value, p.value);
  for (const Variant& v : w.model().document().study().variants) {
    EXPECT_EQ(v.scenario.plant.J, p.value) << v.label;
  }
  EXPECT_TRUE(message(*d)->text().startsWith(QStringLiteral("Applied")));
}

TEST(IdentifyDialog, CancelDuringAFitLeavesNothingApplied) {
  MainWindow w;
  ASSERT_NO_FATAL_FAILURE(show_fig2_without_friction(w));
  finished_run_with_heavier_load(w);
  const double J = w.model().scenario().plant.J, C = w.model().scenario().plant.C;
  IdentifyDialog* d = open_dialog(w);
  ASSERT_NE(d, nullptr);
  ASSERT_NO_FATAL_FAILURE(tick_only(*d, {"plant.J", "plant.C"}));
  click(button(*d, "identify.fit"));
  EXPECT_TRUE(button(*d, "identify.cancel")->isEnabled());
  EXPECT_FALSE(button(*d, "identify.fit")->isEnabled());
  click(button(*d, "identify.cancel"));
  ASSERT_TRUE(test::wait_until([&] { return button(*d, "identify.fit")->isEnabled(); }, 30000));
  EXPECT_TRUE(message(*d)->text().startsWith(QStringLiteral("Cancelled")))
      << message(*d)->text().toStdString();
  EXPECT_FALSE(d->result().has_value());
  EXPECT_FALSE(button(*d, "identify.apply")->isEnabled());
  click(button(*d, "identify.apply"));  // disabled: the click does nothing
  EXPECT_EQ(w.model().scenario().plant.J, J);
  EXPECT_EQ(w.model().scenario().plant.C, C);
  for (const Variant& v : w.model().document().study().variants) {
    EXPECT_EQ(v.scenario.plant.J, J) << v.label;
  }
}

TEST(IdentifyDialog, ALogWithoutAColumnShowsTheMessageInRedAndAppliesNothing) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("bad.csv"));
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("rig_time,theta,omega,T_meas\n0,0,0,0\n0.001,0,0,0\n");
  }
  MainWindow w;
  ASSERT_NO_FATAL_FAILURE(show_fig2_without_friction(w));
  const double J = w.model().scenario().plant.J;
  IdentifyDialog* d = open_dialog(w);
  ASSERT_NE(d, nullptr);

  // The open dialog is modal: answer it from its own event loop, typing the file's name.
  bool seen = false;
  QTimer answer;
  QObject::connect(&answer, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    seen = true;
    answer.stop();
    auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    ASSERT_NE(name, nullptr);
    name->setText(path);
    QTest::keyClick(name, Qt::Key_Return);
  });
  answer.start(20);
  click(button(*d, "identify.openLog"));
  ASSERT_TRUE(test::wait_until([&] { return seen; }));
  ASSERT_TRUE(
      test::wait_until([&] { return message(*d)->text().contains(QStringLiteral("bad")); }));
  EXPECT_TRUE(message(*d)->text().contains(QStringLiteral("no column \"theta_pm\"")))
      << message(*d)->text().toStdString();
  EXPECT_TRUE(message(*d)->styleSheet().contains(QStringLiteral("#c0392b")));
  EXPECT_FALSE(button(*d, "identify.apply")->isEnabled());
  EXPECT_EQ(w.model().scenario().plant.J, J);
}

}  // namespace
}  // namespace vsa::widgets
