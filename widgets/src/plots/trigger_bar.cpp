#include "vsa/widgets/plots/trigger_bar.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <initializer_list>
#include <iterator>
#include <limits>

#include "vsa/widgets/panels/number_field.hpp"

namespace vsa::widgets {

namespace {

template <class Box>
Box* named(Box* box, const char* name, const QString& tip) {
  box->setObjectName(QString::fromLatin1(name));
  box->setToolTip(tip);
  return box;
}

}  // namespace

TriggerBar::TriggerBar(bool bench_events, QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("trigger.bar"));
  if (bench_events) {
    source_ = named(new QComboBox(this), "trigger.source",
                    tr("A column crossing the level, or the moment the rig is armed, disarmed "
                       "(by the user or a fault) or e-stopped"));
    source_->addItem(tr("level"), static_cast<int>(Source::kLevel));
    source_->addItem(tr("arm"), static_cast<int>(Source::kArm));
    source_->addItem(tr("fault/disarm"), static_cast<int>(Source::kDisarm));
    source_->addItem(tr("e-stop"), static_cast<int>(Source::kEStop));
  }
  column_ = named(new QComboBox(this), "trigger.column", tr("The column whose crossing triggers"));
  for (int i = 0; i < static_cast<int>(std::size(kSampleColumns)); ++i) {
    const SampleColumn& c = kSampleColumns[i];
    if (c.name == "t") continue;  // time always rises: not a signal to trigger on
    column_->addItem(QString::fromUtf8(c.symbol.data(), static_cast<qsizetype>(c.symbol.size())),
                     i);
  }
  column_->setCurrentIndex(column_->findText(QStringLiteral("e1")));
  // Any finite number, "1e-6" too: e1 of a tracking controller is micro-radians.
  level_ =
      named(new NumberField(this), "trigger.level", tr("The level crossed, in the column's unit"));
  edge_ = named(new QComboBox(this), "trigger.edge", tr("Which crossings of the level trigger"));
  edge_->addItem(tr("rising"), static_cast<int>(TriggerEdge::kRising));
  edge_->addItem(tr("falling"), static_cast<int>(TriggerEdge::kFalling));
  edge_->addItem(tr("either"), static_cast<int>(TriggerEdge::kEither));
  mode_ = named(new QComboBox(this), "trigger.mode",
                tr("Single: one capture, then Arm for the next. Normal: every trigger. Auto: as "
                   "normal, and a window without a trigger is shown anyway"));
  mode_->addItem(tr("single"), static_cast<int>(TriggerMode::kSingle));
  mode_->addItem(tr("normal"), static_cast<int>(TriggerMode::kNormal));
  mode_->addItem(tr("auto"), static_cast<int>(TriggerMode::kAuto));
  mode_->setCurrentIndex(1);
  pre_percent_ =
      named(new QSpinBox(this), "trigger.pre", tr("The share of the window before the trigger"));
  pre_percent_->setRange(0, 100);
  pre_percent_->setValue(20);
  pre_percent_->setSuffix(QStringLiteral(" %"));
  window_s_ = named(new QDoubleSpinBox(this), "trigger.window", tr("The capture's length"));
  window_s_->setRange(0.001, 3600.0);
  window_s_->setDecimals(3);
  window_s_->setValue(0.5);
  window_s_->setSuffix(QStringLiteral(" s"));
  run_ = named(new QPushButton(this), "trigger.run", tr("Start watching for the trigger"));
  stop_ = named(new QPushButton(tr("Stop"), this), "trigger.stop",
                tr("Stop triggering: the plot rolls with the run again"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("trigger.status"));
  // The status takes the room left and never widens the plot's column (a small screen's window).
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  // Two rows, what triggers and then how: in one row the controls were wider than the Bench
  // tab's plot column and pushed the main window past a 1500 px screen (2066 px wide).
  // The fields may shrink below their size hints (a spin box's hint fits its whole range): the
  // Bench tab's plot column is narrow, and a level like 2.9e-06 needs no more.
  level_->setMinimumWidth(80);
  window_s_->setMinimumWidth(70);
  if (source_ != nullptr) source_->setMinimumWidth(80);
  auto* rows = new QVBoxLayout(this);
  rows->setContentsMargins(4, 2, 4, 2);
  rows->setSpacing(2);
  auto* what = first_row_ = new QHBoxLayout;
  what->addWidget(new QLabel(tr("Trigger"), this));
  if (source_ != nullptr) what->addWidget(source_);
  what->addWidget(column_);
  what->addWidget(edge_);
  what->addWidget(new QLabel(tr("through"), this));
  what->addWidget(level_);
  what->addStretch(1);
  auto* how = new QHBoxLayout;
  how->addWidget(mode_);
  how->addWidget(new QLabel(tr("pre"), this));
  how->addWidget(pre_percent_);
  how->addWidget(new QLabel(tr("window"), this));
  how->addWidget(window_s_);
  how->addWidget(run_);
  how->addWidget(stop_);
  how->addWidget(status_, 1);
  rows->addLayout(what);
  rows->addLayout(how);

  connect(run_, &QPushButton::clicked, this, &TriggerBar::run);
  connect(stop_, &QPushButton::clicked, this, &TriggerBar::stop);
  for (QComboBox* box : {source_, column_, edge_, mode_}) {
    if (box != nullptr) {
      connect(box, &QComboBox::currentIndexChanged, this, &TriggerBar::settingsChanged);
    }
  }
  for (QDoubleSpinBox* box : std::initializer_list<QDoubleSpinBox*>{level_, window_s_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, &TriggerBar::settingsChanged);
  }
  connect(pre_percent_, &QSpinBox::valueChanged, this, &TriggerBar::settingsChanged);
  showState();
}

QString TriggerBar::columnName() const {
  const std::string_view name = kSampleColumns[column_->currentData().toInt()].name;
  return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

TriggerBar::Source TriggerBar::source() const {
  return source_ != nullptr ? static_cast<Source>(source_->currentData().toInt()) : Source::kLevel;
}

bool TriggerBar::start(const QString& column, double level) {
  const SampleColumn* c = find_sample_column(column.toStdString());
  const int index = c == nullptr ? -1 : column_->findData(static_cast<int>(c - kSampleColumns));
  if (index < 0) return false;
  column_->setCurrentIndex(index);
  level_->setValue(level);
  if (!active()) run();
  return true;
}

TriggerSettings TriggerBar::settings() const {
  TriggerSettings s;
  s.column = kSampleColumns[column_->currentData().toInt()].member;
  // An event source: a level no finite sample crosses rising, so only the event triggers.
  s.level = source() == Source::kLevel ? level_->value() : std::numeric_limits<double>::max();
  s.edge = source() == Source::kLevel ? static_cast<TriggerEdge>(edge_->currentData().toInt())
                                      : TriggerEdge::kRising;
  s.mode = static_cast<TriggerMode>(mode_->currentData().toInt());
  s.window_s = window_s_->value();
  s.pre_fraction = pre_percent_->value() / 100.0;
  return s;
}

bool TriggerBar::waitingForArm() const {
  return capture_ && (hold_ || capture_->state() == TriggeredCapture::State::kIdle);
}

void TriggerBar::addToFirstRow(QWidget* widget) {
  first_row_->addWidget(widget);
}

void TriggerBar::push(std::span<const Sample> samples) {
  if (!capture_ || hold_) return;
  bool done = false;
  for (const Sample& s : samples) done = capture_->push(s) || done;
  if (done) emit captured();
  showState();
}

void TriggerBar::event(Source source) {
  if (!capture_ || hold_ || source != this->source()) return;
  capture_->force();
  showState();
}

void TriggerBar::restart() {
  if (!capture_) return;
  hold_ = waitingForArm();
  capture_.emplace(settings());
  emit activeChanged(true);  // the capture of the last run is not shown over the new one
  showState();
}

void TriggerBar::run() {
  // Single mode after its capture: Arm takes the next one and keeps the one shown until then.
  if (hold_) {
    hold_ = false;  // the engine was made afresh for the new run, armed
  } else if (capture_ && capture_->state() == TriggeredCapture::State::kIdle) {
    capture_->arm();
  } else {
    capture_.emplace(settings());
    emit activeChanged(true);
  }
  showState();
}

void TriggerBar::stop() {
  capture_.reset();
  hold_ = false;
  showState();
  emit activeChanged(false);
}

void TriggerBar::settingsChanged() {
  // New settings take effect at once: the capture shown was taken with the old ones.
  if (capture_) {
    hold_ = false;
    capture_.emplace(settings());
    emit activeChanged(true);
  }
  showState();
}

void TriggerBar::showState() {
  const bool single = mode_->currentData().toInt() == static_cast<int>(TriggerMode::kSingle);
  run_->setText(single ? tr("Arm") : tr("Run"));
  const bool level = source() == Source::kLevel;
  for (QWidget* w : std::initializer_list<QWidget*>{column_, edge_, level_}) w->setEnabled(level);
  run_->setEnabled(!capture_ || waitingForArm());
  stop_->setEnabled(capture_.has_value());
  if (!capture_) {
    status_->setText(tr("off: the plot rolls with the run"));
    return;
  }
  QString text;
  if (hold_) {
    status_->setText(tr("stopped after one capture: Arm takes another"));
    return;
  }
  switch (capture_->state()) {
    case TriggeredCapture::State::kArmed:
      text = source() == Source::kLevel
                 ? tr("armed: waiting for %1 %2 through %3")
                       .arg(column_->currentText(), edge_->currentText())
                       .arg(level_->value())
                 : tr("armed: waiting for the %1").arg(source_->currentText());
      break;
    case TriggeredCapture::State::kFilling:
      text = tr("triggered: taking the rest of the window");
      break;
    case TriggeredCapture::State::kIdle:
      text = tr("stopped after one capture: Arm takes another");
      break;
  }
  if (capture_->captures() > 0) {
    text += tr(" │ shown: triggered at t = %1 s%2")
                .arg(capture_->trigger_time(), 0, 'f', 4)
                .arg(capture_->forced() ? tr(" (forced)") : QString());
  }
  status_->setText(text);
  status_->setToolTip(text);  // whole when the row is too narrow for it
}

}  // namespace vsa::widgets
