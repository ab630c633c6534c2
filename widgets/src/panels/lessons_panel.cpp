#include "vsa/widgets/panels/lessons_panel.hpp"

#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <exception>
#include <filesystem>

#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

LessonsPanel::LessonsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  list_ = new QListWidget(this);
  list_->setObjectName(QStringLiteral("lessons.list"));
  list_->setMaximumHeight(90);
  layout->addWidget(list_);
  text_ = new QTextBrowser(this);
  text_->setObjectName(QStringLiteral("lessons.text"));
  text_->setOpenExternalLinks(false);
  layout->addWidget(text_, 1);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Run the lesson"), this);
  explain_ = new QPushButton(tr("Explain"), this);
  run_->setObjectName(QStringLiteral("lessons.run"));
  explain_->setObjectName(QStringLiteral("lessons.explain"));
  run_->setToolTip(tr("Opens the lesson's study and starts the run"));
  explain_->setToolTip(tr("What the plots show"));
  buttons->addWidget(run_);
  buttons->addWidget(explain_);
  layout->addLayout(buttons);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { select(row); });
  connect(run_, &QPushButton::clicked, this, [this] {
    if (current_ < 0) return;
    explain_->setEnabled(true);
    emit lessonStarted(lessons_[static_cast<std::size_t>(current_)]);
  });
  connect(explain_, &QPushButton::clicked, this, [this] { reveal(); });
  explain_->setEnabled(false);
  run_->setEnabled(false);
}

void LessonsPanel::setLessons(std::vector<workbench::Lesson> lessons) {
  lessons_ = std::move(lessons);
  {
    const QSignalBlocker block(list_);
    list_->clear();
    for (const workbench::Lesson& l : lessons_) list_->addItem(QString::fromStdString(l.title));
  }
  current_ = -1;
  // The lesson of the study already open, if any; else the first, to start from.
  studyLoaded(utf8(loaded_));
  if (current_ < 0 && loaded_.empty() && !lessons_.empty()) select(0);
}

void LessonsPanel::select(int index) {
  if (index < 0 || index >= static_cast<int>(lessons_.size())) return;
  current_ = index;
  if (list_->currentRow() != index) {
    const QSignalBlocker block(list_);
    list_->setCurrentRow(index);
  }
  study_error_.clear();
  try {
    study_ = workbench::lesson_study(lessons_[static_cast<std::size_t>(index)]);
  } catch (const std::exception& e) {
    study_.reset();
    study_error_ = QString::fromUtf8(e.what());
  }
  run_->setEnabled(true);
  explain_->setEnabled(false);
  show(false);
}

void LessonsPanel::studyLoaded(const QString& path) {
  loaded_ = path.toStdString();
  metrics_.clear();
  const auto uses = [&](int i) {
    return workbench::lesson_uses_study(lessons_[static_cast<std::size_t>(i)], loaded_);
  };
  if (current_ >= 0 && uses(current_)) {
    if (revealed_) show(true);  // its numbers wait for the new runs
    return;
  }
  for (int i = 0; i < static_cast<int>(lessons_.size()); ++i) {
    if (uses(i)) {
      select(i);
      return;
    }
  }
  if (!loaded_.empty()) showNone();
}

void LessonsPanel::showMetrics(const std::vector<workbench::MetricsColumn>& runs) {
  metrics_ = runs;
  if (current_ >= 0 && revealed_) show(true);
}

void LessonsPanel::reveal() {
  if (current_ < 0) return;
  show(true);
}

bool LessonsPanel::studyIsCurrentLessons() const {
  return current_ >= 0 &&
         workbench::lesson_uses_study(lessons_[static_cast<std::size_t>(current_)], loaded_);
}

void LessonsPanel::show(bool with_explanation) {
  revealed_ = with_explanation;
  const workbench::Lesson& l = lessons_[static_cast<std::size_t>(current_)];
  // The runs' metrics count only while the lesson's own study is open.
  static const std::vector<workbench::MetricsColumn> kNoRuns;
  const auto& runs = studyIsCurrentLessons() ? metrics_ : kNoRuns;
  const auto fill = [&](const std::string& text) {
    if (!study_) return QString::fromStdString(text);
    try {
      return QString::fromStdString(workbench::fill_lesson_text(l, text, *study_, runs));
    } catch (const std::exception& e) {
      return tr("(this lesson's numbers do not match its study: %1)")
          .arg(QString::fromUtf8(e.what()));
    }
  };
  QString md = QStringLiteral("## %1\n\n%2\n\n**Predict:** %3\n")
                   .arg(QString::fromStdString(l.title), fill(l.intro), fill(l.predict));
  if (!study_) md += tr("\n*The lesson's study cannot be read: %1*\n").arg(study_error_);
  if (with_explanation) {
    md += QStringLiteral("\n---\n\n**What the plots show:** %1\n").arg(fill(l.explain));
    if (runs.empty()) md += tr("\n*The numbers (…) appear when the lesson's runs are done.*\n");
  }
  text_->setMarkdown(md);
}

void LessonsPanel::showNone() {
  current_ = -1;
  revealed_ = false;
  study_.reset();
  {
    const QSignalBlocker block(list_);
    list_->setCurrentRow(-1);
    list_->clearSelection();
  }
  run_->setEnabled(false);
  explain_->setEnabled(false);
  const QString name = QString::fromStdString(std::filesystem::path(loaded_).filename().string());
  text_->setMarkdown(tr("No lesson uses the open study (%1).\n\nPick a lesson in the list: "
                        "*Run the lesson* opens its study and runs it.")
                         .arg(name));
}

}  // namespace vsa::widgets
