#pragma once
// Lessons panel: pick a lesson, read what it is about and the question to predict, run it (the
// window opens its study and starts the live run), then reveal what the plots show. The panel
// follows the open study: it shows the lesson of that study, or none. A lesson's numbers are its
// values (vsa/workbench/lesson.hpp), filled from its study and from the metrics of the runs.
#include <QWidget>
#include <optional>
#include <vector>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/lesson.hpp"
#include "vsa/workbench/run_result.hpp"

class QListWidget;
class QPushButton;
class QTextBrowser;

namespace vsa::widgets {

class LessonsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LessonsPanel(QWidget* parent = nullptr);
  void setLessons(std::vector<workbench::Lesson> lessons);
  const std::vector<workbench::Lesson>& lessons() const { return lessons_; }
  void select(int index);
  int current() const { return current_; }  // -1: no lesson shown
  // Shows the explanation of the current lesson (called when its run finished, or by the button).
  void reveal();
  // The window opened the study at `path`: the panel shows the lesson of that study (the one
  // shown, when it is of that study), or none with a neutral text; the metrics are forgotten.
  void studyLoaded(const QString& path);
  // The metrics of the open study's runs (Workbench::metrics()); a shown explanation follows them.
  void showMetrics(const std::vector<workbench::MetricsColumn>& runs);
  QTextBrowser* text() const { return text_; }
  QListWidget* list() const { return list_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* explainButton() const { return explain_; }

 signals:
  void lessonStarted(const vsa::workbench::Lesson& lesson);

 private:
  void show(bool with_explanation);
  void showNone();
  // True when the open study is the current lesson's: only then are the metrics its runs'.
  bool studyIsCurrentLessons() const;

  std::vector<workbench::Lesson> lessons_;
  int current_ = -1;
  bool revealed_ = false;       // the explanation is shown
  std::optional<Study> study_;  // the current lesson's study, for its values
  QString study_error_;         // why it could not be read
  std::string loaded_;          // the study the window has open ("" before the first)
  std::vector<workbench::MetricsColumn> metrics_;
  QListWidget* list_ = nullptr;
  QTextBrowser* text_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* explain_ = nullptr;
};

}  // namespace vsa::widgets
