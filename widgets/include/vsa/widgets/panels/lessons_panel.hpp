#pragma once
// Lessons panel: pick a lesson, read what it is about and the question to predict, run it (the
// window opens its study and starts the live run), then reveal what the plots show.
#include <QWidget>
#include <vector>

#include "vsa/workbench/lesson.hpp"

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
  // Shows the explanation of the current lesson (called when its run finished, or by the button).
  void reveal();
  QTextBrowser* text() const { return text_; }
  QPushButton* runButton() const { return run_; }

 signals:
  void lessonStarted(const vsa::workbench::Lesson& lesson);

 private:
  void show(bool with_explanation);

  std::vector<workbench::Lesson> lessons_;
  int current_ = -1;
  QListWidget* list_ = nullptr;
  QTextBrowser* text_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* explain_ = nullptr;
};

}  // namespace vsa::widgets
