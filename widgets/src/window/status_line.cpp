#include "vsa/widgets/window/status_line.hpp"

#include <QLabel>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

namespace vsa::widgets {

namespace {
// Decimals of seconds that resolve one output sample: 1e-4 s → 4 (from 3, milliseconds, up to 6).
int decimals_for(double output_dt_s) {
  if (!(output_dt_s > 0.0)) return 3;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(output_dt_s) - 1e-9)), 3, 6);
}
}  // namespace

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
  text_ = text;
  error_ = error;
  message_->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold") : QString());
  message_->setText(text);
  message_->setToolTip(text);
}

void StatusLine::showReadout(const QString& text) {
  readout_->setText(text);
}

void StatusLine::clearReadout() {
  readout_->clear();
}

void StatusLine::showTime(double t_s) {
  time_->setText(tr("t = %1 s").arg(t_s, 0, 'f', time_decimals_));
}

void StatusLine::restartLive(double output_dt_s) {
  time_decimals_ = decimals_for(output_dt_s);
  showTime(0.0);
  clearReadout();
  clearError();
}

void StatusLine::clearError() {
  if (error_) showMessage(QString(), false);
}

}  // namespace vsa::widgets
