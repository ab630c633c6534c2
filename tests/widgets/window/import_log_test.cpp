// Imported logs beside the runs (issue 16), as a user does it: the Logs dock's "Import log…" and
// its file dialog (the log comes aligned: its arm at t = 0), then an offset typed or Align. The
// log's traces are drawn on the Study tab at the log's time + offset (after Align its arm at t = 0,
// where the runs start), and the Measure statistics of a log trace between the cursors are those of
// the file's rows between them.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QClipboard>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vsa/hardware/log.hpp"
#include "vsa/widgets/plots/plot_view.hpp"
#include "vsa/widgets/window/main_window.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {
namespace {

constexpr int kRows = 401;            // rig_time 20.000–20.400 s, every millisecond
constexpr double kArm_s = 20.1;       // armed from this row on
double theta_at(double rig_time_s) {  // the log's load angle, rad
  return 0.01 * (rig_time_s - 20.0);
}
double rig_time(int row) {
  return 20.0 + 1e-3 * row;
}

// A bench log as the bench writes it (a subset of its columns): host clock, rig clock, the time
// since arming (0 disarmed), θ, the commanded and applied torque, the armed flag.
void write_bench_log(const std::string& path) {
  std::ofstream out(path);
  out << "host_time,rig_time,t,theta,T_cmd,T_meas,armed\n";
  out.precision(17);
  for (int i = 0; i < kRows; ++i) {
    const double rt = rig_time(i);
    const bool armed = rt >= kArm_s - 1e-9;
    out << 1e-3 * i << ',' << rt << ',' << (armed ? rt - kArm_s : 0.0) << ',' << theta_at(rt) << ','
        << (armed ? 1.0 : 0.0) << ',' << (armed ? 0.5 : 0.0) << ',' << (armed ? 1 : 0) << '\n';
  }
}

// The log's θ graph in the Study plot (its first panel plots θ and θd; the log is the last series).
QCPGraph* log_theta(PlotView& study) {
  study.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
  return static_cast<QCPGraph*>(study.plottable(study.seriesCount() - 1, 0, 0));
}

// The drawn value of `graph` at `t_s` (a drawn point's key within 1 µs), or NaN.
double drawn_at(const QCPGraph& graph, double t_s) {
  for (auto it = graph.data()->constBegin(); it != graph.data()->constEnd(); ++it) {
    if (std::abs(it->key - t_s) < 1e-6) return it->value;
  }
  return std::nan("");
}

// The Logs dock brought forward, "Import log…" clicked and `path` typed into its file dialog.
void import_by_dock(MainWindow& w, const QString& path) {
  auto* dock = test::find<QDockWidget>(w, "dock.logs");
  dock->show();
  dock->raise();
  QString opened_in;
  test::answer_file_dialog(w, path, opened_in);
  QTest::mouseClick(test::find<QPushButton>(w, "logs.import"), Qt::LeftButton);
}

TEST(ImportLog, ABenchLogIsDrawnBesideTheRunsAtItsArmOrAtATypedOffsetAndMeasuredThere) {
  QTemporaryDir dir;
  const QString csv = dir.filePath(QStringLiteral("rig.csv"));
  write_bench_log(csv.toStdString());
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  ASSERT_NO_FATAL_FAILURE(test::shorten(w.model(), 0.3));

  import_by_dock(w, csv);
  ASSERT_TRUE(test::wait_until([&] { return w.model().logs().size() == 1; }, 10000))
      << test::status(w);
  EXPECT_NE(test::status(w).find("armed at 20.1 s"), std::string::npos) << test::status(w);
  auto* study = test::find<PlotView>(w, "plot.study");
  EXPECT_EQ(test::find<PlotTabs>(w)->currentWidget(), study);  // where the log is drawn

  // Imported with its arm at t = 0, as Align puts it: the row of rig time 20.1 + x is drawn at x.
  ASSERT_DOUBLE_EQ(w.model().logs()[0].offset_s, -kArm_s);
  study->setTimeRange(0.0, 0.3);
  QCPGraph* theta = log_theta(*study);
  EXPECT_DOUBLE_EQ(drawn_at(*theta, 0.0), theta_at(kArm_s));
  EXPECT_DOUBLE_EQ(drawn_at(*theta, 0.25), theta_at(kArm_s + 0.25));
  EXPECT_LE(theta->data()->constBegin()->key, 0.0);  // the rows before the arm are at t < 0

  // An offset typed by hand: −20 s puts rig time 20 s at t = 0.
  auto* offset = test::find<QDoubleSpinBox>(w, "logs.offset.0");
  ASSERT_DOUBLE_EQ(offset->value(), -kArm_s);  // the panel shows what Align set
  offset->selectAll();
  QTest::keyClicks(offset, QStringLiteral("-20"));
  QTest::keyClick(offset, Qt::Key_Return);
  ASSERT_DOUBLE_EQ(w.model().logs()[0].offset_s, -20.0);
  theta = log_theta(*study);
  EXPECT_DOUBLE_EQ(drawn_at(*theta, 0.05), theta_at(20.05));
  EXPECT_DOUBLE_EQ(drawn_at(*theta, 0.3), theta_at(20.3));
  // Align brings the arm back to t = 0.
  QTest::mouseClick(test::find<QPushButton>(w, "logs.align.0"), Qt::LeftButton);
  EXPECT_DOUBLE_EQ(w.model().logs()[0].offset_s, -kArm_s);
  EXPECT_DOUBLE_EQ(offset->value(), -kArm_s);
  EXPECT_DOUBLE_EQ(drawn_at(*log_theta(*study), 0.0), theta_at(kArm_s));
  ASSERT_TRUE(w.model().set_log_offset(0, -20.0));  // set-up: the window below is 20.1–20.2 s

  // Measure between t = 0.1 and 0.2 s: the log's θ over rig time 20.1–20.2 s (101 rows).
  // Back to the window (the file dialog was the active one) and to the plot (the offset's spin
  // box had the keys), then M for Measure.
  QApplication::setActiveWindow(&w);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::mouseClick(study->customPlot(), Qt::LeftButton, {}, study->axisRect(0)->rect().center());
  QTest::keyClick(&w, Qt::Key_M);
  ASSERT_TRUE(study->measuring());
  study->setMeasureCursor(0, 0.1);
  study->setMeasureCursor(1, 0.2);
  QApplication::clipboard()->clear();
  const QString row_name = QStringLiteral("θ rig.csv [");
  QString copied;
  ASSERT_TRUE(test::wait_until([&] {
    QTest::mouseClick(test::find<QPushButton>(w, "measure.copy"), Qt::LeftButton);
    copied = QApplication::clipboard()->text();
    return copied.contains(row_name);
  })) << copied.toStdString();
  std::vector<double> got;
  for (const QString& line : copied.split(QLatin1Char('\n'))) {
    const QStringList cells = line.split(QLatin1Char('\t'));
    if (!cells.front().startsWith(row_name)) continue;
    for (qsizetype i = 1; i < cells.size(); ++i) got.push_back(cells[i].toDouble());
  }
  ASSERT_EQ(got.size(), 7u) << copied.toStdString();
  double sum = 0.0;
  for (int i = 100; i <= 200; ++i) sum += theta_at(rig_time(i));
  EXPECT_NEAR(got[1], theta_at(rig_time(100)), 1e-12);  // min
  EXPECT_NEAR(got[2], theta_at(rig_time(200)), 1e-12);  // max
  EXPECT_NEAR(got[3], sum / 101.0, 1e-9);               // mean
  EXPECT_EQ(got[6], 101.0);                             // rows between the cursors

  // Remove: the log goes from the plot.
  const int series = study->seriesCount();
  QTest::mouseClick(test::find<QPushButton>(w, "logs.remove.0"), Qt::LeftButton);
  EXPECT_TRUE(w.model().logs().empty());
  EXPECT_EQ(study->seriesCount(), series - 1);
}

TEST(ImportLog, AFileThatIsNoLogIsRefusedWithTheReasonAndNothingIsDrawn) {
  QTemporaryDir dir;
  const QString bad = dir.filePath(QStringLiteral("notes.csv"));
  std::ofstream(bad.toStdString()) << "when,what\nmonday,tea\n";
  MainWindow w;
  w.model().open_default();
  ASSERT_NO_FATAL_FAILURE(test::show_active(w));
  import_by_dock(w, bad);
  ASSERT_TRUE(test::wait_until([&] {
    return test::status(w).find("Log not imported") != std::string::npos;
  })) << test::status(w);
  EXPECT_NE(test::status(w).find("no time column"), std::string::npos) << test::status(w);
  EXPECT_TRUE(w.model().logs().empty());
}

#ifdef VSA_HAVE_MATIO
// The bench's .mat export of a log (hw::export_mat) imports as the same log as its CSV.
TEST(ImportLog, TheMatExportOfABenchLogImportsAsItsCsvDoes) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath(QStringLiteral("rig.csv")).toStdString();
  const std::string mat = dir.filePath(QStringLiteral("rig.mat")).toStdString();
  write_bench_log(csv);
  hw::export_mat(hw::read_bench_csv(csv), mat);
  MainWindow w;
  w.model().open_default();
  ASSERT_TRUE(w.model().import_log(csv)) << test::status(w);
  ASSERT_TRUE(w.model().import_log(mat)) << test::status(w);
  const workbench::ImportedLog& from_csv = w.model().logs()[0].log;
  const workbench::ImportedLog& from_mat = w.model().logs()[1].log;
  EXPECT_EQ(from_mat.label, "rig.mat");
  EXPECT_TRUE(from_mat.bench_log);
  ASSERT_TRUE(from_mat.arm_t_s.has_value());
  EXPECT_EQ(*from_mat.arm_t_s, *from_csv.arm_t_s);
  EXPECT_EQ(w.model().logs()[1].offset_s, -*from_mat.arm_t_s);
  ASSERT_EQ(from_mat.samples.size(), static_cast<std::size_t>(kRows));
  const std::vector<Sample> a = from_csv.samples.read(0, kRows),
                            b = from_mat.samples.read(0, kRows);
  for (int i = 0; i < kRows; ++i) {
    ASSERT_EQ(a[i].t, b[i].t) << i;
    ASSERT_EQ(a[i].theta, b[i].theta) << i;
    ASSERT_EQ(a[i].T_pm, b[i].T_pm) << i;
  }
}
#endif

}  // namespace
}  // namespace vsa::widgets
