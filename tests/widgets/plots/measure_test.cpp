// Measure (issue 16, items 2 and 3) as a user meets it: M shows two cursors on the Live or Study
// plot, dragged with the mouse and moved with the keys, Δt and 1/Δt read out; the table's
// statistics equal those computed here from the workbench's own CSV export; Copy puts the table
// on the clipboard; the spectrum of a 137 Hz sine in noise peaks at 137 Hz within one bin.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vsa/core/sample.hpp"
#include "vsa/widgets/plots/measure_panel.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/utf8.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

// The number after `name = ` in the read-out (NaN when it is not there).
double read_out(const QString& text, const QString& name) {
  const QRegularExpression re(QRegularExpression::escape(name) +
                              QStringLiteral(" = ([-+0-9.eE]+)"));
  const QRegularExpressionMatch m = re.match(text);
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

int x_pixel(const PlotView& view, double t_s) {
  return static_cast<int>(
      std::lround(view.axisRect(0)->axis(QCPAxis::atBottom)->coordToPixel(t_s)));
}

TEST(Measure, CursorsDraggedByMouseAndMovedByKeysShowDeltaTAndItsInverse) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));
  QTest::keyClick(&w, Qt::Key_Space);  // Run
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 20000));
  // Opening Measure moves no button: the toolbars and the side docks keep their places and sizes.
  ASSERT_TRUE(test::wait_until(
      [&] { return test::find<QAction>(w, "action.run")->text() == QStringLiteral("Run"); }));
  std::map<QWidget*, QRect> before;
  for (QWidget* bar : w.findChildren<QToolBar*>()) before[bar] = bar->geometry();
  for (QWidget* dock : w.findChildren<QDockWidget*>()) {
    if (dock->isVisible()) before[dock] = dock->geometry();
  }
  QTest::keyClick(&w, Qt::Key_M);  // Measure
  auto* live = test::find<PlotView>(w, "plot.live");
  auto* readout = test::find<QLabel>(w, "measure.readout");
  auto* dock = test::find<QDockWidget>(w, "dock.measure");
  ASSERT_TRUE(dock->isVisible());
  ASSERT_TRUE(live->measuring());
  QTest::qWait(50);  // laid out and drawn
  for (const auto& [widget, rect] : before) {
    EXPECT_EQ(widget->geometry(), rect) << widget->objectName().toStdString();
  }
  // The pane lies beside the plot, not over its data.
  EXPECT_FALSE(dock->geometry().intersects(QRect(live->mapTo(&w, QPoint(0, 0)), live->size())));

  // Drag A 120 px to the right.
  QCustomPlot* plot = live->customPlot();
  const int y = live->axisRect(0)->rect().center().y();
  const int from = x_pixel(*live, live->measureCursor(0));
  const QPoint to(from + 120, y);
  QTest::mousePress(plot, Qt::LeftButton, {}, QPoint(from, y));
  QTest::mouseMove(plot, QPoint(from + 60, y));
  QTest::mouseMove(plot, to);
  QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
  const double a_s = live->axisRect(0)->axis(QCPAxis::atBottom)->pixelToCoord(to.x());
  const double b_s = live->measureCursor(1);
  ASSERT_TRUE(test::wait_until([&] {
    return std::abs(read_out(readout->text(), QStringLiteral("A")) - a_s) < 1e-5;
  })) << readout->text().toStdString();
  EXPECT_NEAR(read_out(readout->text(), QStringLiteral("Δt")), std::abs(b_s - a_s), 1e-6);
  EXPECT_NEAR(read_out(readout->text(), QStringLiteral("1/Δt")), 1.0 / std::abs(b_s - a_s),
              1e-5 / std::abs(b_s - a_s));

  // ] selects B, then Shift+← five times moves it 50 pixel columns to the left.
  const QCPAxis* t_axis = live->axisRect(0)->axis(QCPAxis::atBottom);
  const double pixel_s = t_axis->range().size() / live->axisRect(0)->width();
  QTest::keyClick(live, Qt::Key_BracketRight);
  for (int i = 0; i < 5; ++i) QTest::keyClick(live, Qt::Key_Left, Qt::ShiftModifier);
  const double b2_s = b_s - 50.0 * pixel_s;
  ASSERT_TRUE(test::wait_until([&] {
    return std::abs(read_out(readout->text(), QStringLiteral("B")) - b2_s) < 1e-5;
  })) << readout->text().toStdString();
  EXPECT_NEAR(read_out(readout->text(), QStringLiteral("Δt")), std::abs(b2_s - a_s), 1e-6);
  EXPECT_NEAR(read_out(readout->text(), QStringLiteral("1/Δt")), 1.0 / std::abs(b2_s - a_s),
              1e-5 / std::abs(b2_s - a_s));
  // The drag moved the cursor, not the view.
  EXPECT_TRUE(live->autoscale());
}

struct Stats {
  double dy = 0.0, min = 0.0, max = 0.0, mean = 0.0, rms = 0.0, pp = 0.0;
  std::size_t n = 0;
};

// From the CSV's rows of one variant with t0 ≤ t ≤ t1, computed here.
Stats csv_stats(const std::string& path, const std::string& variant, const std::string& column,
                double t0, double t1) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) header.push_back(cell);
  }
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t it = index("t"), iy = index(column);
  const std::size_t iv = variant.empty() ? 0 : index("variant");
  std::vector<double> ys;
  while (std::getline(in, line)) {
    // The label is quoted; one with a comma ("SMC, eta1 = …") splits into other cells and is
    // not the one asked for, which has none.
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!variant.empty() && cells.at(iv) != "\"" + variant + "\"") continue;
    const double t = std::stod(cells.at(it));
    if (t >= t0 && t <= t1) ys.push_back(std::stod(cells.at(iy)));
  }
  Stats s;
  s.n = ys.size();
  if (ys.empty()) return s;
  s.min = *std::min_element(ys.begin(), ys.end());
  s.max = *std::max_element(ys.begin(), ys.end());
  double sum = 0.0, squares = 0.0;
  for (double v : ys) {
    sum += v;
    squares += v * v;
  }
  s.mean = sum / static_cast<double>(ys.size());
  s.rms = std::sqrt(squares / static_cast<double>(ys.size()));
  s.pp = s.max - s.min;
  s.dy = ys.back() - ys.front();
  return s;
}

// The copied text's row whose trace cell starts with `name`, as numbers.
std::vector<double> copied_row(const QString& text, const QString& name) {
  for (const QString& line : text.split(QLatin1Char('\n'))) {
    const QStringList cells = line.split(QLatin1Char('\t'));
    if (!cells.front().startsWith(name + QStringLiteral(" ["))) continue;
    std::vector<double> values;
    for (qsizetype i = 1; i < cells.size(); ++i) values.push_back(cells[i].toDouble());
    return values;
  }
  return {};
}

// On the shown tab (Measure open): A placed by a click, B moved by keys; then the statistics of
// `columns` that Copy puts on the clipboard against those computed here from the tab's CSV export.
void expect_table_equals_csv(MainWindow& w, PlotView& view, const std::string& variant,
                             const std::vector<const char*>& columns) {
  ASSERT_TRUE(view.measuring());
  QTest::qWait(50);  // laid out and drawn
  const int y = view.axisRect(0)->rect().center().y();
  QTest::mouseClick(view.customPlot(), Qt::LeftButton, {},
                    QPoint(x_pixel(view, 0.07), y));  // A is selected at first
  QTest::keyClick(&view, Qt::Key_BracketRight);
  for (int i = 0; i < 3; ++i) QTest::keyClick(&view, Qt::Key_Right, Qt::ShiftModifier);
  const double a = view.measureCursor(0), b = view.measureCursor(1);
  ASSERT_GT(a, 0.05);
  ASSERT_LT(a, 0.1);
  ASSERT_GT(b, a + 0.05);

  QTemporaryDir dir;
  const std::string csv = dir.filePath(QStringLiteral("data.csv")).toStdString();
  ASSERT_TRUE(test::find<PlotTabs>(w)->exportTo(QString::fromStdString(csv))) << test::status(w);

  auto* table = test::find<QTableWidget>(w, "measure.table");
  QApplication::clipboard()->clear();
  QTest::mouseClick(test::find<QPushButton>(w, "measure.copy"), Qt::LeftButton);
  const QString copied = QApplication::clipboard()->text();
  ASSERT_TRUE(copied.startsWith(QStringLiteral("Trace\t"))) << copied.toStdString();
  const QStringList lines = copied.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  EXPECT_EQ(lines.size(), table->rowCount() + 1);  // the header and a line per row

  for (const char* column : columns) {
    SCOPED_TRACE(column);
    const QString symbol = utf8(find_sample_column(column)->symbol);
    const QString name = variant.empty()
                             ? symbol
                             : QStringLiteral("%1 %2").arg(symbol, QString::fromStdString(variant));
    const Stats want = csv_stats(csv, variant, column, std::min(a, b), std::max(a, b));
    ASSERT_GT(want.n, 10u);
    const std::vector<double> got = copied_row(copied, name);
    ASSERT_EQ(got.size(), 7u) << copied.toStdString();
    // The CSV has 10 significant digits, the copied text too: the sums agree to about that.
    const double tol = 1e-8 * std::max({std::abs(want.min), std::abs(want.max), 1e-12});
    EXPECT_NEAR(got[0], want.dy, 2 * tol);
    EXPECT_NEAR(got[1], want.min, tol);
    EXPECT_NEAR(got[2], want.max, tol);
    EXPECT_NEAR(got[3], want.mean, tol);
    EXPECT_NEAR(got[4], want.rms, tol);
    EXPECT_NEAR(got[5], want.pp, 2 * tol);
    EXPECT_EQ(got[6], static_cast<double>(want.n));
    // What the table shows is the same, to its 6 digits.
    const auto rows = table->findItems(name + QStringLiteral(" ["), Qt::MatchStartsWith);
    ASSERT_EQ(rows.size(), 1);
    const double shown_mean = table->item(rows.front()->row(), 4)->text().toDouble();
    EXPECT_NEAR(shown_mean, want.mean, 5e-6 * std::abs(want.mean) + tol);
  }

  // Ctrl+C in the table copies the same text.
  QApplication::clipboard()->clear();
  table->setFocus();
  QTest::keyClick(table, Qt::Key_C, Qt::ControlModifier);
  EXPECT_EQ(QApplication::clipboard()->text(), copied);
}

TEST(Measure, TableStatisticsEqualThoseOfTheCsvExportAndCopyPutsThemOnTheClipboard) {
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));
  const auto& runs = w.model().document().results();
  ASSERT_TRUE(test::wait_until(
      [&] {
        return runs.size() == w.model().document().study().variants.size() &&
               std::all_of(runs.begin(), runs.end(),
                           [](const auto& r) { return r.samples.size() > 100; });
      },
      30000));
  QTest::keyClick(&w, Qt::Key_Space);  // Run
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 20000));
  QTest::keyClick(&w, Qt::Key_M);  // Measure
  {
    SCOPED_TRACE("Live: the run's points");
    auto* live = test::find<PlotView>(w, "plot.live");
    ASSERT_NO_FATAL_FAILURE(expect_table_equals_csv(w, *live, "", {"e1", "T_pm"}));
  }
  {
    // Fig. 7's study plots θ, θd and e1 of each variant; its runs are TraceStores, read back.
    SCOPED_TRACE("Study: the stored runs");
    ASSERT_GT(runs.size(), 1u);  // the CSV's variant column is read
    auto* study = test::find<PlotView>(w, "plot.study");
    test::find<PlotTabs>(w)->setCurrentWidget(study);
    ASSERT_NO_FATAL_FAILURE(
        expect_table_equals_csv(w, *study, runs.front().label, {"e1", "theta"}));
  }
}

TEST(Measure, TheSpectrumOfA137HzSineInNoisePeaksAt137HzWithinOneBin) {
  // 4 s at 2 kHz of T_pm = 0.8 sin(2π·137 t) + 0.2 sin(2π·3 t) + noise of σ = 0.5.
  constexpr double kFs = 2000.0, kF = 137.0;
  std::mt19937 random(16);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<Sample> samples(8000);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t = static_cast<double>(i) / kFs;
    samples[i].t = t;
    samples[i].T_pm =
        0.8 * std::sin(2 * M_PI * kF * t) + 0.2 * std::sin(2 * M_PI * 3.0 * t) + noise(random);
    samples[i].theta = std::sin(2 * M_PI * t);
  }
  PlotView view;
  view.resize(900, 500);
  view.setPanels({PlotSpec{"Angles", {"theta"}, "t"}, PlotSpec{"Torques", {"T_pm"}, "t"}});
  view.addSeries(QString(), SeriesRole::kRun);
  view.setSeriesData(0, samples);
  view.setTimeRange(0.0, samples.back().t);
  MeasurePanel panel;
  panel.resize(900, 300);
  view.show();
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setMeasuring(true);
  panel.setView(&view);
  // The whole run between the cursors: A to the start, B to the end, by keys.
  QTest::keyClick(&view, Qt::Key_BracketLeft);
  for (int i = 0; i < 40; ++i) QTest::keyClick(&view, Qt::Key_Left, Qt::ShiftModifier);
  QTest::keyClick(&view, Qt::Key_BracketRight);
  for (int i = 0; i < 40; ++i) QTest::keyClick(&view, Qt::Key_Right, Qt::ShiftModifier);
  // The torque's spectrum first; Welch with 4 segments, Hann.
  auto* trace = panel.findChild<QComboBox*>(QStringLiteral("spectrum.trace"));
  ASSERT_TRUE(test::wait_until([&] { return trace->count() == 2; }));
  ASSERT_TRUE(trace->currentText().startsWith(utf8(find_sample_column("T_pm")->symbol)));
  auto* segments = panel.findChild<QSpinBox*>(QStringLiteral("spectrum.segments"));
  segments->setFocus();
  for (int i = 0; i < 3; ++i) QTest::keyClick(segments, Qt::Key_Up);
  ASSERT_EQ(segments->value(), 4);
  auto* peak = panel.findChild<QLabel*>(QStringLiteral("spectrum.peak"));
  ASSERT_TRUE(test::wait_until([&] { return peak->text().contains(QStringLiteral("4 ×")); }))
      << peak->text().toStdString();

  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral("Peak: ([0-9.]+) Hz.*bin ([0-9.]+) Hz, 4 × ([0-9]+)"))
          .match(peak->text());
  ASSERT_TRUE(m.hasMatch()) << peak->text().toStdString();
  const double f_peak = m.captured(1).toDouble();
  const double n_segment = m.captured(3).toDouble();
  const double bin_hz = kFs / n_segment;
  EXPECT_NEAR(m.captured(2).toDouble(), bin_hz, 0.01 * bin_hz);
  EXPECT_NEAR(f_peak, kF, bin_hz) << peak->text().toStdString();
  // The mark sits on the curve's largest value, on a logarithmic frequency axis.
  QCustomPlot* plot = panel.spectrumPlot();
  EXPECT_EQ(plot->xAxis->scaleType(), QCPAxis::stLogarithmic);
  ASSERT_EQ(plot->graph(1)->dataCount(), 1);
  EXPECT_NEAR(plot->graph(1)->data()->begin()->key, f_peak, 0.006);  // shown to 2 decimals
  double largest = 0.0;
  for (const QCPGraphData& d : *plot->graph(0)->data()) largest = std::max(largest, d.value);
  EXPECT_DOUBLE_EQ(plot->graph(1)->data()->begin()->value, largest);
}

}  // namespace
}  // namespace vsa::widgets
