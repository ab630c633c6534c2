#include "vsa/widgets/window/help_menu.hpp"

#include <QAction>
#include <QDialogButtonBox>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>

#include "vsa/core/resources.hpp"
#include "vsa/core/version.hpp"

namespace vsa::widgets {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("About VSA Workbench"));
  auto* layout = new QVBoxLayout(this);
  auto* title = new QLabel(tr("<b>VSA Workbench</b>"), this);
  auto* version = new QLabel(tr("Version %1").arg(QString::fromUtf8(vsa::version())), this);
  version->setObjectName(QStringLiteral("about.version"));
  version->setTextInteractionFlags(Qt::TextSelectableByMouse);  // to paste into a bug report
  auto* citation = new QLabel(
      tr("The model and the controllers follow:\n%1").arg(QString::fromUtf8(vsa::paper_citation())),
      this);
  citation->setObjectName(QStringLiteral("about.citation"));
  citation->setWordWrap(true);
  citation->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(title);
  layout->addWidget(version);
  layout->addWidget(citation);
  layout->addWidget(buttons);
  setMinimumWidth(480);
}

UserGuideDialog::UserGuideDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("VSA Workbench — User guide"));
  auto* layout = new QVBoxLayout(this);
  browser_ = new QTextBrowser(this);
  browser_->setObjectName(QStringLiteral("guide.browser"));
  browser_->setOpenExternalLinks(true);
  try {
    // As a source (not setMarkdown): its relative links and screenshots resolve next to it.
    browser_->setSource(
        QUrl::fromLocalFile(QString::fromStdString(vsa::user_guide_path().string())),
        QTextDocument::MarkdownResource);
  } catch (const vsa::ResourceError& e) {
    browser_->setPlainText(QString::fromUtf8(e.what()));
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(browser_);
  layout->addWidget(buttons);
  resize(900, 700);
}

void addHelpMenu(QMainWindow* window) {
  auto* help = window->menuBar()->addMenu(QObject::tr("&Help"));
  auto open = [](QDialog* dialog) {
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
  };
  help->addAction(QObject::tr("&User guide"), window,
                  [window, open] { open(new UserGuideDialog(window)); })
      ->setObjectName(QStringLiteral("action.help.guide"));
  help->addAction(QObject::tr("&About VSA Workbench"), window,
                  [window, open] { open(new AboutDialog(window)); })
      ->setObjectName(QStringLiteral("action.help.about"));
}

}  // namespace vsa::widgets
