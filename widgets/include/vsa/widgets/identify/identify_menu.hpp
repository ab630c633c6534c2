#pragma once
// Tools → Identify… (objectName "identifyAction"): opens the window's one IdentifyDialog,
// non-modal, with the live run as its record; a fit keeps running while the dialog is hidden.
#include <functional>
#include <vector>

#include "vsa/widgets/bench/bench_replay.hpp"

class QMainWindow;

namespace vsa::workbench {
class Workbench;
}

namespace vsa::widgets {

// Adds the Tools menu with Identify… to the window's menu bar. `applied` is told the values of
// every Apply to model (the bench panel's replay takes them).
void addIdentifyMenu(QMainWindow* window, workbench::Workbench& model,
                     std::function<void(const std::vector<FittedValue>&)> applied);

}  // namespace vsa::widgets
