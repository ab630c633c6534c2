#include "vsa/workbench/plot_layout.hpp"

#include <algorithm>

#include "vsa/core/sample.hpp"

namespace vsa::workbench {

PanelLayout live_panels(const Scenario& s) {
  if (s.closed_loop()) {
    return {{"Angles", {"theta", "theta_pm", "theta_d"}, "t", {}},
            {"Velocity", {"omega"}, "t", {}},
            {"Torques", {"T_pm", "T_a", "T_vs", "T_f", "T_d", "T_d_hat"}, "t", {}},
            {"Error e1", {"e1"}, "t", {}},
            {"Sliding s1", {"s1"}, "t", {}},
            {"Stiffness", {"K"}, "t", {}}};
  }
  return {{"Angles", {"theta", "theta_pm"}, "t", {}},
          {"Velocity", {"omega", "omega_pm"}, "t", {}},
          {"Torques", {"T_pm", "T_a", "T_vs", "T_f", "T_g"}, "t", {}},
          {"Stiffness", {"K"}, "t", {}}};
}

PanelLayout study_panels(const Study& study) {
  if (!study.plots.empty() || study.variants.empty()) return study.plots;
  return live_panels(study.variants.front().scenario);
}

namespace {

std::string unit_of(const std::string& column) {
  const SampleColumn* c = find_sample_column(column);
  return c != nullptr ? std::string(c->unit) : std::string();
}

std::string symbol_of(const std::string& column) {
  const SampleColumn* c = find_sample_column(column);
  return c != nullptr ? std::string(c->symbol) : column;
}

std::string name_of(const PlotSpec& p, std::size_t index) {
  return "panel " + std::to_string(index + 1) + (p.title.empty() ? "" : " '" + p.title + "'");
}

// A column a panel can draw: a Sample column other than the time.
std::string drawable(const std::string& column) {
  if (find_sample_column(column) == nullptr) return "unknown column '" + column + "'";
  if (column == "t") return "t is the time axis, not a signal";
  return {};
}

std::string add_signal(PlotSpec& p, std::size_t index, const std::string& column) {
  if (std::string why = drawable(column); !why.empty()) return why;
  if (panel_draws(p, column)) return symbol_of(column) + " is already in " + name_of(p, index);
  if (column == p.x) return symbol_of(column) + " is the x axis of " + name_of(p, index);
  // The left axis takes the first unit; every other unit an axis of its own on the right.
  if (p.y.empty() || unit_of(p.y.front()) == unit_of(column)) {
    p.y.push_back(column);
  } else {
    p.y2.push_back(column);
  }
  return {};
}

// Out of a panel: a left axis left empty takes the first right axis's unit.
void remove_signal(PlotSpec& p, const std::string& column) {
  std::erase(p.y, column);
  std::erase(p.y2, column);
  if (!p.y.empty() || p.y2.empty()) return;
  const std::string unit = unit_of(p.y2.front());
  const auto first_unit = std::stable_partition(
      p.y2.begin(), p.y2.end(), [&](const std::string& c) { return unit_of(c) == unit; });
  p.y.assign(p.y2.begin(), first_unit);
  p.y2.erase(p.y2.begin(), first_unit);
}

}  // namespace

bool panel_draws(const PlotSpec& panel, std::string_view column) {
  return std::find(panel.y.begin(), panel.y.end(), column) != panel.y.end() ||
         std::find(panel.y2.begin(), panel.y2.end(), column) != panel.y2.end();
}

std::vector<std::string> right_axis_units(const PlotSpec& panel) {
  std::vector<std::string> units;
  for (const std::string& column : panel.y2) {
    const std::string unit = unit_of(column);
    if (std::find(units.begin(), units.end(), unit) == units.end()) units.push_back(unit);
  }
  return units;
}

int value_axis_of(const PlotSpec& panel, const std::string& column) {
  if (std::find(panel.y.begin(), panel.y.end(), column) != panel.y.end()) return 0;
  if (std::find(panel.y2.begin(), panel.y2.end(), column) == panel.y2.end()) return -1;
  const std::vector<std::string> units = right_axis_units(panel);
  return 1 +
         static_cast<int>(std::find(units.begin(), units.end(), unit_of(column)) - units.begin());
}

std::string apply_layout_edit(PanelLayout& layout, const LayoutEdit& e) {
  using Kind = LayoutEdit::Kind;
  const bool needs_panel = e.kind != Kind::kNewPanel;
  if (needs_panel && e.panel >= layout.size()) {
    return "there is no panel " + std::to_string(e.panel + 1) + " (the plot has " +
           std::to_string(layout.size()) + ")";
  }
  PanelLayout edited = layout;
  switch (e.kind) {
    case Kind::kAddSignal:
      if (std::string why = add_signal(edited[e.panel], e.panel, e.column); !why.empty()) {
        return why;
      }
      break;
    case Kind::kRemoveSignal: {
      PlotSpec& p = edited[e.panel];
      if (!panel_draws(p, e.column))
        return symbol_of(e.column) + " is not in " + name_of(p, e.panel);
      remove_signal(p, e.column);
      if (p.y.empty()) {
        if (edited.size() == 1) return "the last panel keeps its last signal";
        edited.erase(edited.begin() + static_cast<std::ptrdiff_t>(e.panel));
      }
      break;
    }
    case Kind::kNewPanel: {
      if (std::string why = drawable(e.column); !why.empty()) return why;
      if (layout.size() >= kMaxPanels) {
        return "the plot has its " + std::to_string(kMaxPanels) +
               " panels: put the signal into one of them, or remove one";
      }
      const std::size_t at = std::min(e.to, edited.size());
      edited.insert(edited.begin() + static_cast<std::ptrdiff_t>(at),
                    PlotSpec{symbol_of(e.column), {e.column}, "t", {}});
      break;
    }
    case Kind::kRemovePanel:
      if (edited.size() == 1) return "the plot keeps at least one panel";
      edited.erase(edited.begin() + static_cast<std::ptrdiff_t>(e.panel));
      break;
    case Kind::kMovePanel: {
      if (e.to >= edited.size()) return "there is no place " + std::to_string(e.to + 1);
      PlotSpec moved = edited[e.panel];
      edited.erase(edited.begin() + static_cast<std::ptrdiff_t>(e.panel));
      edited.insert(edited.begin() + static_cast<std::ptrdiff_t>(e.to), std::move(moved));
      break;
    }
    case Kind::kSetX: {
      PlotSpec& p = edited[e.panel];
      if (find_sample_column(e.column) == nullptr) return "unknown column '" + e.column + "'";
      if (e.column != "t" && panel_draws(p, e.column)) {
        return symbol_of(e.column) + " is drawn in " + name_of(p, e.panel) +
               ": take it out first, or plot the panel against another column";
      }
      p.x = e.column;
      break;
    }
  }
  layout = std::move(edited);
  return {};
}

std::string check_layout(const PanelLayout& layout) {
  if (layout.empty()) return "a layout has at least one panel";
  if (layout.size() > kMaxPanels) {
    return "a layout has at most " + std::to_string(kMaxPanels) + " panels, this one " +
           std::to_string(layout.size());
  }
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const PlotSpec& p = layout[i];
    if (p.y.empty()) return name_of(p, i) + " has no signal on its left axis";
    std::vector<std::string> all = p.y;
    all.insert(all.end(), p.y2.begin(), p.y2.end());
    std::sort(all.begin(), all.end());
    if (const auto twice = std::adjacent_find(all.begin(), all.end()); twice != all.end()) {
      return name_of(p, i) + " has " + *twice + " twice";
    }
  }
  return {};
}

}  // namespace vsa::workbench
