#pragma once
// The panels of the Live and Study tabs and the user's edits of them (issue 16, a free signal
// layout): a signal goes into a panel (onto its left axis, or in another unit onto that unit's
// axis right of the data), comes out of it, starts a new panel; panels are removed and
// reordered, and any panel can be drawn against a column instead of time (an X–Y panel). Qt-free:
// the views forward the user's edit here and draw what comes back.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"

namespace vsa::workbench {

using PanelLayout = std::vector<PlotSpec>;

// The plots whose layout the user edits.
enum class PlotArea { kLive, kStudy };

// The panels of the live view for one scenario (closed loop adds θd, T̂d, e1 and s1).
PanelLayout live_panels(const Scenario& s);
// The panels a study shows: its own plots, or the standard live panels for its first variant.
PanelLayout study_panels(const Study& study);

struct LayoutEdit {
  enum class Kind {
    kAddSignal,     // `column` into panel `panel`
    kRemoveSignal,  // `column` out of panel `panel` (a panel left empty goes)
    kNewPanel,      // a time panel of `column` alone, inserted before panel `to` (size: at the end)
    kRemovePanel,   // panel `panel`
    kMovePanel,     // panel `panel` to index `to`
    kSetX,          // panel `panel` against `column` ("t": against time again)
  };
  Kind kind = Kind::kAddSignal;
  std::size_t panel = 0;
  std::size_t to = 0;
  std::string column;  // a Sample column's CSV name, e.g. "T_pm"
};

inline constexpr std::size_t kMaxPanels = 12;

// A panel's value axes: 0 is the left one (its y columns); axis k ≥ 1, right of the data, draws
// the y2 columns of the k-th unit among them (in the order the units first appear).
std::vector<std::string> right_axis_units(const PlotSpec& panel);
// Whether the panel draws `column` (on any of its value axes).
bool panel_draws(const PlotSpec& panel, std::string_view column);
// The value axis that draws `column`, or -1 when the panel does not draw it.
int value_axis_of(const PlotSpec& panel, const std::string& column);

// Applies `edit` to `layout`; returns why it was refused (then `layout` is unchanged), or "".
std::string apply_layout_edit(PanelLayout& layout, const LayoutEdit& edit);
// Why a layout read from a file cannot be shown (no panel, too many, an empty panel, a column
// twice in a panel), or "".
std::string check_layout(const PanelLayout& layout);

}  // namespace vsa::workbench
