#include "vsa/widgets/panels/lessons_panel.hpp"

#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace vsa::widgets {

LessonsPanel::LessonsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  list_ = new QListWidget(this);
  list_->setMaximumHeight(90);
  layout->addWidget(list_);
  text_ = new QTextBrowser(this);
  text_->setOpenExternalLinks(false);
  layout->addWidget(text_, 1);
  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Run the lesson"), this);
  explain_ = new QPushButton(tr("Explain"), this);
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
  const QSignalBlocker block(list_);
  list_->clear();
  for (const workbench::Lesson& l : lessons_) list_->addItem(QString::fromStdString(l.title));
  current_ = -1;
  if (!lessons_.empty()) {
    list_->setCurrentRow(0);
    select(0);
  }
}

void LessonsPanel::select(int index) {
  if (index < 0 || index >= static_cast<int>(lessons_.size())) return;
  current_ = index;
  if (list_->currentRow() != index) {
    const QSignalBlocker block(list_);
    list_->setCurrentRow(index);
  }
  run_->setEnabled(true);
  explain_->setEnabled(false);
  show(false);
}

void LessonsPanel::reveal() {
  if (current_ < 0) return;
  show(true);
}

void LessonsPanel::show(bool with_explanation) {
  const workbench::Lesson& l = lessons_[static_cast<std::size_t>(current_)];
  QString md = QStringLiteral("## %1\n\n%2\n\n**Predict:** %3\n")
                   .arg(QString::fromStdString(l.title), QString::fromStdString(l.intro),
                        QString::fromStdString(l.predict));
  if (with_explanation) {
    md += QStringLiteral("\n---\n\n**What the plots show:** %1\n")
              .arg(QString::fromStdString(l.explain));
  }
  text_->setMarkdown(md);
}

}  // namespace vsa::widgets
