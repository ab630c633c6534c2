// The Sweep tab (issue 13) as a user meets it in the window: two keys chosen and their ranges
// typed, Run with progress and Cancel, the heat map's cells equal to the CLI engine's metrics,
// refused ranges and refused points, hovering and clicking a cell, Export; the Monte Carlo mode's
// samples equal to the engine's for the seed, one disc each, clicked and cancelled; the legend off
// the data and the readout rounded.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTabBar>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <string>

#include "test_support.hpp"
#include "vsa/core/sweep.hpp"
#include "vsa/widgets/sweep/sample_scatter.hpp"
#include "vsa/widgets/sweep/sweep_tab.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

// Figure 7's DOB-SMC (the window's default study), short and coarse: a point takes a few ms.
void make_fast(MainWindow& w) {
  ASSERT_TRUE(test::applied(w.model(), {"fast",
                                        [](Scenario& s) {
                                          s.sim.dt = 2e-5;
                                          s.sim.duration = 0.05;
                                          s.sim.output_dt = 1e-3;
                                        },
                                        true}));
}

SweepTab* show_sweep_tab(MainWindow& w) {
  w.resize(1400, 900);
  w.show();
  QApplication::setActiveWindow(&w);
  EXPECT_TRUE(QTest::qWaitForWindowActive(&w));
  auto* tabs = test::find<PlotTabs>(w);
  auto* tab = test::find<SweepTab>(w);
  const int index = tabs->indexOf(tab);
  QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(index).center());
  EXPECT_EQ(tabs->currentIndex(), index);
  return tab;
}

// Types `text` into a field as a user does (the old text selected first).
void type(const MainWindow& w, const char* name, const QString& text) {
  auto* e = test::find<QLineEdit>(w, name);
  ASSERT_NE(e, nullptr) << name;
  e->setFocus();
  e->selectAll();
  QTest::keyClicks(e, text);
}

// Chooses a key with the keyboard, as a user without a mouse does: Home, then Down to it.
void choose_key(const MainWindow& w, const char* name, const char* path) {
  auto* box = test::find<QComboBox>(w, name);
  ASSERT_NE(box, nullptr) << name;
  const int index = box->findData(QLatin1String(path));
  ASSERT_GE(index, 0) << path;
  box->setFocus();
  QTest::keyClick(box, Qt::Key_Home);
  for (int k = 0; k < index; ++k) QTest::keyClick(box, Qt::Key_Down);
  ASSERT_EQ(box->currentData().toString(), QLatin1String(path));
}

void set_axis(const MainWindow& w, const char* axis, const char* path, const char* from,
              const char* to, const char* n) {
  const std::string a = axis;
  choose_key(w, (a + ".key").c_str(), path);
  type(w, (a + ".from").c_str(), QLatin1String(from));
  type(w, (a + ".to").c_str(), QLatin1String(to));
  type(w, (a + ".n").c_str(), QLatin1String(n));
}

QPushButton* button(const MainWindow& w, const char* name) {
  return test::find<QPushButton>(w, name);
}

// Clicks Run and waits (on the Run button coming back) until the sweep has finished.
bool run_to_the_end(const MainWindow& w) {
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  return test::wait_until([&] { return button(w, "sweep.run")->isEnabled(); }, 30000);
}

QString message(const MainWindow& w) {
  return test::find<QLabel>(w, "sweep.message")->text();
}

// The pixel of the centre of the cell of grid values (x, y).
QPoint cell_pixel(const SweepTab& tab, double x, double y) {
  return {static_cast<int>(std::lround(tab.plot()->xAxis->coordToPixel(x))),
          static_cast<int>(std::lround(tab.plot()->yAxis->coordToPixel(y)))};
}

// Monte Carlo mode with KEY=DIST:A:B on the x axis and, when `y_path` is given, on the y axis.
void set_monte_carlo(const MainWindow& w, const char* x_path, const char* x_dist, const char* xa,
                     const char* xb, const char* y_path, const char* y_dist, const char* ya,
                     const char* yb, const char* samples, const char* seed) {
  choose_key(w, "sweep.mode", "mc");
  const auto axis = [&](const std::string& a, const char* path, const char* dist, const char* va,
                        const char* vb) {
    choose_key(w, (a + ".key").c_str(), path);
    choose_key(w, (a + ".distribution").c_str(), dist);
    type(w, (a + ".a").c_str(), QLatin1String(va));
    type(w, (a + ".b").c_str(), QLatin1String(vb));
  };
  axis("sweep.x", x_path, x_dist, xa, xb);
  if (y_path != nullptr) axis("sweep.y", y_path, y_dist, ya, yb);
  type(w, "sweep.samples", QLatin1String(samples));
  type(w, "sweep.seed", QLatin1String(seed));
}

std::size_t metric_index(const sweep::Sweep& sw, const char* name) {
  return static_cast<std::size_t>(std::ranges::find(sw.metrics, std::string(name)) -
                                  sw.metrics.begin());
}

TEST(SweepTab, AGridSweepDrawsTheEnginesMetricInEveryCell) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp2", "30", "70", "3");
  set_axis(w, "sweep.y", "controller.model_J_ratio", "0.5", "2", "3");
  test::find<QComboBox>(w, "sweep.metric")->setCurrentText(QStringLiteral("rms_e1"));
  ASSERT_TRUE(run_to_the_end(w));
  ASSERT_NE(tab->job(), nullptr);
  const sweep::Sweep& sw = tab->job()->sweep();
  EXPECT_EQ(sw.base.sim.duration, 0.05);  // the live scenario is the base
  EXPECT_EQ(test::find<QProgressBar>(w, "sweep.progress")->value(), 9);
  QCPColorMapData* data = tab->map()->data();
  ASSERT_EQ(data->keySize(), 3);
  ASSERT_EQ(data->valueSize(), 3);
  const std::size_t metric = static_cast<std::size_t>(
      std::ranges::find(sw.metrics, std::string("rms_e1")) - sw.metrics.begin());
  ASSERT_LT(metric, sw.metrics.size());
  for (std::size_t i = 0; i < 9; ++i) {
    const sweep::PointResult cli = sweep::run_point(sw, i);
    ASSERT_EQ(cli.status, "ok") << i;
    EXPECT_EQ(data->cell(static_cast<int>(i / 3), static_cast<int>(i % 3)),
              std::stod(cli.metrics[metric]))
        << "point " << i;
  }
  EXPECT_TRUE(tab->plot()->xAxis->label().contains(QStringLiteral("controller.kp2")));
  EXPECT_TRUE(tab->plot()->xAxis->label().contains(QStringLiteral("[N·m·s/rad]")));
  EXPECT_TRUE(tab->plot()->yAxis->label().contains(QStringLiteral("controller.model_J_ratio")));
  EXPECT_TRUE(message(w).startsWith(QStringLiteral("Sweep done: 9 points")))
      << message(w).toStdString();

  // Another metric redraws the same sweep.
  test::find<QComboBox>(w, "sweep.metric")->setCurrentText(QStringLiteral("max_abs_e1"));
  const std::size_t max_e1 = static_cast<std::size_t>(
      std::ranges::find(sw.metrics, std::string("max_abs_e1")) - sw.metrics.begin());
  EXPECT_EQ(data->cell(2, 1), std::stod(sweep::run_point(sw, 7).metrics[max_e1]));

  // Hovering a cell reads it out.
  QTest::mouseMove(tab->plot(), cell_pixel(*tab, 70.0, 1.25));
  ASSERT_TRUE(test::wait_until([&] {
    return test::find<QLabel>(w, "sweep.readout")->text().contains(QStringLiteral("point 7"));
  }));
  const QString readout = test::find<QLabel>(w, "sweep.readout")->text();
  EXPECT_TRUE(readout.contains(QStringLiteral("controller.kp2 = 70"))) << readout.toStdString();
  EXPECT_TRUE(readout.contains(QStringLiteral("status: ok")));

  // Export writes the CLI's CSV; a path that cannot be written is reported.
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("sweep.csv"));
  ASSERT_TRUE(tab->exportCsv(path));
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  EXPECT_EQ(file.readAll().toStdString(), tab->job()->csv_text());
  EXPECT_FALSE(tab->exportCsv(dir.filePath(QStringLiteral("missing/sweep.csv"))));
  EXPECT_TRUE(message(w).startsWith(QStringLiteral("Could not write"))) << message(w).toStdString();
}

TEST(SweepTab, ClickingACellRunsItsValuesInTheLiveTab) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp1", "1000", "2000", "3");
  set_axis(w, "sweep.y", "controller.model_J_ratio", "0.5", "2", "3");
  ASSERT_TRUE(run_to_the_end(w));
  QTest::mouseClick(tab->plot(), Qt::LeftButton, {}, cell_pixel(*tab, 1500.0, 2.0));
  EXPECT_EQ(w.model().scenario().controller.kp1, 1500.0);
  EXPECT_EQ(w.model().scenario().model_J_ratio, 2.0);
  EXPECT_EQ(w.tabs()->currentIndex(), 0);  // Live
  EXPECT_EQ(w.tabs()->tabText(0), QStringLiteral("Live"));
}

TEST(SweepTab, AnInvalidRangeIsRefusedWithAVisibleMessage) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp1", "1000", "lots", "3");
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  EXPECT_EQ(tab->job(), nullptr);
  EXPECT_TRUE(test::find<QLabel>(w, "sweep.message")->isVisible());
  EXPECT_TRUE(message(w).startsWith(QStringLiteral("Sweep not started")));
  // Which field and what is wrong with it: "x axis: --grid: TO 'lots' is not a number".
  EXPECT_TRUE(message(w).contains(QStringLiteral("x axis"))) << message(w).toStdString();
  EXPECT_TRUE(message(w).contains(QStringLiteral("'lots'"))) << message(w).toStdString();
  EXPECT_TRUE(button(w, "sweep.run")->isEnabled());
  type(w, "sweep.x.from", QStringLiteral("2000"));
  type(w, "sweep.x.to", QStringLiteral("2000"));
  type(w, "sweep.x.n", QStringLiteral("1"));  // one value (the CLI takes it) draws no map
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  EXPECT_EQ(tab->job(), nullptr);
  EXPECT_TRUE(message(w).contains(QStringLiteral("N must be at least 2")))
      << message(w).toStdString();
}

TEST(SweepTab, CancelStopsTheSweepAndKeepsWhatRan) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp1", "1000", "2000", "60");
  set_axis(w, "sweep.y", "controller.eta1", "0.05", "0.3", "50");
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  auto* progress = test::find<QProgressBar>(w, "sweep.progress");
  ASSERT_TRUE(test::wait_until([&] { return progress->value() > 0; }, 30000));
  QTest::mouseClick(button(w, "sweep.cancel"), Qt::LeftButton);
  ASSERT_TRUE(test::wait_until([&] { return button(w, "sweep.run")->isEnabled(); }, 30000));
  EXPECT_LT(progress->value(), 3000);
  EXPECT_EQ(static_cast<std::size_t>(progress->value()), tab->job()->progress().done);
  EXPECT_TRUE(message(w).startsWith(QStringLiteral("Sweep cancelled"))) << message(w).toStdString();
  EXPECT_FALSE(button(w, "sweep.cancel")->isEnabled());
}

TEST(SweepTab, ARefusedPointIsAGreyCellWithACross) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp1", "1000", "2000", "3");
  set_axis(w, "sweep.y", "controller.eta1", "-0.1", "0.1", "3");  // η1 < 0 is refused
  ASSERT_TRUE(run_to_the_end(w));
  EXPECT_TRUE(
      test::find<QLabel>(w, "sweep.counts")->text().startsWith(QStringLiteral("3 refused")));
  QCPColorMapData* data = tab->map()->data();
  for (int kx = 0; kx < 3; ++kx) {
    EXPECT_TRUE(std::isnan(data->cell(kx, 0))) << kx;  // no colour of the scale
    EXPECT_FALSE(std::isnan(data->cell(kx, 1))) << kx;
  }
  // The scale spans the metric's values, the refused cells aside.
  const QCPRange scale = tab->map()->dataRange();
  EXPECT_EQ(scale.lower, std::min({data->cell(0, 1), data->cell(1, 1), data->cell(2, 1),
                                   data->cell(0, 2), data->cell(1, 2), data->cell(2, 2)}));
  auto* crosses = test::find<QCPGraph>(*tab->plot(), "sweep.invalid");
  ASSERT_EQ(crosses->dataCount(), 3);
  EXPECT_EQ(crosses->data()->at(1)->key, 1500.0);
  EXPECT_EQ(crosses->data()->at(1)->value, -0.1);
  EXPECT_EQ(crosses->scatterStyle().shape(), QCPScatterStyle::ssCross);
  // What the user sees: the refused cell is grey beside its cross, the others are not.
  const QImage image = tab->plot()->grab().toImage();
  const QPoint refused = cell_pixel(*tab, 1500.0, -0.1);
  const QPoint ok = cell_pixel(*tab, 1500.0, 0.0);
  const int off = (cell_pixel(*tab, 2000.0, 0.0).x() - ok.x()) / 3;  // a third of a cell
  EXPECT_EQ(image.pixelColor(refused + QPoint(off, 0)), QColor(190, 190, 190));
  EXPECT_NE(image.pixelColor(ok + QPoint(off, 0)), QColor(190, 190, 190));
  QTest::mouseMove(tab->plot(), refused);
  ASSERT_TRUE(test::wait_until([&] {
    return test::find<QLabel>(w, "sweep.readout")
        ->text()
        .contains(QStringLiteral("status: invalid"));
  }));
}

TEST(SweepTab, MonteCarloDrawsTheEnginesSamplesForTheSeedOneDiscEach) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_monte_carlo(w, "controller.kp2", "normal", "50", "5", "controller.model_J_ratio", "uniform",
                  "0.5", "2", "12", "7");
  test::find<QComboBox>(w, "sweep.metric")->setCurrentText(QStringLiteral("rms_e1"));
  ASSERT_TRUE(run_to_the_end(w));
  EXPECT_EQ(test::find<QProgressBar>(w, "sweep.progress")->value(), 12);
  // The CLI's `--random … --samples 12 --seed 7`, drawn here apart from the tab.
  const sweep::SweepSpec cli =
      sweep::make_spec({}, {"controller.kp2=normal:50:5", "controller.model_J_ratio=uniform:0.5:2"},
                       12, 7, sweep::kDefaultMaxPoints);
  const sweep::Sweep& sw = tab->job()->sweep();
  const std::size_t metric = metric_index(sw, "rms_e1");
  ASSERT_LT(metric, sw.metrics.size());
  std::vector<SampleScatter::Sample> samples = tab->scatter()->samples();
  ASSERT_EQ(samples.size(), 12u);  // one disc per sample
  std::ranges::sort(samples, {}, &SampleScatter::Sample::point);
  double sum = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(samples[i].point, i);
    EXPECT_EQ(samples[i].x, cli.values(i)[0]) << i;
    EXPECT_EQ(samples[i].y, cli.values(i)[1]) << i;
    const sweep::PointResult r = sweep::run_point(sw, i);
    ASSERT_EQ(r.status, "ok") << i;
    EXPECT_EQ(samples[i].metric, std::stod(r.metrics[metric])) << i;  // its colour's value
    sum += samples[i].metric;
  }
  EXPECT_FALSE(tab->map()->visible());
  EXPECT_TRUE(tab->plot()->xAxis->label().contains(QStringLiteral("controller.kp2")));
  // The summary line: all ran, none refused or diverged, the metric's mean as a user reads it.
  const QString summary = test::find<QLabel>(w, "sweep.summary")->text();
  EXPECT_TRUE(summary.startsWith(QStringLiteral("12 of 12 points: 0 % refused, 0 % diverged")))
      << summary.toStdString();
  EXPECT_TRUE(
      summary.contains(QStringLiteral("mean %1 rad").arg(QString::number(sum / 12, 'g', 4))))
      << summary.toStdString();
}

TEST(SweepTab, ClickingASampleRunsItsValuesInTheLiveTab) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_monte_carlo(w, "controller.kp1", "uniform", "1000", "2000", "controller.model_J_ratio",
                  "normal", "1", "0.2", "8", "3");
  ASSERT_TRUE(run_to_the_end(w));
  const std::vector<SampleScatter::Sample>& samples = tab->scatter()->samples();
  ASSERT_EQ(samples.size(), 8u);
  const auto pixel = [&](const SampleScatter::Sample& s) { return cell_pixel(*tab, s.x, s.y); };
  // A sample no other disc touches, so that the click can only mean it.
  const auto alone = std::ranges::find_if(samples, [&](const SampleScatter::Sample& s) {
    return std::ranges::none_of(samples, [&](const SampleScatter::Sample& o) {
      const QPoint d = pixel(o) - pixel(s);
      return &o != &s && std::hypot(d.x(), d.y()) < 2 * SampleScatter::kDiameterPx;
    });
  });
  ASSERT_NE(alone, samples.end());
  const std::vector<double> values = tab->job()->sweep().spec.values(alone->point);
  QTest::mouseClick(tab->plot(), Qt::LeftButton, {}, pixel(*alone));
  EXPECT_EQ(w.model().scenario().controller.kp1, values[0]);
  EXPECT_EQ(w.model().scenario().model_J_ratio, values[1]);
  EXPECT_EQ(w.tabs()->currentIndex(), 0);  // Live
}

TEST(SweepTab, CancelStopsAMonteCarloRun) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_monte_carlo(w, "controller.kp1", "normal", "1500", "100", nullptr, nullptr, nullptr, nullptr,
                  "3000", "1");
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  auto* progress = test::find<QProgressBar>(w, "sweep.progress");
  ASSERT_TRUE(test::wait_until([&] { return progress->value() > 0; }, 30000));
  QTest::mouseClick(button(w, "sweep.cancel"), Qt::LeftButton);
  ASSERT_TRUE(test::wait_until([&] { return button(w, "sweep.run")->isEnabled(); }, 30000));
  EXPECT_LT(progress->value(), 3000);
  EXPECT_EQ(tab->scatter()->samples().size(), static_cast<std::size_t>(progress->value()));
  EXPECT_TRUE(message(w).startsWith(QStringLiteral("Sweep cancelled"))) << message(w).toStdString();
}

TEST(SweepTab, MonteCarloAxesHoldEverySampleFromTheFirstDiscAndStayPut) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_monte_carlo(w, "controller.kp2", "normal", "50", "5", "controller.model_J_ratio", "uniform",
                  "0.5", "2", "300", "11");
  QTest::mouseClick(button(w, "sweep.run"), Qt::LeftButton);
  auto* progress = test::find<QProgressBar>(w, "sweep.progress");
  ASSERT_TRUE(test::wait_until([&] { return !tab->scatter()->samples().empty(); }, 30000));
  const QCPRange x_first = tab->plot()->xAxis->range(), y_first = tab->plot()->yAxis->range();
  const int done_first = progress->value();
  ASSERT_TRUE(test::wait_until([&] { return button(w, "sweep.run")->isEnabled(); }, 60000));
  ASSERT_EQ(progress->value(), 300);
  EXPECT_LT(done_first, 300) << "the run ended before the first look: no mid-run axes seen";
  // The axes at the first disc are the axes at the end: nothing moved under the user's pointer.
  EXPECT_EQ(tab->plot()->xAxis->range().lower, x_first.lower);
  EXPECT_EQ(tab->plot()->xAxis->range().upper, x_first.upper);
  EXPECT_EQ(tab->plot()->yAxis->range().lower, y_first.lower);
  EXPECT_EQ(tab->plot()->yAxis->range().upper, y_first.upper);
  // And they hold every sample the CLI draws for that seed, inside the axis rect.
  const sweep::SweepSpec cli =
      sweep::make_spec({}, {"controller.kp2=normal:50:5", "controller.model_J_ratio=uniform:0.5:2"},
                       300, 11, sweep::kDefaultMaxPoints);
  for (std::size_t i = 0; i < 300; ++i) {
    const std::vector<double> v = cli.values(i);
    EXPECT_GT(v[0], x_first.lower) << i;
    EXPECT_LT(v[0], x_first.upper) << i;
    EXPECT_GT(v[1], y_first.lower) << i;
    EXPECT_LT(v[1], y_first.upper) << i;
  }
}

TEST(SweepTab, TheLegendAndTheColourScaleStayOffTheData) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  set_axis(w, "sweep.x", "controller.kp1", "1000", "2000", "3");
  set_axis(w, "sweep.y", "controller.eta1", "-0.1", "0.1", "3");  // refused: a legend entry shows
  ASSERT_TRUE(run_to_the_end(w));
  QCustomPlot* plot = tab->plot();
  const QRect data = plot->axisRect()->rect();
  ASSERT_TRUE(plot->legend->visible());
  ASSERT_GT(plot->legend->itemCount(), 0);
  EXPECT_FALSE(plot->legend->outerRect().intersects(data));
  QCPColorScale* scale = nullptr;
  for (QCPLayoutElement* e : plot->plotLayout()->elements(true)) {
    if (auto* s = qobject_cast<QCPColorScale*>(e)) scale = s;
  }
  ASSERT_NE(scale, nullptr);
  EXPECT_FALSE(scale->outerRect().intersects(data));
}

TEST(SweepTab, TheReadoutIsRoundedToFourDigitsWithUnits) {
  MainWindow w;
  make_fast(w);
  SweepTab* tab = show_sweep_tab(w);
  choose_key(w, "sweep.y.key", "");
  set_axis(w, "sweep.x", "controller.kp2", "30", "70", "4");  // 30, 43.33…, 56.66…, 70
  test::find<QComboBox>(w, "sweep.metric")->setCurrentText(QStringLiteral("rms_e1"));
  ASSERT_TRUE(run_to_the_end(w));
  const sweep::Sweep& sw = tab->job()->sweep();
  const double x = sw.spec.values(1)[0];
  QTest::mouseMove(tab->plot(), cell_pixel(*tab, x, 0.0));
  auto* readout = test::find<QLabel>(w, "sweep.readout");
  ASSERT_TRUE(
      test::wait_until([&] { return readout->text().contains(QStringLiteral("point 1")); }));
  const QString text = readout->text();
  EXPECT_TRUE(text.contains(QStringLiteral("controller.kp2 = 43.33 N·m·s/rad")))
      << text.toStdString();
  const std::string rms = sweep::run_point(sw, 1).metrics[metric_index(sw, "rms_e1")];
  ASSERT_GT(rms.size(), 6u);  // more digits than a user reads
  EXPECT_TRUE(
      text.contains(QStringLiteral("rms_e1 = %1 rad").arg(QString::number(std::stod(rms), 'g', 4))))
      << text.toStdString();
  EXPECT_FALSE(text.contains(QString::fromStdString(rms))) << text.toStdString();
}

}  // namespace
}  // namespace vsa::widgets
