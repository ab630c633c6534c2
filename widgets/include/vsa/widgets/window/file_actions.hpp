#pragma once
// The File and Studies menus: open a study or a session, save, export, the recent files
// (QSettings, eight of them) and one entry per shipped study.
#include <QObject>
#include <QString>

#include "vsa/workbench/workbench.hpp"

class QMainWindow;
class QMenu;

namespace vsa::widgets {

class PlotTabs;

class FileActions : public QObject {
  Q_OBJECT

 public:
  FileActions(workbench::Workbench& model, PlotTabs& tabs, QMainWindow* window);

  // A file the model opened or saved goes first in the recent files.
  void remember(const QString& path);

 private:
  void fillStudiesMenu();
  void fillRecentMenu();
  void saveAs(const QString& suggested);

  workbench::Workbench& model_;
  QMainWindow* window_;
  QMenu* studies_ = nullptr;
  QMenu* recent_ = nullptr;
};

}  // namespace vsa::widgets
