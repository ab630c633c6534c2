#include "vsa/widgets/window/status_line.hpp"

#include <QLabel>
#include <QStatusBar>

namespace vsa::widgets {

StatusLine::StatusLine(QStatusBar* bar) : QObject(bar) {
  message_ = new QLabel(bar);
  message_->setObjectName(QStringLiteral("status.message"));
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_ = new QLabel(bar);
  readout_->setObjectName(QStringLiteral("status.readout"));
  time_ = new QLabel(bar);
  time_->setObjectName(QStringLiteral("status.time"));
  bar->addWidget(message_, 1);
  bar->addPermanentWidget(readout_);
  bar->addPermanentWidget(time_);
}

void StatusLine::showMessage(const QString& text, bool error) {
  message_->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold") : QString());
  message_->setText(text);
  message_->setToolTip(text);
}

void StatusLine::showReadout(const QString& text) {
  readout_->setText(text);
}

void StatusLine::showTime(double t_s) {
  time_->setText(tr("t = %1 s").arg(t_s, 0, 'f', 3));
}

}  // namespace vsa::widgets
