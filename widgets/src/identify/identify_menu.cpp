#include "vsa/widgets/identify/identify_menu.hpp"

#include <QAction>
#include <QMainWindow>
#include <QMenuBar>

#include "vsa/widgets/identify/identify_dialog.hpp"

namespace vsa::widgets {

void addIdentifyMenu(QMainWindow* window, workbench::Workbench& model,
                     std::function<void(const std::vector<FittedValue>&)> applied) {
  auto* tools = window->menuBar()->addMenu(QObject::tr("&Tools"));
  QAction* identify =
      tools->addAction(QObject::tr("&Identify…"), window, [window, &model, applied] {
        auto* dialog = window->findChild<IdentifyDialog*>();
        if (dialog == nullptr) {
          dialog = new IdentifyDialog(model, window);
          QObject::connect(dialog, &IdentifyDialog::applied, window, applied);
        } else if (!dialog->isVisible()) {
          dialog->showLiveRun();  // the run may have been re-run since the dialog was last open
        }
        dialog->show();
        dialog->raise();
        dialog->activateWindow();
      });
  identify->setObjectName(QStringLiteral("identifyAction"));
  identify->setToolTip(QObject::tr("Fit model parameters to the finished live run or a bench log"));
}

}  // namespace vsa::widgets
