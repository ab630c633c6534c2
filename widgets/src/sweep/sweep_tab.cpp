#include "vsa/widgets/sweep/sweep_tab.hpp"

#include <qcustomplot.h>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "vsa/core/keys.hpp"
#include "vsa/core/sweep_metrics.hpp"
#include "vsa/core/sweep_spec.hpp"

namespace vsa::widgets {

namespace {

constexpr const char* kRed = "#c0392b";  // StatusLine's error colour
const QColor kNotOk(190, 190, 190);  // the cell of a point without a metric (not a scale colour)

QString qstr(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// "k_p1 (controller.kp1) [1/s]": the axis label of a key.
QString key_label(const ScenarioKey& k) {
  QString text =
      k.symbol.empty() ? qstr(k.path) : QStringLiteral("%1 (%2)").arg(qstr(k.symbol), qstr(k.path));
  return k.unit.empty() ? text : QStringLiteral("%1 [%2]").arg(text, qstr(k.unit));
}

// The metrics the scenario can have (tracking metrics need a closed loop, step metrics a step).
std::vector<std::string> possible_metrics(const Scenario& base) {
  std::vector<std::string> names;
  for (const sweep::Metric& m : sweep::metric_table()) {
    try {
      sweep::check_metrics({std::string(m.name)}, base);
      names.emplace_back(m.name);
    } catch (const sweep::SpecError&) {
    }
  }
  return names;
}

// All cores but one, which the GUI keeps; at least one.
unsigned sweep_threads() {
  return std::max(std::thread::hardware_concurrency(), 2u) - 1;
}

QCPGraph* add_marks(QCustomPlot* plot, const QString& name, QCPScatterStyle::ScatterShape shape) {
  QCPGraph* g = plot->addGraph();
  g->setName(name);
  g->setLineStyle(QCPGraph::lsNone);
  const QColor ink(60, 60, 60);
  g->setPen(QPen(ink, 1.5));
  g->setScatterStyle(QCPScatterStyle(shape, ink, kNotOk, 9));
  return g;
}

}  // namespace

SweepTab::SweepTab(workbench::Workbench& model, QWidget* parent) : QWidget(parent), model_(model) {
  setObjectName(QStringLiteral("sweep.tab"));
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("sweep.plot"));
  plot_->setMouseTracking(true);
  map_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
  map_->setObjectName(QStringLiteral("sweep.map"));
  map_->setInterpolate(false);
  map_->setName(tr("metric"));
  map_->removeFromLegend();
  scale_ = new QCPColorScale(plot_);
  plot_->plotLayout()->addElement(0, 1, scale_);
  scale_->setType(QCPAxis::atRight);
  map_->setColorScale(scale_);
  QCPColorGradient gradient(QCPColorGradient::gpThermal);
  gradient.setNanHandling(QCPColorGradient::nhNanColor);
  gradient.setNanColor(kNotOk);
  map_->setGradient(gradient);
  auto* margins = new QCPMarginGroup(plot_);
  plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  scale_->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  invalid_ = add_marks(plot_, tr("refused (invalid)"), QCPScatterStyle::ssCross);
  invalid_->setObjectName(QStringLiteral("sweep.invalid"));
  diverged_ = add_marks(plot_, tr("diverged or failed"), QCPScatterStyle::ssCircle);
  diverged_->setObjectName(QStringLiteral("sweep.diverged"));
  plot_->legend->setVisible(true);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  auto* side = new QWidget(this);
  side->setMaximumWidth(300);
  auto* side_layout = new QVBoxLayout(side);
  x_ = addAxis(tr("x axis"), "sweep.x", "controller.kp1", "1000", "2000", "5", false);
  y_ = addAxis(tr("y axis"), "sweep.y", "controller.eta1", "0", "0.4", "5", true);
  for (const Axis* a : {&x_, &y_}) side_layout->addWidget(a->key->parentWidget());
  auto* form = new QFormLayout;
  metric_ = new QComboBox(side);
  metric_->setObjectName(QStringLiteral("sweep.metric"));
  for (const sweep::Metric& m : sweep::metric_table()) metric_->addItem(qstr(m.name));
  metric_->setCurrentText(QStringLiteral("max_abs_e1"));
  metric_->setToolTip(tr("The value drawn: a number of `vsa-sim run --summary`"));
  form->addRow(tr("metric"), metric_);
  side_layout->addLayout(form);
  run_ = new QPushButton(tr("Run"), side);
  run_->setObjectName(QStringLiteral("sweep.run"));
  run_->setToolTip(
      tr("Sweep the live scenario (the selected variant) on %1 threads").arg(sweep_threads()));
  cancel_ = new QPushButton(tr("Cancel"), side);
  cancel_->setObjectName(QStringLiteral("sweep.cancel"));
  cancel_->setEnabled(false);
  export_ = new QPushButton(tr("Export CSV…"), side);
  export_->setObjectName(QStringLiteral("sweep.export"));
  export_->setEnabled(false);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(export_);
  side_layout->addLayout(buttons);
  progress_ = new QProgressBar(side);
  progress_->setObjectName(QStringLiteral("sweep.progress"));
  progress_->setFormat(tr("%v / %m points"));
  progress_->setValue(0);
  side_layout->addWidget(progress_);
  counts_ = new QLabel(side);
  counts_->setObjectName(QStringLiteral("sweep.counts"));
  side_layout->addWidget(counts_);
  readout_ = new QLabel(tr("Hover a cell to read it; click it to run it in the Live tab"), side);
  readout_->setObjectName(QStringLiteral("sweep.readout"));
  readout_->setWordWrap(true);
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  side_layout->addWidget(readout_);
  message_ = new QLabel(side);
  message_->setObjectName(QStringLiteral("sweep.message"));
  message_->setWordWrap(true);
  side_layout->addWidget(message_);
  side_layout->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(plot_, 1);
  layout->addWidget(side);

  poll_timer_.setInterval(kPollIntervalMs);
  connect(&poll_timer_, &QTimer::timeout, this, &SweepTab::poll);
  connect(run_, &QPushButton::clicked, this, &SweepTab::run);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (job_) job_->cancel();
    cancel_->setEnabled(false);
  });
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the sweep"), QStringLiteral("sweep.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  connect(metric_, &QComboBox::currentIndexChanged, this, &SweepTab::draw);
  connect(plot_, &QCustomPlot::mouseMove, this, &SweepTab::hover);
  connect(plot_, &QCustomPlot::mousePress, this, &SweepTab::click);
  plot_->xAxis->setLabel(key_label(scenario_key(x_.key->currentData().toString().toStdString())));
  plot_->yAxis->setLabel(key_label(scenario_key(y_.key->currentData().toString().toStdString())));
}

// The points in flight finish before the job is gone (at most one point's run).
SweepTab::~SweepTab() = default;

SweepTab::Axis SweepTab::addAxis(const QString& name, const char* id, const char* key,
                                 const char* from, const char* to, const char* n, bool optional) {
  auto* box = new QGroupBox(name, this);
  auto* form = new QFormLayout(box);
  Axis a;
  const QString prefix = QLatin1String(id);
  a.key = new QComboBox(box);
  a.key->setObjectName(prefix + QStringLiteral(".key"));
  if (optional) {
    a.key->addItem(tr("(none: one key)"), QString());
    a.key->setItemData(0, tr("Sweep the x key alone, drawn as one row"), Qt::ToolTipRole);
  }
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.type != KeyType::kNumber && k.type != KeyType::kInteger) continue;
    QString text = qstr(k.path);
    if (!k.unit.empty()) text += QStringLiteral(" [%1]").arg(qstr(k.unit));
    a.key->addItem(text, qstr(k.path));
    a.key->setItemData(
        a.key->count() - 1,
        QStringLiteral("%1\nrange %2").arg(qstr(k.doc), QString::fromStdString(key_range_text(k))),
        Qt::ToolTipRole);
  }
  a.key->setCurrentIndex(a.key->findData(QLatin1String(key)));
  form->addRow(tr("key"), a.key);
  const auto field = [&](const char* suffix, const char* text) {
    auto* e = new QLineEdit(QLatin1String(text), box);
    e->setObjectName(prefix + QLatin1String(suffix));
    return e;
  };
  a.from = field(".from", from);
  a.to = field(".to", to);
  a.n = field(".n", n);
  a.n->setToolTip(tr("values from FROM to TO, both included (at least 2)"));
  form->addRow(tr("from"), a.from);
  form->addRow(tr("to"), a.to);
  form->addRow(tr("N"), a.n);
  // A key chosen offers its slider's range (a starting point to type over).
  connect(a.key, &QComboBox::activated, this, [a] {
    const ScenarioKey* k = find_scenario_key(a.key->currentData().toString().toStdString());
    for (QLineEdit* e : {a.from, a.to, a.n}) e->setEnabled(k != nullptr);
    if (k == nullptr || !k->has_slider()) return;
    a.from->setText(QString::fromStdString(sweep::number_text(k->slider.lo)));
    a.to->setText(QString::fromStdString(sweep::number_text(k->slider.hi)));
  });
  return a;
}

void SweepTab::run() {
  if (job_ && !job_->finished()) return;
  const auto axis_text = [](const Axis& a) {
    return (a.key->currentData().toString() + u'=' + a.from->text().trimmed() + u':' +
            a.to->text().trimmed() + u':' + a.n->text().trimmed())
        .toStdString();
  };
  const Scenario& base = model_.scenario();
  std::unique_ptr<workbench::SweepJob> job;
  try {
    std::vector<std::string> grid{axis_text(x_)};
    if (!y_.key->currentData().toString().isEmpty()) grid.push_back(axis_text(y_));
    // Each axis alone first, so that a refusal says which field is wrong.
    for (std::size_t k = 0; k < grid.size(); ++k) {
      try {
        sweep::parse_grid_axis(grid[k]);
      } catch (const sweep::SpecError& e) {
        throw sweep::SpecError((k == 0 ? "x axis: " : "y axis: ") + std::string(e.what()));
      }
    }
    sweep::SweepSpec spec = sweep::make_spec(grid, {}, 0, 1, sweep::kDefaultMaxPoints);
    for (const sweep::GridAxis& a : spec.grid) {
      if (a.n < 2) {
        throw sweep::SpecError("'" + std::string(a.key->path) +
                               "': N must be at least 2 to draw a map");
      }
    }
    const std::string chosen = metric_->currentText().toStdString();
    sweep::check_metrics({chosen}, base);
    // Every metric the scenario has: choosing another one afterwards redraws without a rerun.
    sweep::Sweep sw = sweep::make_sweep(
        base, std::move(spec), possible_metrics(base),
        {{"file", model_.document().study().name}, {"variant", model_.document().variant()}});
    job = std::make_unique<workbench::SweepJob>(std::move(sw), sweep_threads());
  } catch (const sweep::SpecError& e) {
    showMessage(tr("Sweep not started: %1").arg(QString::fromUtf8(e.what())), true);
    return;
  }
  job_ = std::move(job);
  points_.assign(job_->sweep().spec.points(), std::nullopt);
  const sweep::SweepSpec& spec = job_->sweep().spec;
  const bool two = spec.grid.size() == 2;
  map_->data()->setSize(static_cast<int>(spec.grid[0].n), static_cast<int>(rows()));
  // One key: a single row, one cell high around y = 0.
  map_->data()->setRange(QCPRange(spec.grid[0].from, spec.grid[0].to),
                         two ? QCPRange(spec.grid[1].from, spec.grid[1].to) : QCPRange(-0.5, 0.5));
  map_->data()->fill(std::numeric_limits<double>::quiet_NaN());
  plot_->xAxis->setLabel(key_label(*spec.grid[0].key));
  plot_->yAxis->setLabel(two ? key_label(*spec.grid[1].key) : tr("(one key)"));
  progress_->setRange(0, static_cast<int>(points_.size()));
  progress_->setValue(0);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  export_->setEnabled(false);
  showMessage(tr("Sweeping %1 points on %2 threads…").arg(points_.size()).arg(sweep_threads()),
              false);
  draw();
  poll_timer_.start();
}

void SweepTab::poll() {
  // Read first: once finished, every point and the progress are in when taken below.
  const bool finished = job_->finished();
  for (workbench::SweepPoint& p : job_->take_finished()) {
    const std::size_t i = p.index;
    points_[i] = std::move(p);
  }
  const sweep::Progress p = job_->progress();
  progress_->setValue(static_cast<int>(p.done));
  counts_->setText(tr("%1 refused, %2 diverged").arg(p.invalid).arg(p.diverged));
  draw();
  if (!finished) return;
  poll_timer_.stop();
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  export_->setEnabled(true);
  showMessage(job_->cancelled()
                  ? tr("Sweep cancelled: %1 of %2 points ran").arg(p.done).arg(p.total)
                  : tr("Sweep done: %1 points, %2 refused, %3 diverged")
                        .arg(p.done)
                        .arg(p.invalid)
                        .arg(p.diverged),
              false);
}

void SweepTab::draw() {
  if (!job_) return;
  const sweep::Sweep& sw = job_->sweep();
  const auto m = std::ranges::find(sw.metrics, metric_->currentText().toStdString());
  const bool shown = m != sw.metrics.end();
  const std::size_t metric = static_cast<std::size_t>(m - sw.metrics.begin());
  const std::size_t ny = rows();
  QVector<double> ix, iy, dx, dy;
  // The scale spans the metric's values (rescaleDataRange would start from cell 0, NaN if refused).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int kx = static_cast<int>(i / ny), ky = static_cast<int>(i % ny);
    double v = std::numeric_limits<double>::quiet_NaN();
    if (const auto& p = points_[i]) {
      if (p->status == workbench::PointStatus::kOk && shown) v = p->metrics[metric];
      const double y = p->values.size() > 1 ? p->values[1] : 0.0;
      if (p->status == workbench::PointStatus::kInvalid) ix << p->values[0], iy << y;
      if (p->status == workbench::PointStatus::kDiverged) dx << p->values[0], dy << y;
    }
    map_->data()->setCell(kx, ky, v);
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  invalid_->setData(ix, iy, true);
  diverged_->setData(dx, dy, true);
  if (lo <= hi) map_->setDataRange(lo < hi ? QCPRange(lo, hi) : QCPRange(lo - 0.5, hi + 0.5));
  scale_->axis()->setLabel(
      shown ? metric_->currentText()
            : tr("%1 (not in this sweep: Run again)").arg(metric_->currentText()));
  // Whole cells: the axes reach half a cell beyond the first and last values.
  const auto fit = [](QCPAxis* axis, const sweep::GridAxis& grid) {
    const double half = 0.5 * std::abs(grid.to - grid.from) / static_cast<double>(grid.n - 1);
    axis->setRange(std::min(grid.from, grid.to) - half, std::max(grid.from, grid.to) + half);
  };
  fit(plot_->xAxis, sw.spec.grid[0]);
  if (sw.spec.grid.size() == 2) {
    fit(plot_->yAxis, sw.spec.grid[1]);
  } else {
    plot_->yAxis->setRange(-0.5, 0.5);
  }
  plot_->replot();
}

std::size_t SweepTab::rows() const {
  const sweep::SweepSpec& spec = job_->sweep().spec;
  return spec.grid.size() == 2 ? spec.grid[1].n : 1;
}

const workbench::SweepPoint* SweepTab::pointAt(const QPoint& pixel) const {
  if (!job_ || points_.empty()) return nullptr;
  const double x = plot_->xAxis->pixelToCoord(pixel.x());
  const double y = plot_->yAxis->pixelToCoord(pixel.y());
  int kx = 0, ky = 0;
  map_->data()->coordToCell(x, y, &kx, &ky);
  const std::size_t ny = rows();
  if (kx < 0 || ky < 0 || static_cast<std::size_t>(kx) >= points_.size() / ny ||
      static_cast<std::size_t>(ky) >= ny) {
    return nullptr;
  }
  const auto& p = points_[static_cast<std::size_t>(kx) * ny + static_cast<std::size_t>(ky)];
  return p ? &*p : nullptr;
}

QString SweepTab::pointText(const workbench::SweepPoint& p) const {
  const sweep::Sweep& sw = job_->sweep();
  QStringList lines;
  lines << tr("point %1").arg(p.index);
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    const ScenarioKey& key = *sw.spec.grid[k].key;
    lines << QStringLiteral("%1 = %2 %3")
                 .arg(qstr(key.path), QString::fromStdString(sweep::number_text(p.values[k])),
                      qstr(key.unit))
                 .trimmed();
  }
  for (std::size_t m = 0; m < p.result.metrics.size(); ++m) {
    lines << QStringLiteral("%1 = %2").arg(QString::fromStdString(sw.metrics[m]),
                                           QString::fromStdString(p.result.metrics[m]));
  }
  lines << tr("status: %1").arg(QString::fromStdString(p.result.status));
  return lines.join(u'\n');
}

void SweepTab::hover(QMouseEvent* event) {
  const workbench::SweepPoint* p = pointAt(event->pos());
  if (p == nullptr) return;
  const QString text = pointText(*p);
  readout_->setText(text);
  QToolTip::showText(event->globalPosition().toPoint(), text, plot_);
}

void SweepTab::click(QMouseEvent* event) {
  const workbench::SweepPoint* p = pointAt(event->pos());
  if (p == nullptr) return;
  const sweep::SweepSpec& spec = job_->sweep().spec;
  std::vector<const ScenarioKey*> keys;
  QStringList what;
  bool restart = false;
  for (std::size_t k = 0; k < p->values.size(); ++k) {
    keys.push_back(spec.grid[k].key);
    restart = restart || spec.grid[k].key->restarts_run;
    what << QStringLiteral("%1 = %2").arg(qstr(spec.grid[k].key->path),
                                          QString::fromStdString(sweep::number_text(p->values[k])));
  }
  const std::vector<double> values = p->values;
  const workbench::EditResult r = model_.apply_edit({what.join(QStringLiteral(", ")).toStdString(),
                                                     [keys, values](Scenario& s) {
                                                       for (std::size_t k = 0; k < keys.size(); ++k)
                                                         keys[k]->set(s, values[k]);
                                                     },
                                                     restart});
  if (!r.applied) {
    showMessage(tr("Point %1 not applied: %2").arg(p->index).arg(QString::fromStdString(r.why)),
                true);
    return;
  }
  showMessage(tr("Applied point %1 to the live scenario: %2")
                  .arg(p->index)
                  .arg(what.join(QStringLiteral(", "))),
              false);
  emit showLive();
}

bool SweepTab::exportCsv(const QString& path) {
  if (!job_) {
    showMessage(tr("Nothing to export: run a sweep first"), true);
    return false;
  }
  QSaveFile file(path);
  const QByteArray bytes = QByteArray::fromStdString(job_->csv_text());
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    showMessage(tr("Could not write %1: %2").arg(path, file.errorString()), true);
    return false;
  }
  showMessage(tr("Exported the sweep to %1").arg(path), false);
  return true;
}

void SweepTab::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: %1").arg(QLatin1String(kRed)) : QString());
  if (!text.isEmpty()) emit message(text, error);
}

}  // namespace vsa::widgets
