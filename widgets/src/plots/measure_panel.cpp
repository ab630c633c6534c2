#include "vsa/widgets/plots/measure_panel.hpp"

#include <qcustomplot.h>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vsa/core/measure.hpp"

namespace vsa::widgets {

namespace {

// The table's columns after the trace's name, in the order of the copied text.
const char* const kColumns[] = {"Δy = y(B) − y(A)", "min", "max", "mean", "RMS", "p-p", "samples"};
constexpr int kValueColumns = static_cast<int>(std::size(kColumns));

constexpr measure::Window kWindows[] = {measure::Window::kHann, measure::Window::kHamming,
                                        measure::Window::kBlackmanHarris, measure::Window::kFlatTop,
                                        measure::Window::kRectangular};

QString seconds(double t_s) {
  return QStringLiteral("%1 s").arg(t_s, 0, 'g', 6);
}

// A frequency with the decimals its bin spacing resolves (and one more).
QString hertz(double f_hz, double resolution_hz) {
  const int decimals =
      resolution_hz > 0.0 ? std::max(0, static_cast<int>(std::ceil(-std::log10(resolution_hz))) + 1)
                          : 3;
  return QStringLiteral("%1 Hz").arg(f_hz, 0, 'f', decimals);
}

// A cell's text, and its full value (for Copy) when `full` is valid. The cell's item is kept
// from one measurement to the next: a drag re-measures every frame, and new items relayout the
// table.
void set_cell(QTableWidget& table, int row, int column, const QString& text, const QVariant& full) {
  QTableWidgetItem* item = table.item(row, column);
  if (item == nullptr) {
    item = new QTableWidgetItem;
    if (column > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table.setItem(row, column, item);
  }
  item->setText(text);
  item->setData(Qt::UserRole, full);
}

}  // namespace

MeasurePanel::MeasurePanel(QWidget* parent)
    : QWidget(parent),
      readout_(new QLabel(this)),
      table_(new QTableWidget(this)),
      trace_(new QComboBox(this)),
      scaling_(new QComboBox(this)),
      window_(new QComboBox(this)),
      segments_(new QSpinBox(this)),
      from_hz_(new QDoubleSpinBox(this)),
      peak_(new QLabel(this)),
      spectrum_(new QCustomPlot(this)) {
  setObjectName(QStringLiteral("measure.panel"));
  readout_->setObjectName(QStringLiteral("measure.readout"));
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_->setObjectName(QStringLiteral("measure.table"));
  table_->setColumnCount(1 + kValueColumns);
  QStringList header{tr("Trace")};
  for (const char* c : kColumns) header << QString::fromUtf8(c);
  table_->setHorizontalHeaderLabels(header);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);  // rows: one line
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  auto* copy_button = new QPushButton(tr("Copy"), this);
  copy_button->setObjectName(QStringLiteral("measure.copy"));
  copy_button->setToolTip(tr("The table as tab-separated text, for a spreadsheet (Ctrl+C)"));
  connect(copy_button, &QPushButton::clicked, this, &MeasurePanel::copy);
  auto* copy_key = new QShortcut(QKeySequence::Copy, this);
  copy_key->setContext(Qt::WidgetWithChildrenShortcut);
  connect(copy_key, &QShortcut::activated, this, &MeasurePanel::copy);

  trace_->setObjectName(QStringLiteral("spectrum.trace"));
  trace_->setToolTip(tr("The trace whose spectrum is shown (or select its row in the table)"));
  trace_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  scaling_->setObjectName(QStringLiteral("spectrum.scaling"));
  scaling_->addItem(tr("Amplitude"), static_cast<int>(measure::Scaling::kAmplitude));
  scaling_->addItem(tr("PSD"), static_cast<int>(measure::Scaling::kPsd));
  window_->setObjectName(QStringLiteral("spectrum.window"));
  for (measure::Window w : kWindows) {
    window_->addItem(QString::fromUtf8(measure::to_string(w).data()), static_cast<int>(w));
  }
  segments_->setObjectName(QStringLiteral("spectrum.segments"));
  segments_->setRange(1, 64);
  segments_->setPrefix(tr("Welch segments: "));
  segments_->setToolTip(tr("Segments of the window, 50 % overlapping, whose powers are averaged"));
  from_hz_->setObjectName(QStringLiteral("spectrum.from"));
  from_hz_->setRange(0.0, 1e6);
  from_hz_->setDecimals(1);
  from_hz_->setPrefix(tr("peak ≥ "));
  from_hz_->setSuffix(tr(" Hz"));
  from_hz_->setToolTip(
      tr("The peak is searched from here up: above the reference's own few hertz the peak of "
         "T_pm is its chattering"));
  peak_->setObjectName(QStringLiteral("spectrum.peak"));
  peak_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  spectrum_->setObjectName(QStringLiteral("spectrum.plot"));
  spectrum_->setMinimumSize(320, 180);
  spectrum_->setBackground(palette().color(QPalette::Base));
  for (QCPAxis* axis : {spectrum_->xAxis, spectrum_->yAxis}) {
    axis->setScaleType(QCPAxis::stLogarithmic);
    axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  }
  spectrum_->xAxis->setLabel(tr("f [Hz]"));
  curve_ = spectrum_->addGraph();
  curve_->setPen(QPen(QColor(31, 119, 180), 0));
  peak_mark_ = spectrum_->addGraph();
  peak_mark_->setLineStyle(QCPGraph::lsNone);
  peak_mark_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(QColor(214, 96, 0), 2), Qt::NoBrush, 9));

  // The cursors' read-out and Copy above two pages, so that Δt shows with either; the pages
  // share the width below the plots.
  auto* spectrum_page = new QWidget(this);
  auto* spectrum_layout = new QVBoxLayout(spectrum_page);
  spectrum_layout->setContentsMargins(0, 0, 0, 0);
  auto* controls = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{trace_, scaling_, window_, segments_, from_hz_})
    controls->addWidget(w);
  controls->addStretch(1);
  spectrum_layout->addLayout(controls);
  spectrum_layout->addWidget(spectrum_, 1);
  spectrum_layout->addWidget(peak_);
  auto* pages = new QTabWidget(this);
  pages->setObjectName(QStringLiteral("measure.pages"));
  pages->addTab(table_, tr("Statistics"));
  pages->addTab(spectrum_page, tr("Spectrum"));
  auto* top = new QHBoxLayout;
  top->addWidget(readout_, 1);
  top->addWidget(copy_button);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(top);
  layout->addWidget(pages, 1);

  pending_.setSingleShot(true);
  connect(&pending_, &QTimer::timeout, this, &MeasurePanel::refresh);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const int row = table_->currentRow();
    if (row >= 0 && row < trace_->count()) trace_->setCurrentIndex(row);
  });
  for (QComboBox* box : {trace_, scaling_, window_}) {
    connect(box, &QComboBox::currentIndexChanged, this, &MeasurePanel::measureSpectrum);
  }
  connect(segments_, &QSpinBox::valueChanged, this, &MeasurePanel::measureSpectrum);
  connect(from_hz_, &QDoubleSpinBox::valueChanged, this, &MeasurePanel::measureSpectrum);
  refresh();
}

void MeasurePanel::setView(PlotView* view) {
  if (view_ != nullptr) disconnect(view_, nullptr, this, nullptr);
  view_ = view;
  if (view_ != nullptr) {
    connect(view_, &PlotView::measureCursorsChanged, this, [this] { scheduleRefresh(); });
    connect(view_, &QObject::destroyed, this, [this] { setView(nullptr); });
  }
  refresh();
}

void MeasurePanel::scheduleRefresh(int delay_ms) {
  if (!pending_.isActive()) pending_.start(delay_ms);
}

void MeasurePanel::refresh() {
  pending_.stop();
  if (view_ == nullptr || !view_->measuring()) {
    readout_->setText(tr("Measure works on the Live and Study tabs."));
    traces_.clear();
    table_->setRowCount(0);
    trace_->clear();
    measureSpectrum();
    return;
  }
  const double a = view_->measureCursor(0), b = view_->measureCursor(1);
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double dt = hi - lo;
  readout_->setText(
      tr("%1A = %2   %3B = %4   Δt = %5   1/Δt = %6")
          .arg(view_->selectedCursor() == 0 ? QStringLiteral("▸") : QString())
          .arg(seconds(a))
          .arg(view_->selectedCursor() == 1 ? QStringLiteral("▸") : QString())
          .arg(seconds(b))
          .arg(seconds(dt))
          .arg(dt > 0.0 ? QStringLiteral("%1 Hz").arg(1.0 / dt, 0, 'g', 6) : QStringLiteral("—")));

  traces_ = view_->measurableTraces();
  table_->setRowCount(static_cast<int>(traces_.size()));
  QStringList names;
  std::vector<double> t, y;
  for (std::size_t i = 0; i < traces_.size(); ++i) {
    const PlotView::TraceRef& ref = traces_[i];
    const int row = static_cast<int>(i);
    const QString name =
        ref.unit.isEmpty() ? ref.name : QStringLiteral("%1 [%2]").arg(ref.name, ref.unit);
    names << name;
    set_cell(*table_, row, 0, name, QVariant());
    view_->rawWindow(ref, lo, hi, t, y);
    if (y.empty()) {
      for (int c = 1; c <= kValueColumns; ++c) set_cell(*table_, row, c, QString(), QVariant());
      continue;
    }
    const measure::WindowStats s = measure::window_stats(t, y, lo, hi);
    // The samples nearest each cursor inside the window: B's minus A's, whichever is later.
    const double dy = b >= a ? y.back() - y.front() : y.front() - y.back();
    const double values[] = {dy, s.min, s.max, s.mean, s.rms, s.peak_to_peak};
    for (int c = 0; c < kValueColumns - 1; ++c) {
      set_cell(*table_, row, 1 + c, QString::number(values[c], 'g', 6), values[c]);
    }
    set_cell(*table_, row, kValueColumns, QString::number(s.count),
             static_cast<qulonglong>(s.count));
  }
  // The spectrum's trace stays the one chosen while the rows are the same traces.
  QStringList shown;
  for (int i = 0; i < trace_->count(); ++i) shown << trace_->itemText(i);
  if (shown != names) {
    const QString chosen = trace_->currentText();
    const QSignalBlocker quiet(trace_);
    trace_->clear();
    trace_->addItems(names);
    // First the position motor's torque: its spectrum is the one that puts a number on buffeting.
    const auto torque = std::find_if(traces_.begin(), traces_.end(), [](const auto& ref) {
      return ref.sample_column == QStringLiteral("T_pm");
    });
    const int first = torque != traces_.end() ? static_cast<int>(torque - traces_.begin()) : 0;
    const int kept = static_cast<int>(names.indexOf(chosen));
    trace_->setCurrentIndex(kept >= 0 ? kept : first);
    table_->resizeColumnsToContents();  // once per set of rows, not at every measurement
  }
  measureSpectrum();
}

void MeasurePanel::measureSpectrum() {
  curve_->data()->clear();
  peak_mark_->data()->clear();
  const int index = trace_->currentIndex();
  if (view_ == nullptr || index < 0 || index >= static_cast<int>(traces_.size())) {
    peak_->setText(tr("Spectrum: no trace between the cursors"));
    spectrum_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const PlotView::TraceRef& ref = traces_[static_cast<std::size_t>(index)];
  const double a = view_->measureCursor(0), b = view_->measureCursor(1);
  std::vector<double> t, y;
  view_->rawWindow(ref, std::min(a, b), std::max(a, b), t, y);
  measure::SpectrumOptions options;
  options.window = static_cast<measure::Window>(window_->currentData().toInt());
  options.scaling = static_cast<measure::Scaling>(scaling_->currentData().toInt());
  options.segments = segments_->value();
  options.peak_from_hz = from_hz_->value();
  const bool psd = options.scaling == measure::Scaling::kPsd;
  spectrum_->yAxis->setLabel(psd ? tr("PSD [(%1)²/Hz]").arg(ref.unit)
                                 : tr("amplitude [%1]").arg(ref.unit));
  try {
    if (t.size() < 2) throw std::invalid_argument("fewer than 2 samples between the cursors");
    // The samples' own period: the runs are sampled at a fixed output step.
    const double dt_s = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    const measure::Spectrum s = measure::spectrum(y, dt_s, options);
    QVector<double> f, v;
    for (std::size_t i = 0; i < s.f_hz.size(); ++i) {
      if (!(s.value[i] > 0.0)) continue;  // a logarithmic axis has no place for 0
      f.append(s.f_hz[i]);
      v.append(s.value[i]);
    }
    curve_->setData(f, v, true);
    peak_mark_->addData(s.peak_hz, s.peak_value);
    spectrum_->rescaleAxes();
    peak_->setText(tr("Peak: %1, %2 %3   (bin %4, %5 × %6 samples, %7)")
                       .arg(hertz(s.peak_hz, s.resolution_hz))
                       .arg(s.peak_value, 0, 'g', 4)
                       .arg(psd ? QStringLiteral("(%1)²/Hz").arg(ref.unit) : ref.unit)
                       .arg(hertz(s.resolution_hz, s.resolution_hz))
                       .arg(s.segments)
                       .arg(s.segment_length)
                       .arg(window_->currentText()));
  } catch (const std::invalid_argument& e) {
    peak_->setText(tr("Spectrum of %1: %2").arg(ref.name, QString::fromUtf8(e.what())));
  }
  spectrum_->replot(QCustomPlot::rpQueuedReplot);
}

QString MeasurePanel::tableText() const {
  QStringList lines;
  QStringList header;
  for (int c = 0; c < table_->columnCount(); ++c) header << table_->horizontalHeaderItem(c)->text();
  lines << header.join(QLatin1Char('\t'));
  for (int row = 0; row < table_->rowCount(); ++row) {
    QStringList cells;
    for (int c = 0; c < table_->columnCount(); ++c) {
      const QTableWidgetItem* item = table_->item(row, c);
      const QVariant full = item != nullptr ? item->data(Qt::UserRole) : QVariant();
      cells << (full.isValid()    ? QString::number(full.toDouble(), 'g', 10)
                : item != nullptr ? item->text()
                                  : QString());
    }
    lines << cells.join(QLatin1Char('\t'));
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

void MeasurePanel::copy() {
  if (pending_.isActive()) refresh();  // what the cursors show now, not a moment ago
  QApplication::clipboard()->setText(tableText());
}

}  // namespace vsa::widgets
