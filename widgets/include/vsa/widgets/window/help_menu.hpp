#pragma once
// Help → User guide (docs/user-guide.md in a QTextBrowser, so it reads the same with or without
// a Markdown viewer on the machine) and Help → About (the version and the paper).
#include <QDialog>

class QMainWindow;
class QTextBrowser;

namespace vsa::widgets {

// The version (vsa::version(), with the git revision) and the paper's citation.
class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(QWidget* parent = nullptr);
};

// The user guide, rendered; a guide that cannot be found shows the places tried instead.
class UserGuideDialog : public QDialog {
  Q_OBJECT

 public:
  explicit UserGuideDialog(QWidget* parent = nullptr);
  QTextBrowser* browser() const { return browser_; }

 private:
  QTextBrowser* browser_ = nullptr;
};

// Adds the Help menu to the window's menu bar; each action opens its dialog without blocking.
void addHelpMenu(QMainWindow* window);

}  // namespace vsa::widgets
