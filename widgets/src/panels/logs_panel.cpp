#include "vsa/widgets/panels/logs_panel.hpp"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>

namespace vsa::widgets {

namespace {
constexpr double kMaxOffset_s = 1e7;  // past any log's clock (115 days)
}  // namespace

LogsPanel::LogsPanel(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  import_ = new QPushButton(tr("Import log…"));
  import_->setObjectName(QStringLiteral("logs.import"));
  import_->setToolTip(
      tr("A bench log or a vsa-sim run CSV, drawn on the Study tab beside the runs (measured "
         "with the cursors and the spectrum like them)"));
  empty_ = new QLabel(tr("No log imported."));
  empty_->setWordWrap(true);
  v->addWidget(import_);
  v->addWidget(empty_);
  rows_widget_ = new QWidget;
  grid_ = new QGridLayout(rows_widget_);
  grid_->setContentsMargins(0, 0, 0, 0);
  v->addWidget(rows_widget_);
  v->addStretch(1);
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Import a log"), QString(),
                                                   tr("Logs and runs (*.csv *.mat)"));
    if (!f.isEmpty()) emit importRequested(f);
  });
}

void LogsPanel::setLogs(const std::vector<workbench::LogOverlay>& logs) {
  empty_->setVisible(logs.empty());
  if (logs.size() != rows_.size()) {
    // The rows are made again; the old ones go once their signals are done (a Remove click).
    rows_widget_->deleteLater();
    rows_widget_ = new QWidget;
    grid_ = new QGridLayout(rows_widget_);
    grid_->setContentsMargins(0, 0, 0, 0);
    static_cast<QVBoxLayout*>(layout())->insertWidget(2, rows_widget_);
    rows_.clear();
    for (std::size_t i = 0; i < logs.size(); ++i) addRow(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < logs.size(); ++i) fillRow(rows_[i], logs[i]);
}

void LogsPanel::addRow(int index) {
  Row row;
  row.label = new QLabel;
  row.label->setWordWrap(true);
  row.offset = new QDoubleSpinBox;
  row.offset->setObjectName(QStringLiteral("logs.offset.%1").arg(index));
  row.offset->setRange(-kMaxOffset_s, kMaxOffset_s);
  row.offset->setDecimals(6);
  row.offset->setSuffix(tr(" s"));
  row.offset->setKeyboardTracking(false);  // one edit per typed value, at Enter or focus out
  row.offset->setToolTip(tr("Drawn at the log's time + this offset"));
  row.align = new QPushButton(tr("Align"));
  row.align->setObjectName(QStringLiteral("logs.align.%1").arg(index));
  row.align->setToolTip(
      tr("Its arm (a bench log) or its first row at t = 0, where the runs start"));
  row.remove = new QPushButton(tr("Remove"));
  row.remove->setObjectName(QStringLiteral("logs.remove.%1").arg(index));
  const int r = 2 * index;
  grid_->addWidget(row.label, r, 0, 1, 3);
  grid_->addWidget(row.offset, r + 1, 0);
  grid_->addWidget(row.align, r + 1, 1);
  grid_->addWidget(row.remove, r + 1, 2);
  grid_->setColumnStretch(0, 1);
  connect(row.offset, &QDoubleSpinBox::valueChanged, this,
          [this, index](double s) { emit offsetChanged(index, s); });
  connect(row.align, &QPushButton::clicked, this, [this, index] { emit alignRequested(index); });
  connect(row.remove, &QPushButton::clicked, this, [this, index] { emit removeRequested(index); });
  rows_.push_back(row);
}

void LogsPanel::fillRow(Row& row, const workbench::LogOverlay& o) {
  const workbench::TraceStore& s = o.log.samples;
  QString text = tr("<b>%1</b><br>%2 rows, t %3–%4 s")
                     .arg(QString::fromStdString(o.log.label).toHtmlEscaped())
                     .arg(s.size())
                     .arg(s.front().t, 0, 'g', 8)
                     .arg(s.back().t, 0, 'g', 8);
  if (o.log.arm_t_s) text += tr(", armed at %1 s").arg(*o.log.arm_t_s, 0, 'g', 8);
  row.label->setText(text);
  const QSignalBlocker block(row.offset);
  row.offset->setValue(o.offset_s);
}

}  // namespace vsa::widgets
