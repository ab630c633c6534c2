// The Frequency tab (issue 14) as a user meets it in the window: the Bode plot on a log axis, the
// modes marked where the core puts them, K typed into its field moving the load mode, Pin, Export
// (and its failure), the open and the unstable loop, a measured FRF from a CSV log.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <cmath>
#include <fstream>
#include <random>

#include "test_support.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/widgets/frequency/frequency_tab.hpp"
#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

// One step of the model's log grid, as a ratio.
const double kGridStep =
    std::pow(FrequencyTab::kToHz / FrequencyTab::kFromHz, 1.0 / (FrequencyTab::kPoints - 1));

void show_frequency_tab(MainWindow& w) {
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  auto* tabs = test::find<PlotTabs>(w);
  const int index = tabs->indexOf(test::find<FrequencyTab>(w));
  ASSERT_GE(index, 0);
  QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(index).center());
  ASSERT_EQ(tabs->currentIndex(), index);
  QTest::qWait(20);  // the coalesced recompute runs
}

double marker_hz(const MainWindow& w, const char* name) {
  auto* line = test::find<QCPItemStraightLine>(*test::find<QCustomPlot>(w, "frequency.plot"), name);
  return line != nullptr && line->visible() ? line->point1->coords().x() : std::nan("");
}

ModalFrequencies core_modes(const Scenario& s) {
  return modal_frequencies(linearise_plant(s, start_point(s)));
}

QString readout(const MainWindow& w) {
  return test::find<QLabel>(w, "frequency.readout")->text();
}

// A curve of the plot, by name: frequency.model (the plant's magnitude), frequency.loop (L's).
QCPGraph* graph(const MainWindow& w, const char* name) {
  return test::find<QCPGraph>(*test::find<QCustomPlot>(w, "frequency.plot"), name);
}
QCPGraph* model_graph(const MainWindow& w) {
  return graph(w, "frequency.model");
}

// K0 typed into its field, as a user does.
void type_k0(MainWindow& w, const QString& value) {
  auto* k0 = w.findChild<KeySlider*>(QStringLiteral("stiffness.K0"));
  ASSERT_NE(k0, nullptr);
  auto* spin = k0->findChild<QDoubleSpinBox*>();
  spin->selectAll();
  QTest::keyClicks(spin, value);
  QTest::keyClick(spin, Qt::Key_Return);
  ASSERT_EQ(w.model().scenario().stiffness.K0(), value.toDouble());
}

// Clicks Export CSV… and types `path` into the save dialog it opens.
void export_through_dialog(MainWindow& w, const QString& path) {
  bool seen = false;
  int ticks = 0;
  QTimer answer;
  QObject::connect(&answer, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    seen = true;
    if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) {
      name->setText(path);
    }
    if (dialog->selectedFiles().value(0) != path && ++ticks < 250) return;
    answer.stop();
    static_cast<QDialog*>(dialog)->accept();
  });
  answer.start(20);
  QTest::mouseClick(test::find<QPushButton>(w, "frequency.export"), Qt::LeftButton);
  ASSERT_TRUE(test::wait_until([&] { return seen && !answer.isActive(); }));
}

TEST(FrequencyTab, ShowsTheBodePlotOnALogAxisWithTheModesTheCoreComputes) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  QCPGraph* model = model_graph(w);
  ASSERT_EQ(model->dataCount(), FrequencyTab::kPoints);
  QCPAxis* x = model->keyAxis();
  EXPECT_EQ(x->scaleType(), QCPAxis::stLogarithmic);
  EXPECT_FALSE(x->ticker().dynamicCast<QCPAxisTickerLog>().isNull());
  EXPECT_LE(x->range().lower, model->data()->constBegin()->key);
  EXPECT_GE(x->range().upper, (model->data()->constEnd() - 1)->key);
  bool ok = false;
  const QCPRange y = model->getValueRange(ok);
  ASSERT_TRUE(ok);
  EXPECT_TRUE(model->valueAxis()->range().contains(y.lower));
  EXPECT_TRUE(model->valueAxis()->range().contains(y.upper));

  const ModalFrequencies m = core_modes(w.model().scenario());
  ASSERT_GE(m.resonances_hz.size(), 2u);
  EXPECT_NEAR(marker_hz(w, "frequency.marker.load") / m.resonances_hz.front(), 1.0, kGridStep - 1);
  EXPECT_NEAR(marker_hz(w, "frequency.marker.antiresonance") / m.antiresonance_hz, 1.0,
              kGridStep - 1);
  EXPECT_NEAR(marker_hz(w, "frequency.marker.transmission") / m.resonance_hz, 1.0, kGridStep - 1);
  // Figure 7's loop (sampled at sim.dt): its margins are read out (docs/model.md: 4.73 dB).
  EXPECT_TRUE(readout(w).contains(QStringLiteral("gain margin 4.7"))) << readout(w).toStdString();
  EXPECT_TRUE(graph(w, "frequency.loop")->visible());
  EXPECT_EQ(graph(w, "frequency.loop")->dataCount(), FrequencyTab::kPoints);  // Nyquist 500 kHz
}

TEST(FrequencyTab, TheOutputChoiceAndTheSTBoxChangeTheCurvesDrawn) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  const Scenario& s = w.model().scenario();
  const PlantBode b =
      plant_bode(linearise_plant(s, start_point(s)),
                 log_grid(FrequencyTab::kFromHz, FrequencyTab::kToHz, FrequencyTab::kPoints));
  const auto value_at = [&](int i) { return (model_graph(w)->data()->constBegin() + i)->value; };
  EXPECT_DOUBLE_EQ(value_at(500), b.theta.magnitude_db[500]);  // θ by default
  auto* output = test::find<QComboBox>(w, "frequency.output");
  output->setFocus();
  QTest::keyClick(output, Qt::Key_Up);  // θ → θ_pm
  EXPECT_DOUBLE_EQ(value_at(500), b.theta_pm.magnitude_db[500]);
  QTest::keyClick(output, Qt::Key_Down);
  QTest::keyClick(output, Qt::Key_Down);  // θ̇
  EXPECT_DOUBLE_EQ(value_at(500), b.omega.magnitude_db[500]);

  auto* st = test::find<QCheckBox>(w, "frequency.show_st");
  ASSERT_TRUE(st->isEnabled());  // Figure 7 has a loop
  EXPECT_FALSE(graph(w, "frequency.sensitivity")->visible());
  QTest::mouseClick(st, Qt::LeftButton, {}, QPoint(8, st->height() / 2));
  EXPECT_TRUE(graph(w, "frequency.sensitivity")->visible());
  EXPECT_TRUE(graph(w, "frequency.complementary")->visible());
  EXPECT_EQ(graph(w, "frequency.sensitivity")->dataCount(), FrequencyTab::kPoints);
}

TEST(FrequencyTab, CtrlEExportsTheFrequencyTabAsCsvOrImage) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  auto* tabs = test::find<PlotTabs>(w);  // what Ctrl+E calls with the file its dialog asked for
  const QString csv = dir.filePath(QStringLiteral("f.csv"));
  ASSERT_TRUE(tabs->exportTo(csv));
  std::ifstream in(csv.toStdString());
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header.rfind("f_hz,theta_pm_db,", 0), 0u);
  const QString png = dir.filePath(QStringLiteral("f.png"));
  ASSERT_TRUE(tabs->exportTo(png));
  EXPECT_GT(QFileInfo(png).size(), 1000);
}

TEST(FrequencyTab, KTypedIntoItsFieldMovesTheLoadMode) {
  MainWindow w;
  w.model().open_default();
  ASSERT_TRUE(
      test::applied(w.model(), {"friction", [](Scenario& s) { s.friction.enabled = false; }}));
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  const double before = marker_hz(w, "frequency.marker.load");
  ASSERT_NO_FATAL_FAILURE(type_k0(w, QStringLiteral("400")));
  const double wanted = core_modes(w.model().scenario()).resonances_hz.front();
  ASSERT_TRUE(test::wait_until([&] {
    return std::abs(marker_hz(w, "frequency.marker.load") / wanted - 1.0) < kGridStep - 1;
  }));
  // Friction off: the load mode goes with √K (docs/model.md: 11.7 Hz → 23.4 Hz).
  EXPECT_GT(marker_hz(w, "frequency.marker.load") / before, 1.8);
  EXPECT_NEAR(wanted, 23.43, 0.01);
}

TEST(FrequencyTab, ASliderDragIsDrawnOncePerEventLoopPass) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  QTest::qWait(100);
  QSignalSpy replots(test::find<QCustomPlot>(w, "frequency.plot"), &QCustomPlot::afterReplot);
  // Five edits before the event loop runs again, as the value changes of a fast drag arrive.
  for (double k : {120.0, 140.0, 160.0, 180.0, 200.0}) {
    ASSERT_TRUE(test::applied(
        w.model(), {"K0", [k](Scenario& s) { s.stiffness = StiffnessProfile::constant(k); }}));
  }
  QTest::qWait(100);
  EXPECT_EQ(replots.count(), 1);
  const double wanted = core_modes(w.model().scenario()).resonances_hz.front();
  EXPECT_NEAR(marker_hz(w, "frequency.marker.load") / wanted, 1.0, kGridStep - 1);
}

TEST(FrequencyTab, PinKeepsAGhostThatStaysWhenKChanges) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  auto* plot = test::find<QCustomPlot>(w, "frequency.plot");
  EXPECT_EQ(test::find<QCPGraph>(*plot, "frequency.ghost"), nullptr);
  QTest::mouseClick(test::find<QPushButton>(w, "frequency.pin"), Qt::LeftButton);
  auto* ghost = test::find<QCPGraph>(*plot, "frequency.ghost");
  ASSERT_NE(ghost, nullptr);
  ASSERT_EQ(ghost->dataCount(), FrequencyTab::kPoints);
  const double pinned = (ghost->data()->constBegin() + 300)->value;
  EXPECT_EQ(pinned, (model_graph(w)->data()->constBegin() + 300)->value);

  ASSERT_NO_FATAL_FAILURE(type_k0(w, QStringLiteral("400")));
  ASSERT_TRUE(test::wait_until(
      [&] { return (model_graph(w)->data()->constBegin() + 300)->value != pinned; }));
  EXPECT_EQ(test::find<QCPGraph>(*plot, "frequency.ghost"), ghost);
  EXPECT_TRUE(ghost->visible());
  EXPECT_EQ((ghost->data()->constBegin() + 300)->value, pinned);
}

TEST(FrequencyTab, ExportWritesTheBodeColumnsAndAnUnwritablePathSaysSo) {
  QTemporaryDir dir;
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  const QString path = dir.filePath(QStringLiteral("bode.csv"));
  ASSERT_NO_FATAL_FAILURE(export_through_dialog(w, path));
  std::ifstream in(path.toStdString());
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header,
            "f_hz,theta_pm_db,theta_pm_deg,theta_db,theta_deg,omega_db,omega_deg,L_db,L_deg,S_db,"
            "T_db");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, FrequencyTab::kPoints);

  const QString bad = dir.filePath(QStringLiteral("no-such-folder/bode.csv"));
  ASSERT_NO_FATAL_FAILURE(export_through_dialog(w, bad));
  auto* message = test::find<QLabel>(w, "frequency.message");
  EXPECT_TRUE(message->text().contains(QStringLiteral("Could not write")))
      << message->text().toStdString();
  EXPECT_TRUE(message->styleSheet().contains(QStringLiteral("#c0392b")));
  EXPECT_TRUE(test::status_message(w).contains(QStringLiteral("Could not write")));
  EXPECT_FALSE(QFileInfo::exists(bad));
}

TEST(FrequencyTab, OpenLoopHasNoLoopGainAndASlowLoopReadsUnstableInRed) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  // 1 ms: beyond the 530 µs limit of docs/model.md.
  ASSERT_TRUE(test::applied(
      w.model(), {"loop.sample_period", [](Scenario& s) { s.loop.sample_period = 1e-3; }}));
  ASSERT_TRUE(test::wait_until([&] { return readout(w).contains(QStringLiteral("unstable")); }));
  EXPECT_TRUE(readout(w).contains(QStringLiteral("color:#c0392b")));
  QCPGraph* loop = graph(w, "frequency.loop");
  EXPECT_TRUE(loop->visible());
  EXPECT_LT((loop->data()->constEnd() - 1)->key, 500.0);  // below Nyquist only

  ASSERT_TRUE(test::applied(w.model(), {"controller.type", [](Scenario& s) {
                                          s.controller.type = ControllerType::kNone;
                                        }}));
  ASSERT_TRUE(test::wait_until(
      [&] { return readout(w).contains(QStringLiteral("open loop: no loop gain")); }));
  EXPECT_FALSE(loop->visible());
  EXPECT_FALSE(readout(w).contains(QStringLiteral("margin")));
}

TEST(FrequencyTab, AMeasuredFrfIsOverlaidWithItsCoherence) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("log.csv"));
  {
    // White noise through a first-order lag, with noise added to the second half of the band.
    std::ofstream out(path.toStdString());
    out << "t,T_pm,theta\n";
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    double y = 0.0;
    for (int i = 0; i < 8192; ++i) {
      const double u = n(rng);
      y = 0.9 * y + 0.1 * u;
      out << i * 1e-3 << ',' << u << ',' << y + 0.02 * n(rng) << '\n';
    }
  }
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(show_frequency_tab(w));
  auto* tab = test::find<FrequencyTab>(w);
  QSignalSpy shown(tab, &FrequencyTab::measuredShown);
  tab->loadMeasured(path);
  ASSERT_TRUE(shown.wait(10000));
  const int measured = graph(w, "frequency.measured")->dataCount();
  const int faded = graph(w, "frequency.faded")->dataCount();
  const int coherence = graph(w, "frequency.coherence")->dataCount();
  EXPECT_GT(measured, 0);  // the low band, well above the noise
  EXPECT_GT(faded, 0);     // the high band, where the lag has fallen into the noise
  EXPECT_EQ(coherence, measured + faded);
  EXPECT_LT(graph(w, "frequency.faded")->scatterStyle().pen().color().alpha(), 100);
  EXPECT_TRUE(graph(w, "frequency.measured")->visible());

  tab->loadMeasured(dir.filePath(QStringLiteral("missing.csv")));
  ASSERT_TRUE(shown.wait(10000));
  EXPECT_TRUE(test::find<QLabel>(w, "frequency.message")
                  ->text()
                  .startsWith(QStringLiteral("No measured FRF")));
}

}  // namespace
}  // namespace vsa::widgets
