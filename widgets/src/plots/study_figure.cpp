#include "vsa/widgets/plots/study_figure.hpp"

#include <exception>

#include "vsa/core/simulation.hpp"
#include "vsa/widgets/plots/plot_view.hpp"

namespace vsa::widgets {

std::vector<PlotSpec> live_panels(const Scenario& s) {
  if (s.closed_loop()) {
    return {{"Angles", {"theta", "theta_pm", "theta_d"}, "t"},
            {"Velocity", {"omega"}, "t"},
            {"Torques", {"T_pm", "T_a", "T_vs", "T_f", "T_d", "T_d_hat"}, "t"},
            {"Error e1", {"e1"}, "t"},
            {"Sliding s1", {"s1"}, "t"},
            {"Stiffness", {"K"}, "t"}};
  }
  return {{"Angles", {"theta", "theta_pm"}, "t"},
          {"Velocity", {"omega", "omega_pm"}, "t"},
          {"Torques", {"T_pm", "T_a", "T_vs", "T_f", "T_g"}, "t"},
          {"Stiffness", {"K"}, "t"}};
}

std::vector<PlotSpec> study_panels(const Study& study) {
  if (!study.plots.empty() || study.variants.empty()) return study.plots;
  return live_panels(study.variants.front().scenario);
}

void show_study(PlotView& view, const Study& study, const std::vector<workbench::RunResult>& runs) {
  view.setPanels(study_panels(study));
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
  show_study(view, study, runs);
  const int panels = static_cast<int>(std::max<std::size_t>(1, view.panelCount()));
  return view.exportImage(path, error, width, height > 0 ? height : 60 + 260 * panels);
}

}  // namespace vsa::widgets
