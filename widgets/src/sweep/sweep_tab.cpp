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
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <thread>

#include "vsa/core/keys.hpp"
#include "vsa/core/sweep_metrics.hpp"
#include "vsa/core/sweep_spec.hpp"
#include "vsa/widgets/sweep/sample_scatter.hpp"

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

// A number as a user reads it: 4 significant digits and the unit ("36.67 N·m·s/rad").
QString rounded(double v, std::string_view unit) {
  const QString text = QString::number(v, 'g', 4);
  return unit.empty() ? text : QStringLiteral("%1 %2").arg(text, qstr(unit));
}

std::string_view metric_unit(std::string_view name) {
  for (const sweep::Metric& m : sweep::metric_table()) {
    if (m.name == name) return m.unit;
  }
  return {};
}

// The swept keys in the order of SweepSpec::values(): grid axes, then random axes.
std::vector<const ScenarioKey*> swept_keys(const sweep::SweepSpec& spec) {
  std::vector<const ScenarioKey*> keys;
  for (const sweep::GridAxis& a : spec.grid) keys.push_back(a.key);
  for (const sweep::RandomAxis& a : spec.random) keys.push_back(a.key);
  return keys;
}

// [lo, hi] with 5 % room each side, so that no disc is cut by the axis rect; ±0.5 for one value.
QCPRange padded(double lo, double hi) {
  const double room = lo < hi ? 0.05 * (hi - lo) : 0.5;
  return {lo - room, hi + room};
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
  scatter_ = new SampleScatter(plot_->xAxis, plot_->yAxis, scale_);
  scatter_->setObjectName(QStringLiteral("sweep.scatter"));
  scatter_->setName(tr("sample"));
  scatter_->removeFromLegend();
  auto* margins = new QCPMarginGroup(plot_);
  plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  scale_->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
  invalid_ = add_marks(plot_, tr("refused (invalid)"), QCPScatterStyle::ssCross);
  invalid_->setObjectName(QStringLiteral("sweep.invalid"));
  diverged_ = add_marks(plot_, tr("diverged or failed"), QCPScatterStyle::ssCircle);
  diverged_->setObjectName(QStringLiteral("sweep.diverged"));
  plot_->legend->setVisible(true);
  // The legend in a row of its own below the axis rect: inset, it covered cells and samples.
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  plot_->plotLayout()->addElement(1, 0, plot_->legend);
  plot_->plotLayout()->setRowStretchFactor(1, 0.001);
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setBorderPen(Qt::NoPen);

  auto* side = new QWidget(this);
  side->setMaximumWidth(300);
  auto* side_layout = new QVBoxLayout(side);
  auto* mode_form = new QFormLayout;
  mode_ = new QComboBox(side);
  mode_->setObjectName(QStringLiteral("sweep.mode"));
  mode_->addItem(tr("Grid"), QStringLiteral("grid"));
  mode_->addItem(tr("Monte Carlo"), QStringLiteral("mc"));
  mode_->setToolTip(
      tr("Grid: FROM to TO in N steps per key; Monte Carlo: samples drawn from a "
         "distribution per key"));
  mode_form->addRow(tr("mode"), mode_);
  side_layout->addLayout(mode_form);
  x_ = addAxis(tr("x axis"), "sweep.x", "controller.kp1", "1000", "2000", "5", false);
  y_ = addAxis(tr("y axis"), "sweep.y", "controller.eta1", "0", "0.4", "5", true);
  for (const Axis* a : {&x_, &y_}) side_layout->addWidget(a->key->parentWidget());
  samples_box_ = new QGroupBox(tr("Monte Carlo"), side);
  auto* samples_form = new QFormLayout(samples_box_);
  samples_ = new QLineEdit(QStringLiteral("200"), samples_box_);
  samples_->setObjectName(QStringLiteral("sweep.samples"));
  seed_ = new QLineEdit(QStringLiteral("1"), samples_box_);
  seed_->setObjectName(QStringLiteral("sweep.seed"));
  seed_->setToolTip(tr("The same seed draws the same samples (as vsa-sim sweep --seed)"));
  samples_form->addRow(tr("samples"), samples_);
  samples_form->addRow(tr("seed"), seed_);
  side_layout->addWidget(samples_box_);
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
  summary_ = new QLabel(side);
  summary_->setObjectName(QStringLiteral("sweep.summary"));
  summary_->setWordWrap(true);
  side_layout->addWidget(summary_);
  readout_ = new QLabel(
      tr("Hover a cell or a sample to read it; click it to run it in the Live tab"), side);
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
  connect(mode_, &QComboBox::currentIndexChanged, this, &SweepTab::showMode);
  showMode();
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
  a.distribution = new QComboBox(box);
  a.distribution->setObjectName(prefix + QStringLiteral(".distribution"));
  a.distribution->addItem(tr("normal"), QStringLiteral("normal"));
  a.distribution->addItem(tr("uniform"), QStringLiteral("uniform"));
  a.a = field(".a", "");
  a.b = field(".b", "");
  form->addRow(tr("distribution"), a.distribution);
  form->addRow(tr("mean"), a.a);
  form->addRow(tr("SD"), a.b);
  a.form = form;
  // The range of the key's slider as a starting point: uniform over it, or normal about its
  // middle with the range as ±3 SD.
  const auto offer = [a] {
    const ScenarioKey* k = find_scenario_key(a.key->currentData().toString().toStdString());
    const bool normal = a.distribution->currentData().toString() == QLatin1String("normal");
    qobject_cast<QLabel*>(a.form->labelForField(a.a))->setText(normal ? tr("mean") : tr("lo"));
    qobject_cast<QLabel*>(a.form->labelForField(a.b))->setText(normal ? tr("SD") : tr("hi"));
    if (k == nullptr || !k->has_slider()) return;
    const double lo = k->slider.lo, hi = k->slider.hi;
    a.a->setText(QString::fromStdString(sweep::number_text(normal ? (lo + hi) / 2 : lo)));
    a.b->setText(QString::fromStdString(sweep::number_text(normal ? (hi - lo) / 6 : hi)));
  };
  offer();
  connect(a.distribution, &QComboBox::activated, this, offer);
  // A key chosen offers its slider's range (a starting point to type over).
  connect(a.key, &QComboBox::activated, this, [a] {
    const ScenarioKey* k = find_scenario_key(a.key->currentData().toString().toStdString());
    for (QLineEdit* e : {a.from, a.to, a.n, a.a, a.b}) e->setEnabled(k != nullptr);
    if (k == nullptr || !k->has_slider()) return;
    a.from->setText(QString::fromStdString(sweep::number_text(k->slider.lo)));
    a.to->setText(QString::fromStdString(sweep::number_text(k->slider.hi)));
  });
  connect(a.key, &QComboBox::activated, this, offer);
  return a;
}

bool SweepTab::monteCarlo() const {
  return mode_->currentData().toString() == QLatin1String("mc");
}

void SweepTab::showMode() {
  const bool mc = monteCarlo();
  for (const Axis* a : {&x_, &y_}) {
    for (QWidget* grid : std::initializer_list<QWidget*>{a->from, a->to, a->n}) {
      a->form->setRowVisible(grid, !mc);
    }
    for (QWidget* random : std::initializer_list<QWidget*>{a->distribution, a->a, a->b}) {
      a->form->setRowVisible(random, mc);
    }
  }
  samples_box_->setVisible(mc);
}

void SweepTab::run() {
  if (job_ && !job_->finished()) return;
  const bool mc = monteCarlo();
  // The CLI's --grid KEY=FROM:TO:N or --random KEY=DIST:A:B text of an axis.
  const auto axis_text = [mc](const Axis& a) {
    const QString key = a.key->currentData().toString() + u'=';
    if (mc) {
      return (key + a.distribution->currentData().toString() + u':' + a.a->text().trimmed() + u':' +
              a.b->text().trimmed())
          .toStdString();
    }
    return (key + a.from->text().trimmed() + u':' + a.to->text().trimmed() + u':' +
            a.n->text().trimmed())
        .toStdString();
  };
  const Scenario& base = model_.scenario();
  std::unique_ptr<workbench::SweepJob> job;
  try {
    std::vector<std::string> axes{axis_text(x_)};
    if (!y_.key->currentData().toString().isEmpty()) axes.push_back(axis_text(y_));
    // Each axis alone first, so that a refusal says which field is wrong.
    for (std::size_t k = 0; k < axes.size(); ++k) {
      try {
        if (mc) {
          sweep::parse_random_axis(axes[k]);
        } else {
          sweep::parse_grid_axis(axes[k]);
        }
      } catch (const sweep::SpecError& e) {
        throw sweep::SpecError((k == 0 ? "x axis: " : "y axis: ") + std::string(e.what()));
      }
    }
    // The sample count and the seed: whole numbers, anything else refused naming the field.
    const auto count = [](const QLineEdit* e, const char* what) {
      bool ok = false;
      const qulonglong v = e->text().trimmed().toULongLong(&ok);
      if (!ok) {
        throw sweep::SpecError(std::string(what) + ": '" + e->text().toStdString() +
                               "' is not a whole number");
      }
      return static_cast<std::uint64_t>(v);
    };
    sweep::SweepSpec spec = mc ? sweep::make_spec({}, axes, count(samples_, "samples"),
                                                  count(seed_, "seed"), sweep::kDefaultMaxPoints)
                               : sweep::make_spec(axes, {}, 0, 1, sweep::kDefaultMaxPoints);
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
  map_->setVisible(!mc);
  scatter_->setVisible(mc);
  scatter_->setSamples({});
  if (mc) {
    // Every sample's values are drawn before the first point runs: the axes hold them all from
    // the start and stay put while the discs come in (fitting the points done so far rescaled
    // the axes at every poll, the discs jumping under the user's pointer).
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::vector<double> v = spec.values(i);
      x_lo = std::min(x_lo, v[0]), x_hi = std::max(x_hi, v[0]);
      if (v.size() > 1) y_lo = std::min(y_lo, v[1]), y_hi = std::max(y_hi, v[1]);
    }
    const QCPRange x = padded(x_lo, x_hi), y = padded(y_lo, y_hi);
    mc_x_ = {x.lower, x.upper};
    mc_y_ = spec.random.size() == 2 ? std::pair{y.lower, y.upper} : std::pair{-0.5, 0.5};
  }
  if (!mc) {
    map_->data()->setSize(static_cast<int>(spec.grid[0].n), static_cast<int>(rows()));
    // One key: a single row, one cell high around y = 0.
    map_->data()->setRange(
        QCPRange(spec.grid[0].from, spec.grid[0].to),
        spec.grid.size() == 2 ? QCPRange(spec.grid[1].from, spec.grid[1].to) : QCPRange(-0.5, 0.5));
    map_->data()->fill(std::numeric_limits<double>::quiet_NaN());
  }
  const std::vector<const ScenarioKey*> keys = swept_keys(spec);
  plot_->xAxis->setLabel(key_label(*keys[0]));
  plot_->yAxis->setLabel(keys.size() == 2 ? key_label(*keys[1]) : tr("(one key)"));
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
  const bool mc = sw.spec.grid.empty();
  QVector<double> ix, iy, dx, dy;
  std::vector<SampleScatter::Sample> samples;
  // The scale spans the metric's values (rescaleDataRange would start from cell 0, NaN if refused).
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    double v = std::numeric_limits<double>::quiet_NaN();
    if (const auto& p = points_[i]) {
      if (p->status == workbench::PointStatus::kOk && shown) v = p->metrics[metric];
      const double y = p->values.size() > 1 ? p->values[1] : 0.0;
      if (p->status == workbench::PointStatus::kInvalid) ix << p->values[0], iy << y;
      if (p->status == workbench::PointStatus::kDiverged) dx << p->values[0], dy << y;
      if (mc) samples.push_back({i, p->values[0], y, v});
    }
    if (!mc) map_->data()->setCell(static_cast<int>(i / rows()), static_cast<int>(i % rows()), v);
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  invalid_->setData(ix, iy, true);
  diverged_->setData(dx, dy, true);
  if (lo <= hi) scale_->setDataRange(lo < hi ? QCPRange(lo, hi) : QCPRange(lo - 0.5, hi + 0.5));
  drawSummary(metric, shown);
  scale_->axis()->setLabel(
      shown ? metric_->currentText()
            : tr("%1 (not in this sweep: Run again)").arg(metric_->currentText()));
  // Whole cells: the axes reach half a cell beyond the first and last values.
  const auto fit = [](QCPAxis* axis, const sweep::GridAxis& grid) {
    const double half = 0.5 * std::abs(grid.to - grid.from) / static_cast<double>(grid.n - 1);
    axis->setRange(std::min(grid.from, grid.to) - half, std::max(grid.from, grid.to) + half);
  };
  if (mc) {
    scatter_->setSamples(std::move(samples));
    plot_->xAxis->setRange(mc_x_.first, mc_x_.second);
    plot_->yAxis->setRange(mc_y_.first, mc_y_.second);
  } else {
    fit(plot_->xAxis, sw.spec.grid[0]);
    if (sw.spec.grid.size() == 2) {
      fit(plot_->yAxis, sw.spec.grid[1]);
    } else {
      plot_->yAxis->setRange(-0.5, 0.5);
    }
  }
  plot_->replot();
}

void SweepTab::drawSummary(std::size_t metric, bool shown) {
  std::size_t ran = 0, ok = 0, invalid = 0, diverged = 0;
  double sum = 0.0, sum2 = 0.0;
  for (const auto& p : points_) {
    if (!p) continue;
    ++ran;
    invalid += p->status == workbench::PointStatus::kInvalid;
    diverged += p->status == workbench::PointStatus::kDiverged;
    if (p->status != workbench::PointStatus::kOk || !shown) continue;
    const double v = p->metrics[metric];
    if (!std::isfinite(v)) continue;
    ++ok, sum += v, sum2 += v * v;
  }
  if (ran == 0) {
    summary_->clear();
    return;
  }
  const std::string name = metric_->currentText().toStdString();
  const std::string_view unit = metric_unit(name);
  const auto pct = [ran](std::size_t n) {
    return QString::number(100.0 * static_cast<double>(n) / static_cast<double>(ran), 'g', 3);
  };
  QString text = tr("%1 of %2 points: %3 % refused, %4 % diverged")
                     .arg(ran)
                     .arg(points_.size())
                     .arg(pct(invalid), pct(diverged));
  if (ok > 0) {
    const double n = static_cast<double>(ok), mean = sum / n;
    // The sample SD (n − 1); one point has none.
    const double sd = ok > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : 0.0;
    text += tr("; %1 over %2 ok points: mean %3, SD %4")
                .arg(qstr(name))
                .arg(ok)
                .arg(rounded(mean, unit), rounded(sd, unit));
  }
  summary_->setText(text);
}

std::size_t SweepTab::rows() const {
  const sweep::SweepSpec& spec = job_->sweep().spec;
  return spec.grid.size() == 2 ? spec.grid[1].n : 1;
}

const workbench::SweepPoint* SweepTab::pointAt(const QPoint& pixel) const {
  if (!job_ || points_.empty()) return nullptr;
  if (job_->sweep().spec.grid.empty()) {
    const SampleScatter::Sample* s = scatter_->sampleAt(pixel);
    return s == nullptr ? nullptr : &*points_[s->point];
  }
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
  const std::vector<const ScenarioKey*> keys = swept_keys(sw.spec);
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    lines << QStringLiteral("%1 = %2").arg(qstr(keys[k]->path),
                                           rounded(p.values[k], keys[k]->unit));
  }
  for (std::size_t m = 0; m < p.result.metrics.size(); ++m) {
    const std::string_view unit = metric_unit(sw.metrics[m]);
    // A flag (no unit) reads true or false, as the CSV has it.
    const QString value =
        unit.empty() ? QString::fromStdString(p.result.metrics[m]) : rounded(p.metrics[m], unit);
    lines << QStringLiteral("%1 = %2").arg(QString::fromStdString(sw.metrics[m]), value);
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
  const std::vector<const ScenarioKey*> keys = swept_keys(job_->sweep().spec);
  QStringList what;
  bool restart = false;
  for (std::size_t k = 0; k < p->values.size(); ++k) {
    restart = restart || keys[k]->restarts_run;
    what << QStringLiteral("%1 = %2").arg(qstr(keys[k]->path),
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
