#pragma once
// A study in its figure layout: its plots stacked on one time axis, every variant overlaid, the
// study's title on top. Shared by the workbench's Study tab and `vsa-sim plot` (headless).
#include <QString>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/plot_layout.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::widgets {

class PlotView;

// Puts `panels` (the study's, workbench::study_panels, or the user's layout of them), the study's
// title and its runs (one per variant) into `view`.
void show_study(PlotView& view, const Study& study, const workbench::PanelLayout& panels,
                const std::vector<workbench::RunResult>& runs);

// Simulates every variant and writes the figure as PNG, SVG or PDF (by suffix). Needs a
// QApplication (the offscreen platform is enough). False with a message on failure; a variant
// that diverges throws DivergenceError naming the variant (and nothing is written).
bool render_study(const Study& study, const QString& path, int width, int height, QString* error);

}  // namespace vsa::widgets
