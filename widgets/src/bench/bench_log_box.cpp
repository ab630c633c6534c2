#include "vsa/widgets/bench/bench_log_box.hpp"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "vsa/widgets/bench/bench_session.hpp"

namespace vsa::widgets {

BenchLogBox::BenchLogBox(BenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* v = new QVBoxLayout(this);
  log_ = new QCheckBox(tr("Log every cycle (CSV + JSON sidecar)"));
  path_ = new QLineEdit(QDir::temp().filePath(QStringLiteral("vsa-bench.csv")));
  browse_ = new QPushButton(tr("…"));
  browse_->setToolTip(tr("Choose the CSV file"));
  auto* row = new QHBoxLayout;
  row->addWidget(path_, 1);
  row->addWidget(browse_);
  label_ = new QLabel;
  label_->setObjectName(QStringLiteral("bench.log_text"));
  label_->setWordWrap(true);
  v->addWidget(log_);
  v->addLayout(row);
  v->addWidget(label_);
  open_ = new QPushButton(tr("Open a log: replay with the simulation over it…"));
  open_->setToolTip(
      tr("Theory against experiment (Figure 12): the rig's armed rows and the "
         "simulation of the same scenario, reference and gains"));
  v->addWidget(open_);
  v->addStretch(1);
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open a bench log"), path_->text(),
                                                   tr("CSV (*.csv)"));
    if (!f.isEmpty()) emit openRequested(f);
  });
  connect(log_, &QCheckBox::clicked, this, &BenchLogBox::toggledByUser);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Bench log"), path_->text(), tr("CSV (*.csv)"));
    if (!f.isEmpty()) path_->setText(f);
  });
}

bool BenchLogBox::setLogging(bool on, const Scenario& running) {
  const QSignalBlocker block(log_);
  hw::BenchConnection* conn = session_.connection();
  if (!on) {
    log_->setChecked(false);
    if (conn && conn->logging()) {
      const QString path = QString::fromStdString(conn->log_path());
      session_.closeLog("log turned off", [this, path] {
        label_->setText(tr("Log closed: %1 (+ .json)").arg(path));
      });
    }
    updatePathEnabled();
    return true;
  }
  log_->setChecked(true);
  if (!conn) {
    label_->setText(tr("Logging starts at Connect."));
    return false;
  }
  if (conn->logging()) return true;
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) {
    log_->setChecked(false);
    emit problem(tr("Log: choose a file first"));
    return false;
  }
  try {
    conn->start_log(path.toStdString(), running);
  } catch (const std::exception& e) {
    log_->setChecked(false);
    emit problem(tr("Log: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  error_shown_ = false;
  label_->setText(tr("Logging to %1").arg(path));
  updatePathEnabled();
  return true;
}

bool BenchLogBox::wanted() const {
  return log_->isChecked();
}

void BenchLogBox::noteClose(const QString& why) {
  const hw::BenchConnection* conn = session_.connection();
  if (conn && conn->logging()) {
    label_->setText(
        tr("Log closed %1: %2 (+ .json)").arg(why, QString::fromStdString(conn->log_path())));
  }
}

void BenchLogBox::checkFailure() {
  const hw::BenchConnection* conn = session_.connection();
  if (!conn || !conn->logging() || error_shown_) return;
  // A log that fails (a full disk) stops; the run goes on, and the user is told at once.
  if (const std::string e = conn->log_error(); !e.empty()) {
    error_shown_ = true;
    const QString text = tr("Log stopped, the run goes on: %1").arg(QString::fromStdString(e));
    label_->setText(text);
    emit problem(text);
  }
}

void BenchLogBox::showText(const QString& text) {
  label_->setText(text);
}

void BenchLogBox::setIdle(bool idle) {
  open_->setEnabled(idle);
  updatePathEnabled();
}

void BenchLogBox::updatePathEnabled() {
  const hw::BenchConnection* conn = session_.connection();
  path_->setEnabled(!(conn && conn->logging()));
  browse_->setEnabled(path_->isEnabled());
}

}  // namespace vsa::widgets
