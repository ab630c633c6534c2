// The figure layout shared by the Study tab and `vsa-sim plot`.
#include "vsa/widgets/plots/study_figure.hpp"

#include <gtest/gtest.h>

#include <qcustomplot.h>

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>

#include "vsa/core/resources.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {
namespace {

Study short_study(const char* file) {
  return load_study(resource_dir() / "studies" / file, {"sim.duration=0.02"});
}

TEST(StudyFigure, OverlaysEveryVariantUnderTheStudyTitle) {
  const Study st = short_study("fig2_friction_constant_k.json");
  std::vector<workbench::RunResult> runs;
  for (const Variant& v : st.variants) {
    runs.push_back({v.label, workbench::TraceStore::from(run(v.scenario)), {}});
  }
  PlotView view;
  show_study(view, st, workbench::study_panels(st), runs);
  view.resize(800, 600);
  view.show();
  view.customPlot()->replot();  // a stored run's traces hold what the frame shows
  EXPECT_EQ(view.panelCount(), st.plots.size());
  EXPECT_EQ(view.seriesCount(), static_cast<int>(st.variants.size()));
  EXPECT_EQ(view.title(), QString::fromStdString(st.title));
  EXPECT_EQ(view.pointCount(1, 0, 0), static_cast<int>(runs[1].samples.size()));
}

TEST(StudyFigure, RendersPngSvgAndPdfHeadless) {
  QTemporaryDir dir;
  const Study st = short_study("fig7_tracking_constant_k.json");
  for (const char* name : {"f.png", "f.svg", "f.pdf"}) {
    SCOPED_TRACE(name);
    const QString path = dir.filePath(QString::fromLatin1(name));
    QString error;
    ASSERT_TRUE(render_study(st, path, 900, 0, &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.read(64);
    if (path.endsWith(QStringLiteral("png"))) {
      EXPECT_EQ(QImage(path).width(), 900);
    } else if (path.endsWith(QStringLiteral("svg"))) {
      EXPECT_TRUE(head.contains("<?xml"));
    } else {
      EXPECT_TRUE(head.startsWith("%PDF-"));
    }
  }
  QString error;
  EXPECT_FALSE(render_study(st, dir.filePath(QStringLiteral("f.gif")), 900, 0, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("gif")));
}

TEST(StudyFigure, ADivergingVariantThrowsItsOwnErrorNamingTheVariantAndWritesNothing) {
  QTemporaryDir dir;
  Study st;
  Scenario s;
  s.sim.dt = 1e-3;  // RK4 is unstable on the 2.6 kHz transmission mode at this step
  s.sim.output_dt = 1e-3;
  s.sim.duration = 1.0;
  st.variants.push_back({"runaway", s});
  const QString path = dir.filePath(QStringLiteral("f.png"));
  try {
    render_study(st, path, 900, 0, nullptr);
    ADD_FAILURE() << "no DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("variant \"runaway\""), std::string::npos) << e.what();
  }
  EXPECT_FALSE(QFileInfo::exists(path));
}

}  // namespace
}  // namespace vsa::widgets
