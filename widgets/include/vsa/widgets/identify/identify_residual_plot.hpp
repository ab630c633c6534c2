#pragma once
// The residual plot of an identification: simulated − measured per channel over t, the angles on
// the left axis (rad), the velocities, when fitted, on the right axis (rad/s).
#include "vsa/core/identify.hpp"

class QCustomPlot;

namespace vsa::widgets {

// Replaces what `plot` shows with the residuals of `r` (nothing for an empty result).
void show_residuals(QCustomPlot* plot, const IdentifyResult& r);
// Empties `plot` (a new fit, a failure).
void clear_residuals(QCustomPlot* plot);

}  // namespace vsa::widgets
