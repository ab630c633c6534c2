#include "vsa/widgets/identify/identify_menu.hpp"

#include <QAction>
#include <QMainWindow>
#include <QMenuBar>

#include "vsa/widgets/identify/identify_dialog.hpp"

namespace vsa::widgets {

void addIdentifyMenu(QMainWindow* window, workbench::Workbench& model) {
  auto* tools = window->menuBar()->addMenu(QObject::tr("&Tools"));
  QAction* identify = tools->addAction(QObject::tr("&Identify…"), window, [window, &model] {
    auto* dialog = window->findChild<IdentifyDialog*>();
    if (dialog == nullptr) {
      dialog = new IdentifyDialog(model, window);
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
