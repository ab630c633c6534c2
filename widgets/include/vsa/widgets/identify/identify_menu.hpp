#pragma once
// Tools → Identify… (objectName "identifyAction"): opens the window's one IdentifyDialog,
// non-modal, with the live run as its record; a fit keeps running while the dialog is hidden.
class QMainWindow;

namespace vsa::workbench {
class Workbench;
}

namespace vsa::widgets {

// Adds the Tools menu with Identify… to the window's menu bar.
void addIdentifyMenu(QMainWindow* window, workbench::Workbench& model);

}  // namespace vsa::widgets
