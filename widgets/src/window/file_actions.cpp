#include "vsa/widgets/window/file_actions.hpp"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>

#include "vsa/core/resources.hpp"
#include "vsa/widgets/window/plot_tabs.hpp"

namespace vsa::widgets {

namespace {
constexpr int kMaxRecent = 8;
const QString kLastExport = QStringLiteral("export/last");  // QSettings: the last exported file
}  // namespace

FileActions::FileActions(workbench::Workbench& model, PlotTabs& tabs, QMainWindow* window)
    : QObject(window), model_(model), window_(window) {
  auto* file = window->menuBar()->addMenu(tr("&File"));
  auto* open_study = file->addAction(tr("Open &study or scenario…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Open study"), QString::fromStdString((resource_dir() / "studies").string()),
        tr("Studies and scenarios (*.json)"));
    if (!path.isEmpty()) openStudy(path);
  });
  open_study->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open s&ession…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open session"), QString(),
                                                      tr("Sessions (*.vsa.json *.json)"));
    if (!path.isEmpty()) openSession(path);
  });
  recent_ = file->addMenu(tr("&Recent files"));
  recent_->setObjectName(QStringLiteral("menu.recent"));
  file->addSeparator();
  auto* save_action = file->addAction(tr("&Save session"), this, [this] { save(); });
  save_action->setShortcut(QKeySequence::Save);
  file->addAction(tr("Save session &as…"), this,
                  [this] { saveAs(QString::fromStdString(model_.session_path())); });
  auto* export_action =
      file->addAction(tr("&Export plots or data…"), this, [this, &tabs] { exportPlots(tabs); });
  export_action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, window, &QWidget::close);

  studies_ = window->menuBar()->addMenu(tr("S&tudies"));
  studies_->setObjectName(QStringLiteral("menu.studies"));
  connect(studies_, &QMenu::aboutToShow, this, &FileActions::fillStudiesMenu);
  fillStudiesMenu();
  fillRecentMenu();
}

void FileActions::documentLoaded() {
  saved_edits_ = model_.document().edits();
}

bool FileActions::mayDiscard(const QString& action) {
  const workbench::StudyDocument& doc = model_.document();
  const bool edited = doc.edits() != saved_edits_;
  const bool pinned = doc.reference().has_value();
  if (!edited && !pinned) return true;
  QStringList lost;
  if (edited) lost << tr("the edits not saved in a session");
  if (pinned) lost << tr("the pinned reference (sessions do not keep it)");
  QMessageBox box(QMessageBox::Warning, tr("Discard the changes?"),
                  tr("%1 throws away %2.").arg(action, lost.join(tr(" and "))),
                  QMessageBox::Discard | QMessageBox::Cancel, window_);
  box.setObjectName(QStringLiteral("dialog.discard"));
  // Saving keeps the edits; a pin alone cannot be saved, so then Save is not offered.
  if (edited) box.setDefaultButton(box.addButton(QMessageBox::Save));
  const int answer = box.exec();
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void FileActions::openStudy(const QString& path) {
  if (!mayDiscard(tr("Opening %1").arg(QFileInfo(path).fileName()))) return;
  model_.open_study(path.toStdString());
}

void FileActions::openSession(const QString& path) {
  if (!mayDiscard(tr("Opening %1").arg(QFileInfo(path).fileName()))) return;
  model_.open_session(path.toStdString());
}

bool FileActions::save() {
  if (model_.session_path().empty()) return saveAs(QStringLiteral("session.vsa.json"));
  if (!model_.save_session(model_.session_path())) return false;
  saved_edits_ = model_.document().edits();
  return true;
}

bool FileActions::saveAs(const QString& suggested) {
  const QString path = QFileDialog::getSaveFileName(window_, tr("Save session"), suggested,
                                                    tr("Sessions (*.vsa.json *.json)"));
  if (path.isEmpty() || !model_.save_session(path.toStdString())) return false;
  saved_edits_ = model_.document().edits();
  return true;
}

void FileActions::exportPlots(PlotTabs& tabs) {
  // Where the user last exported (remembered across restarts), else the session's folder.
  QSettings settings;
  const QFileInfo last(settings.value(kLastExport).toString());
  QString suggested = QStringLiteral("vsa.png");
  if (!last.filePath().isEmpty() && last.absoluteDir().exists()) {
    suggested = last.absoluteDir().filePath(
        QStringLiteral("vsa.") + (last.suffix().isEmpty() ? QStringLiteral("png") : last.suffix()));
  } else if (!model_.session_path().empty()) {
    suggested =
        QFileInfo(QString::fromStdString(model_.session_path())).absoluteDir().filePath(suggested);
  }
  const QString path = QFileDialog::getSaveFileName(
      window_, tr("Export"), suggested,
      tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)"));
  if (!path.isEmpty() && tabs.exportTo(path))
    settings.setValue(kLastExport, QFileInfo(path).absoluteFilePath());
}

void FileActions::fillStudiesMenu() {
  studies_->clear();
  const std::filesystem::path dir = resource_dir() / "studies";
  const std::vector<std::filesystem::path> files = workbench::list_studies(dir);
  for (const std::filesystem::path& file : files) {
    const QString path = QString::fromStdString(file.string());
    QString label = QString::fromStdString(file.stem().string());
    try {
      const Study s = load_study(file);
      if (!s.title.empty())
        label = QStringLiteral("%1 — %2").arg(label, QString::fromStdString(s.title));
    } catch (const std::exception&) {
      label += tr(" (cannot be read)");
    }
    studies_->addAction(label, this, [this, path] { openStudy(path); });
  }
  if (files.empty()) {
    studies_->addAction(tr("(no studies in %1)").arg(QString::fromStdString(dir.string())))
        ->setEnabled(false);
  }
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
        openSession(path);
      } else {
        openStudy(path);
      }
    });
  }
  recent_->setEnabled(!recent.isEmpty());
}

}  // namespace vsa::widgets
