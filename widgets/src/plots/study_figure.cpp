#include "vsa/widgets/plots/study_figure.hpp"

#include <exception>

#include "vsa/core/simulation.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {

void show_study(PlotView& view, const Study& study, const workbench::PanelLayout& panels,
                const std::vector<workbench::RunResult>& runs) {
  view.setPanels(panels);
  view.setTitle(QString::fromStdString(study.title.empty() ? study.name : study.title));
  double t_end = 0.0;
  int colour = 0;
  for (const workbench::RunResult& r : runs) {
    // Several variants: one colour per variant in every panel, so each can be followed.
    const bool several = runs.size() > 1;
    const int i = view.addSeries(several ? QString::fromStdString(r.label) : QString(),
                                 SeriesRole::kRun, several ? colour++ : -1);
    view.setSeriesData(i, r.samples);
    if (!r.samples.empty()) t_end = std::max(t_end, r.samples.back().t);
  }
  if (t_end > 0.0) view.setTimeRange(0.0, t_end);
  view.setAutoscale(true);
}

bool render_study(const Study& study, const QString& path, int width, int height, QString* error) {
  std::vector<workbench::RunResult> runs;
  for (const Variant& v : study.variants) {
    try {
      runs.push_back({v.label, workbench::TraceStore::from(run(v.scenario)), {}});
    } catch (const DivergenceError& e) {
      // Its own kind (vsa-sim exits 3 for it), with the variant named.
      throw DivergenceError("variant \"" + v.label + "\": " + e.what());
    } catch (const std::exception& e) {
      if (error != nullptr)
        *error = QStringLiteral("%1: %2").arg(QString::fromStdString(v.label), e.what());
      return false;
    }
  }
  PlotView view;
  show_study(view, study, workbench::study_panels(study), runs);
  const int panels = static_cast<int>(std::max<std::size_t>(1, view.panelCount()));
  return view.exportImage(path, error, width, height > 0 ? height : 60 + 260 * panels);
}

}  // namespace vsa::widgets
