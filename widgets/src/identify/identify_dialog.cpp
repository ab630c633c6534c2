#include "vsa/widgets/identify/identify_dialog.hpp"

#include <qcustomplot.h>

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "vsa/core/keys.hpp"
#include "vsa/widgets/identify/identify_residual_plot.hpp"

namespace vsa::widgets {

namespace {

// Ticked when the dialog opens (and in use): the inertia, damping and Coulomb/static friction a
// rig's first record usually leaves uncertain.
constexpr std::string_view kDefaultKeys[] = {"plant.J", "plant.C", "friction.T_c", "friction.T_s"};

constexpr int kLiveRun = 0;  // the source box's items: the live run, then the opened file
constexpr int kFile = 1;

QString utf8(std::string_view s) {
  return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

// "J [kg·m²]": the key's symbol and unit from the registry.
QString key_label(const ScenarioKey& k) {
  const QString symbol = utf8(k.symbol.empty() ? k.path : k.symbol);
  return k.unit.empty() ? symbol : QStringLiteral("%1 [%2]").arg(symbol, utf8(k.unit));
}

QString number(double v) {
  return QString::number(v, 'g', 6);
}

QString channel_name(const std::string& channel) {
  for (const SampleColumn& c : kSampleColumns) {
    if (c.name == channel) return utf8(c.symbol);
  }
  return QString::fromStdString(channel);
}

}  // namespace

IdentifyDialog::IdentifyDialog(workbench::Workbench& model, QWidget* parent)
    : QDialog(parent), model_(model) {
  setObjectName(QStringLiteral("identify.dialog"));
  setWindowTitle(tr("Identify parameters"));
  auto* layout = new QVBoxLayout(this);

  auto* source_row = new QHBoxLayout;
  source_row->addWidget(new QLabel(tr("Record:")));
  source_ = new QComboBox;
  source_->setObjectName(QStringLiteral("identify.source"));
  source_row->addWidget(source_, 1);
  auto* open = new QPushButton(tr("Open log…"));
  open->setObjectName(QStringLiteral("identify.openLog"));
  open->setToolTip(tr("A bench log (the rig's applied torque T_meas) or a vsa-sim run CSV"));
  source_row->addWidget(open);
  layout->addLayout(source_row);

  auto* keys = new QGroupBox(tr("Parameters to fit"));
  auto* grid = new QGridLayout(keys);
  buildKeys();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    grid->addWidget(keys_[i], static_cast<int>(i / 5), static_cast<int>(i % 5));
  }
  velocities_ = new QCheckBox(tr("Fit the velocities dθ/dt, dθ_pm/dt too"));
  velocities_->setObjectName(QStringLiteral("identify.velocities"));
  grid->addWidget(velocities_, grid->rowCount(), 0, 1, 5);
  layout->addWidget(keys);

  auto* fit_row = new QHBoxLayout;
  fit_ = new QPushButton(tr("Fit"));
  fit_->setObjectName(QStringLiteral("identify.fit"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName(QStringLiteral("identify.cancel"));
  progress_ = new QProgressBar;
  progress_->setObjectName(QStringLiteral("identify.progress"));
  progress_->setFormat(tr("iteration %v of at most %m"));
  progress_->setValue(0);
  cost_ = new QLabel;
  cost_->setObjectName(QStringLiteral("identify.cost"));
  fit_row->addWidget(fit_);
  fit_row->addWidget(cancel_);
  fit_row->addWidget(progress_, 1);
  fit_row->addWidget(cost_);
  layout->addLayout(fit_row);

  message_ = new QLabel;
  message_->setObjectName(QStringLiteral("identify.message"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  table_ = new QTableWidget(0, 5);
  table_->setObjectName(QStringLiteral("identify.table"));
  table_->setHorizontalHeaderLabels(
      {tr("Parameter"), tr("Initial"), tr("Estimate ± std. error"), tr("Unit"), tr("Note")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_, 1);

  nrmse_ = new QLabel;
  nrmse_->setObjectName(QStringLiteral("identify.nrmse"));
  layout->addWidget(nrmse_);

  residuals_ = new QCustomPlot;
  residuals_->setObjectName(QStringLiteral("identify.residuals"));
  residuals_->setMinimumHeight(200);
  residuals_->xAxis->setLabel(QStringLiteral("t [s]"));
  residuals_->yAxis->setLabel(tr("residual, sim − measured [rad]"));
  layout->addWidget(residuals_, 1);

  auto* buttons = new QHBoxLayout;
  copy_ = new QPushButton(tr("Copy"));
  copy_->setObjectName(QStringLiteral("identify.copy"));
  apply_ = new QPushButton(tr("Apply to model"));
  apply_->setObjectName(QStringLiteral("identify.apply"));
  apply_->setToolTip(tr("Sets the estimates in the live scenario and every study variant"));
  auto* close = new QPushButton(tr("Close"));
  buttons->addWidget(copy_);
  buttons->addStretch(1);
  buttons->addWidget(apply_);
  buttons->addWidget(close);
  layout->addLayout(buttons);

  poll_ = new QTimer(this);
  poll_->setInterval(50);
  connect(poll_, &QTimer::timeout, this, &IdentifyDialog::poll);
  connect(open, &QPushButton::clicked, this, &IdentifyDialog::chooseFile);
  connect(source_, &QComboBox::currentIndexChanged, this, [this] { showKeysInUse(); });
  connect(fit_, &QPushButton::clicked, this, &IdentifyDialog::fit);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (job_) job_->cancel();
  });
  connect(apply_, &QPushButton::clicked, this, &IdentifyDialog::apply);
  connect(copy_, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(resultText()); });
  connect(close, &QPushButton::clicked, this, &QDialog::close);

  setFitting(false);
  apply_->setEnabled(false);
  copy_->setEnabled(false);
  resize(860, 760);
  showLiveRun();
}

IdentifyDialog::~IdentifyDialog() = default;

void IdentifyDialog::buildKeys() {
  for (const std::string_view path : kIdentifiableKeys) {
    const ScenarioKey& k = scenario_key(path);
    auto* box = new QCheckBox(key_label(k));
    box->setObjectName(QStringLiteral("identify.key.") + utf8(path));
    box->setToolTip(QStringLiteral("%1: %2").arg(utf8(path), utf8(k.doc)));
    box->setChecked(std::find(std::begin(kDefaultKeys), std::end(kDefaultKeys), path) !=
                    std::end(kDefaultKeys));
    keys_.push_back(box);
  }
}

void IdentifyDialog::showLiveRun() {
  const QSignalBlocker block(source_);
  source_->clear();
  const workbench::TraceStore& live = model_.live_samples();
  source_->addItem(live.empty() ? tr("Live run (no samples yet)")
                                : tr("Live run: %1 samples, t %2–%3 s")
                                      .arg(live.size())
                                      .arg(number(live.front().t), number(live.back().t)));
  if (file_) source_->addItem(tr("Log: %1").arg(QString::fromStdString(file_->record.origin)));
  source_->setCurrentIndex(kLiveRun);
  showKeysInUse();
}

bool IdentifyDialog::openLog(const QString& path) {
  try {
    file_ =
        workbench::read_identify_csv(path.toStdString(), workbench::hold_for(model_.scenario()));
  } catch (const std::exception& e) {
    showMessage(tr("Cannot identify from %1: %2")
                    .arg(QFileInfo(path).fileName(), QString::fromUtf8(e.what())),
                true);
    return false;
  }
  showLiveRun();
  source_->setCurrentIndex(kFile);
  showMessage(
      tr("%1 rows from %2%3")
          .arg(file_->record.size())
          .arg(path, file_->bench_log ? tr(" (bench log: the rig's applied torque)") : QString()),
      false);
  return true;
}

void IdentifyDialog::chooseFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a record"), QString(),
                                                    tr("CSV logs (*.csv);;All files (*)"));
  if (!path.isEmpty()) openLog(path);
}

void IdentifyDialog::showKeysInUse() {
  const Scenario& s = model_.scenario();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const ScenarioKey& k = scenario_key(kIdentifiableKeys[i]);
    const bool in_use = k.in_use == nullptr || k.in_use(s);
    keys_[i]->setEnabled(in_use && !job_);
    if (!in_use) keys_[i]->setChecked(false);
  }
  // A live run always has θ̇ and θ̇_pm; a file only when it has the columns.
  const bool velocities = source_->currentIndex() == kLiveRun || file_->record.has_velocities();
  velocities_->setEnabled(!job_ && velocities);
}

std::optional<workbench::IdentifySource> IdentifyDialog::source() {
  if (source_->currentIndex() == kFile && file_) return file_;
  if (model_.run_state() == workbench::RunState::kRunning) {
    showMessage(tr("The live run is still running: pause it or let it finish, then fit"), true);
    return std::nullopt;
  }
  try {
    return workbench::record_from_samples(model_.live_samples(), model_.scenario(), "live run");
  } catch (const std::exception& e) {
    showMessage(tr("Cannot identify from the live run: %1").arg(QString::fromUtf8(e.what())), true);
    return std::nullopt;
  }
}

void IdentifyDialog::fit() {
  if (job_) return;
  std::optional<workbench::IdentifySource> src = source();
  if (!src) return;
  IdentifyRequest q;
  q.record = std::move(src->record);
  q.base = model_.scenario();
  q.options.hold = src->hold;
  q.options.fit_velocities = velocities_->isEnabled() && velocities_->isChecked();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i]->isChecked()) q.keys.emplace_back(kIdentifiableKeys[i]);
  }
  if (q.keys.empty()) {
    showMessage(tr("Tick at least one parameter to fit"), true);
    return;
  }
  result_.reset();
  table_->setRowCount(0);
  nrmse_->clear();
  clear_residuals(residuals_);
  apply_->setEnabled(false);
  copy_->setEnabled(false);
  progress_->setRange(0, q.options.max_iterations);
  progress_->setValue(0);
  progress_->setFormat(tr("iteration %v of at most %m"));
  cost_->clear();
  try {
    job_ = std::make_unique<workbench::IdentifyJob>(std::move(q));
  } catch (const std::exception& e) {
    showMessage(tr("Not fitted: %1").arg(QString::fromUtf8(e.what())), true);
    return;
  }
  showMessage(tr("Fitting %1 parameter(s)…").arg(job_->request().keys.size()), false);
  setFitting(true);
  poll_->start();
}

void IdentifyDialog::poll() {
  if (!job_) return;
  const workbench::IdentifyJobStatus st = job_->status();
  progress_->setValue(std::min(st.progress.iteration, progress_->maximum()));
  if (st.progress.iteration > 0) cost_->setText(tr("cost %1").arg(st.progress.cost, 0, 'g', 3));
  if (st.state == workbench::IdentifyJobState::kRunning) return;
  poll_->stop();
  std::optional<IdentifyResult> r = job_->result();
  job_.reset();  // its thread has returned: this joins at once
  setFitting(false);
  if (st.state == workbench::IdentifyJobState::kFailed) {
    showMessage(tr("Not fitted: %1").arg(QString::fromStdString(st.error)), true);
  } else if (r->cancelled) {
    showMessage(tr("Cancelled after %1 iteration(s): nothing to apply").arg(r->iterations), false);
  } else {
    // The bar's maximum is the solver's limit, not a forecast: a fit that stops after 17 of at
    // most 50 iterations is finished, and the bar says so instead of stopping at a third.
    progress_->setRange(0, std::max(r->iterations, 1));
    progress_->setValue(progress_->maximum());
    progress_->setFormat(tr("finished after %1 iteration(s)").arg(r->iterations));
    result_ = std::move(r);
    showResult(*result_);
  }
  emit fitDone();
}

void IdentifyDialog::showResult(const IdentifyResult& r) {
  table_->setRowCount(static_cast<int>(r.parameters.size()));
  bool any_unidentified = false;
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const FittedParameter& p = r.parameters[i];
    const ScenarioKey& k = scenario_key(p.key);
    const bool identified = std::isfinite(p.std_error);
    any_unidentified = any_unidentified || !identified;
    QStringList notes;
    if (p.at_bound) notes << tr("at its range limit");
    if (!identified) notes << tr("not identifiable from this record");
    const QStringList cells = {
        QStringLiteral("%1 (%2)").arg(utf8(k.symbol.empty() ? k.path : k.symbol), utf8(p.key)),
        number(p.initial),
        identified ? QStringLiteral("%1 ± %2").arg(number(p.value), number(p.std_error))
                   : QStringLiteral("%1 ± ?").arg(number(p.value)),
        utf8(k.unit), notes.join(QStringLiteral(", "))};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (!identified || p.at_bound) item->setForeground(QColor(0xc0, 0x39, 0x2b));
      table_->setItem(static_cast<int>(i), c, item);
    }
  }
  table_->resizeColumnsToContents();

  QStringList nrmse;
  for (const ChannelFit& c : r.channels) {
    nrmse << QStringLiteral("%1 %2 %").arg(channel_name(c.channel), number(100.0 * c.nrmse));
  }
  nrmse_->setText(
      tr("NRMSE: %1 (cost %2 → %3 in %4 iterations)")
          .arg(nrmse.join(QStringLiteral(", ")), number(r.initial_cost), number(r.final_cost))
          .arg(r.iterations));
  QStringList words;
  for (const std::string& w : r.warnings) words << QString::fromStdString(w);
  showMessage(words.isEmpty()
                  ? tr("Fitted. Apply to model to use the estimates.")
                  : tr("Fitted, with warnings: %1").arg(words.join(QStringLiteral("; "))),
              false);
  show_residuals(residuals_, r);
  apply_->setEnabled(true);
  copy_->setEnabled(true);
}

void IdentifyDialog::apply() {
  if (!result_) return;
  std::vector<std::pair<const ScenarioKey*, double>> values;
  std::vector<FittedValue> fitted;
  bool restart = false;
  QStringList what;
  for (const FittedParameter& p : result_->parameters) {
    const ScenarioKey& k = scenario_key(p.key);
    values.emplace_back(&k, p.value);
    fitted.push_back({p.key, p.value});
    restart = restart || k.restarts_run;
    what << QStringLiteral("%1 = %2").arg(utf8(k.symbol.empty() ? k.path : k.symbol),
                                          number(p.value));
  }
  workbench::Edit edit;
  edit.what = tr("identified %1").arg(what.join(QStringLiteral(", "))).toStdString();
  edit.apply = [values](Scenario& s) {
    for (const auto& [key, value] : values) key->set(s, value);
  };
  edit.restart = restart;
  const workbench::EditResult done = model_.apply_edit(edit);
  if (!done.applied) {
    showMessage(tr("Not applied: %1").arg(QString::fromStdString(done.why)), true);
    return;
  }
  showMessage(tr("Applied to the model and every study variant: %1").arg(what.join(", ")), false);
  emit applied(fitted);
}

QString IdentifyDialog::resultText() const {
  QStringList lines;
  QStringList header;
  for (int c = 0; c < table_->columnCount(); ++c) header << table_->horizontalHeaderItem(c)->text();
  lines << header.join(QLatin1Char('\t'));
  for (int r = 0; r < table_->rowCount(); ++r) {
    QStringList row;
    for (int c = 0; c < table_->columnCount(); ++c) {
      row << (table_->item(r, c) != nullptr ? table_->item(r, c)->text() : QString());
    }
    lines << row.join(QLatin1Char('\t'));
  }
  if (!nrmse_->text().isEmpty()) lines << nrmse_->text();
  if (result_) {
    for (const std::string& w : result_->warnings) lines << QString::fromStdString(w);
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

void IdentifyDialog::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #c0392b; font-weight: bold") : QString());
}

void IdentifyDialog::setFitting(bool on) {
  fit_->setEnabled(!on);
  cancel_->setEnabled(on);
  source_->setEnabled(!on);
  showKeysInUse();
}

}  // namespace vsa::widgets
