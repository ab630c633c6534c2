#include "vsa/widgets/window/file_actions.hpp"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenuBar>
#include <QSettings>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {

namespace {
constexpr int kMaxRecent = 8;
}  // namespace

FileActions::FileActions(workbench::Workbench& model, PlotTabs& tabs, QMainWindow* window)
    : QObject(window), model_(model), window_(window) {
  auto* file = window->menuBar()->addMenu(tr("&File"));
  auto* open_study = file->addAction(tr("Open &study or scenario…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Open study"), QString::fromStdString((resource_dir() / "studies").string()),
        tr("Studies and scenarios (*.json)"));
    if (!path.isEmpty()) model_.open_study(path.toStdString());
  });
  open_study->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open s&ession…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open session"), QString(),
                                                      tr("Sessions (*.vsa.json *.json)"));
    if (!path.isEmpty()) model_.open_session(path.toStdString());
  });
  recent_ = file->addMenu(tr("&Recent files"));
  recent_->setObjectName(QStringLiteral("menu.recent"));
  file->addSeparator();
  auto* save = file->addAction(tr("&Save session"), this, [this] {
    if (model_.session_path().empty()) {
      saveAs(QStringLiteral("session.vsa.json"));
    } else {
      model_.save_session(model_.session_path());
    }
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save session &as…"), this,
                  [this] { saveAs(QString::fromStdString(model_.session_path())); });
  auto* export_action = file->addAction(tr("&Export plots or data…"), this, [this, &tabs] {
    const QString path = QFileDialog::getSaveFileName(
        window_, tr("Export"), QStringLiteral("vsa.png"),
        tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)"));
    if (!path.isEmpty()) tabs.exportTo(path);
  });
  export_action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, window, &QWidget::close);

  studies_ = window->menuBar()->addMenu(tr("S&tudies"));
  studies_->setObjectName(QStringLiteral("menu.studies"));
  connect(studies_, &QMenu::aboutToShow, this, &FileActions::fillStudiesMenu);
  fillStudiesMenu();
  fillRecentMenu();
}

void FileActions::saveAs(const QString& suggested) {
  const QString path = QFileDialog::getSaveFileName(window_, tr("Save session"), suggested,
                                                    tr("Sessions (*.vsa.json *.json)"));
  if (!path.isEmpty()) model_.save_session(path.toStdString());
}

void FileActions::fillStudiesMenu() {
  studies_->clear();
  const QDir dir(QString::fromStdString((resource_dir() / "studies").string()));
  const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    QString label = QFileInfo(f).completeBaseName();
    try {
      const Study s = load_study(path.toStdString());
      if (!s.title.empty())
        label = QStringLiteral("%1 — %2").arg(label, QString::fromStdString(s.title));
    } catch (const std::exception&) {
      label += tr(" (cannot be read)");
    }
    studies_->addAction(label, this, [this, path] { model_.open_study(path.toStdString()); });
  }
  if (files.isEmpty())
    studies_->addAction(tr("(no studies in %1)").arg(dir.path()))->setEnabled(false);
}

void FileActions::remember(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recent")).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(QStringLiteral("recent"), recent);
  fillRecentMenu();
}

void FileActions::fillRecentMenu() {
  recent_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recent")).toStringList();
  for (const QString& path : recent) {
    recent_->addAction(path, this, [this, path] {
      if (path.endsWith(QStringLiteral(".vsa.json"))) {
        model_.open_session(path.toStdString());
      } else {
        model_.open_study(path.toStdString());
      }
    });
  }
  recent_->setEnabled(!recent.isEmpty());
}

}  // namespace vsa::widgets
