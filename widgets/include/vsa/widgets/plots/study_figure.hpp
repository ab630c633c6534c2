#pragma once
// A study in its figure layout: its plots stacked on one time axis, every variant overlaid, the
// study's title on top. Shared by the workbench's Study tab and `vsa-sim plot` (headless).
#include <QString>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/run_result.hpp"

namespace vsa::widgets {

class PlotView;

// The panels a study shows: its own plots, or the standard live panels for its first variant.
std::vector<PlotSpec> study_panels(const Study& study);
// The panels of the live view for one scenario (closed loop adds θd, T̂d, e1 and s1).
std::vector<PlotSpec> live_panels(const Scenario& s);

// Puts the study's panels, title and runs (one per variant) into `view`.
void show_study(PlotView& view, const Study& study, const std::vector<workbench::RunResult>& runs);

// Simulates every variant and writes the figure as PNG, SVG or PDF (by suffix). Needs a
// QApplication (the offscreen platform is enough). False with a message on failure; a variant
// that diverges throws DivergenceError naming the variant (and nothing is written).
bool render_study(const Study& study, const QString& path, int width, int height, QString* error);

}  // namespace vsa::widgets
