#pragma once
// The File and Studies menus: open a study or a session, save, export, the recent files
// (QSettings, eight of them) and one entry per shipped study. Before anything replaces the open
// study it asks whether the edits and the pinned reference may go.
#include <QObject>
#include <QString>
#include <cstdint>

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
  // A study or session was loaded: it has no edits to lose.
  void documentLoaded();
  // True when nothing would be lost, or the user chose Save (and it was saved) or Discard in the
  // "Save / Discard / Cancel" question; `action` says what would lose it ("Opening fig2 …").
  bool mayDiscard(const QString& action);

 private:
  void fillStudiesMenu();
  void fillRecentMenu();
  void openStudy(const QString& path);
  void openSession(const QString& path);
  bool save();
  bool saveAs(const QString& suggested);
  void exportPlots(PlotTabs& tabs);

  workbench::Workbench& model_;
  QMainWindow* window_;
  QMenu* studies_ = nullptr;
  QMenu* recent_ = nullptr;
  std::uint64_t saved_edits_ = 0;  // the document's edits() when it was last loaded or saved
};

}  // namespace vsa::widgets
