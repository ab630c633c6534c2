#include "vsa/widgets/frequency/frequency_tab.hpp"

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "vsa/widgets/plots/plot_style.hpp"

namespace vsa::widgets {

namespace {

constexpr const char* kRed = "#c0392b";   // StatusLine's error colour
const QColor kGhost(150, 150, 150, 140);  // PlotView's ghost traces

QVector<double> qvec(const std::vector<double>& v) {
  return QVector<double>(v.begin(), v.end());
}

QCPGraph* add_graph(QCPAxisRect* rect, const QString& name, const QPen& pen) {
  QCPGraph* g =
      rect->parentPlot()->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setName(name);
  g->setPen(pen);
  return g;
}

QCPGraph* add_points(QCPAxisRect* rect, const QString& name, QColor colour) {
  QCPGraph* g = add_graph(rect, name, QPen(colour));
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 5));
  return g;
}

QString hz(double f) {
  return QString::number(f, 'g', f < 100.0 ? 4 : 5);
}

// The damping of the pole pair at f_hz (the nearest one).
double damping_at(const std::vector<Root>& poles, double f_hz) {
  double best = std::numeric_limits<double>::infinity(), zeta = 0.0;
  for (const Root& r : poles) {
    if (std::abs(r.frequency_hz - f_hz) < best) {
      best = std::abs(r.frequency_hz - f_hz);
      zeta = r.damping;
    }
  }
  return zeta;
}

QString seconds(double t) {
  if (!std::isfinite(t)) return QStringLiteral("∞");
  if (t < 1e-3) return QStringLiteral("%1 µs").arg(t * 1e6, 0, 'g', 4);
  return QStringLiteral("%1 ms").arg(t * 1e3, 0, 'g', 4);
}

QString margins_text(const SampledLoop& loop, const Margins& m) {
  QString text =
      QObject::tr("Loop sampled at T = %1 (Nyquist %2 Hz)")
          .arg(seconds(loop.discrete.sample_period_s), hz(0.5 / loop.discrete.sample_period_s));
  if (!m.stable) {
    return text + QStringLiteral(
                      "<br><span style=\"color:%1\"><b>unstable</b> (spectral radius "
                      "%2)</span>")
                      .arg(QLatin1String(kRed))
                      .arg(m.spectral_radius, 0, 'f', 4);
  }
  const auto margin = [](double v, const QString& unit, double at_hz) {
    if (!std::isfinite(v)) return QStringLiteral("∞");
    return QStringLiteral("%1 %2 at %3 Hz").arg(v, 0, 'f', 2).arg(unit, hz(at_hz));
  };
  return text + QObject::tr("<br>gain margin %1<br>phase margin %2<br>delay margin %3")
                    .arg(margin(m.gain_margin_db, QStringLiteral("dB"), m.phase_crossover_hz),
                         margin(m.phase_margin_deg, QStringLiteral("°"), m.gain_crossover_hz),
                         seconds(m.delay_margin_s));
}

void put(QString& row, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.10g", v);
  row += QLatin1String(buf);
}

}  // namespace

FrequencyTab::FrequencyTab(workbench::Workbench& model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setObjectName(QStringLiteral("frequency.tab"));
  plot_ = new QCustomPlot(this);
  plot_->setObjectName(QStringLiteral("frequency.plot"));
  plot_->plotLayout()->clear();
  // The legend in a row of its own above the plots: it never covers a curve.
  auto* legend = new QCPLegend;
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setBorderPen(Qt::NoPen);
  plot_->plotLayout()->addElement(0, 0, legend);
  legend->setLayer(QStringLiteral("legend"));
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  plot_->legend = legend;
  auto* margins = new QCPMarginGroup(plot_);
  QSharedPointer<QCPAxisTickerLog> log_ticker(new QCPAxisTickerLog);
  const auto add_rect = [&](int row, const QString& y_label, double stretch) {
    auto* rect = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(row, 0, rect);
    plot_->plotLayout()->setRowStretchFactor(row, stretch);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    x->setScaleType(QCPAxis::stLogarithmic);
    x->setTicker(log_ticker);
    x->setRange(kFromHz, kToHz);
    rect->axis(QCPAxis::atLeft)->setLabel(y_label);
    return rect;
  };
  magnitude_rect_ = add_rect(1, tr("magnitude [dB]"), 3.0);
  phase_rect_ = add_rect(2, tr("phase [°]"), 2.2);
  coherence_rect_ = add_rect(3, tr("coherence γ²"), 1.0);
  coherence_rect_->axis(QCPAxis::atBottom)->setLabel(tr("f [Hz]"));
  coherence_rect_->axis(QCPAxis::atLeft)->setRange(0.0, 1.05);
  phase_rect_->axis(QCPAxis::atLeft)->ticker()->setTickCount(6);
  // One zoom for the three: the frequency axes move together.
  for (QCPAxisRect* a : {magnitude_rect_, phase_rect_, coherence_rect_}) {
    for (QCPAxisRect* b : {magnitude_rect_, phase_rect_, coherence_rect_}) {
      if (a != b) {
        connect(a->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                b->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
      }
    }
    a->setRangeDrag(Qt::Horizontal);
    a->setRangeZoom(Qt::Horizontal);
  }
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

  const QPen model_pen(trace_color(0), 1.8);
  model_magnitude_ = add_graph(magnitude_rect_, tr("model"), model_pen);
  model_phase_ = add_graph(phase_rect_, QString(), model_pen);
  model_phase_->removeFromLegend();
  const QPen loop_pen(trace_color(1), 1.5);
  loop_magnitude_ = add_graph(magnitude_rect_, tr("loop gain L"), loop_pen);
  loop_phase_ = add_graph(phase_rect_, QString(), loop_pen);
  loop_phase_->removeFromLegend();
  sensitivity_ =
      add_graph(magnitude_rect_, tr("S = 1/(1+L)"), QPen(trace_color(2), 1.2, Qt::DashLine));
  complementary_ =
      add_graph(magnitude_rect_, tr("T = L/(1+L)"), QPen(trace_color(3), 1.2, Qt::DashLine));
  measured_magnitude_ = add_points(magnitude_rect_, tr("measured"), trace_color(4));
  measured_phase_ = add_points(phase_rect_, QString(), trace_color(4));
  QColor faded = trace_color(4);
  faded.setAlpha(60);
  faded_magnitude_ = add_points(magnitude_rect_, tr("measured, γ² < 0.95"), faded);
  faded_phase_ = add_points(phase_rect_, QString(), faded);
  coherence_ = add_points(coherence_rect_, QString(), trace_color(4));
  // In the legend once loaded (drawMeasured).
  for (QCPGraph* g :
       {measured_magnitude_, faded_magnitude_, measured_phase_, faded_phase_, coherence_}) {
    g->removeFromLegend();
  }
  // Named, so that a test finds the curve a user sees.
  model_magnitude_->setObjectName(QStringLiteral("frequency.model"));
  loop_magnitude_->setObjectName(QStringLiteral("frequency.loop"));
  sensitivity_->setObjectName(QStringLiteral("frequency.sensitivity"));
  complementary_->setObjectName(QStringLiteral("frequency.complementary"));
  measured_magnitude_->setObjectName(QStringLiteral("frequency.measured"));
  faded_magnitude_->setObjectName(QStringLiteral("frequency.faded"));
  coherence_->setObjectName(QStringLiteral("frequency.coherence"));
  no_measurement_ = new QCPItemText(plot_);
  no_measurement_->setClipAxisRect(coherence_rect_);
  no_measurement_->position->setAxisRect(coherence_rect_);
  no_measurement_->position->setType(QCPItemPosition::ptAxisRectRatio);
  no_measurement_->position->setCoords(0.5, 0.5);
  no_measurement_->setText(tr("Load measured FRF… to compare a log with the model"));
  no_measurement_->setColor(QColor(120, 120, 120));

  load_mode_ = addMarker("frequency.marker.load", 0.04);
  antiresonance_ = addMarker("frequency.marker.antiresonance", 0.14);
  transmission_ = addMarker("frequency.marker.transmission", 0.24);

  // The controls and the read-out, right of the plot.
  auto* side = new QWidget(this);
  side->setMaximumWidth(260);
  auto* form = new QFormLayout;
  output_ = new QComboBox(side);
  output_->setObjectName(QStringLiteral("frequency.output"));
  output_->addItem(tr("θ_pm (motor)"), LinearPlant::kThetaPm);
  output_->addItem(tr("θ (load)"), LinearPlant::kTheta);
  output_->addItem(tr("θ̇ (load velocity)"), LinearPlant::kOmega);
  output_->setCurrentIndex(LinearPlant::kTheta);
  form->addRow(tr("T_pm →"), output_);
  show_st_ = new QCheckBox(tr("show S and T"), side);
  show_st_->setObjectName(QStringLiteral("frequency.show_st"));
  form->addRow(show_st_);
  auto* pin_button = new QPushButton(tr("Pin"), side);
  pin_button->setObjectName(QStringLiteral("frequency.pin"));
  pin_button->setToolTip(tr("Keep the model curves as a grey ghost to compare against"));
  auto* export_button = new QPushButton(tr("Export CSV…"), side);
  export_button->setObjectName(QStringLiteral("frequency.export"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(pin_button);
  buttons->addWidget(export_button);
  form->addRow(buttons);
  frf_input_ = new QLineEdit(QStringLiteral("T_pm"), side);
  frf_input_->setObjectName(QStringLiteral("frequency.frf_input"));
  frf_output_ = new QLineEdit(QStringLiteral("theta"), side);
  frf_output_->setObjectName(QStringLiteral("frequency.frf_output"));
  form->addRow(tr("measured input"), frf_input_);
  form->addRow(tr("measured output"), frf_output_);
  load_ = new QPushButton(tr("Load measured FRF…"), side);
  load_->setObjectName(QStringLiteral("frequency.load"));
  form->addRow(load_);
  readout_ = new QLabel(side);
  readout_->setObjectName(QStringLiteral("frequency.readout"));
  readout_->setTextFormat(Qt::RichText);
  readout_->setWordWrap(true);
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_ = new QLabel(side);
  message_->setObjectName(QStringLiteral("frequency.message"));
  message_->setWordWrap(true);
  auto* side_layout = new QVBoxLayout(side);
  side_layout->addLayout(form);
  side_layout->addWidget(readout_);
  side_layout->addWidget(message_);
  side_layout->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(plot_, 1);
  layout->addWidget(side);

  recompute_timer_.setSingleShot(true);
  recompute_timer_.setInterval(0);
  connect(&recompute_timer_, &QTimer::timeout, this, &FrequencyTab::recompute);
  connect(output_, &QComboBox::currentIndexChanged, this, &FrequencyTab::drawModel);
  connect(show_st_, &QCheckBox::toggled, this, &FrequencyTab::drawModel);
  connect(pin_button, &QPushButton::clicked, this, &FrequencyTab::pin);
  connect(export_button, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the Bode curves"), QStringLiteral("bode.csv"), tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportCsv(path);
  });
  connect(load_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a measured FRF"), QString(),
                                                      tr("CSV logs (*.csv)"));
    if (!path.isEmpty()) loadMeasured(path);
  });
  connect(&measuring_, &QFutureWatcher<Measured>::finished, this, [this] {
    load_->setEnabled(true);
    drawMeasured(measuring_.result());
  });
  scenarioChanged();
}

FrequencyTab::~FrequencyTab() {
  measuring_.waitForFinished();  // the estimate reads nothing of ours, but its result lands here
}

FrequencyTab::Marker FrequencyTab::addMarker(const char* name, double label_y) {
  Marker m;
  const QPen pen(QColor(90, 90, 90), 1.0, Qt::DotLine);
  for (auto [line, rect] :
       {std::pair{&m.magnitude, magnitude_rect_}, std::pair{&m.phase, phase_rect_}}) {
    *line = new QCPItemStraightLine(plot_);
    (*line)->setClipAxisRect(rect);
    for (QCPItemPosition* p : {(*line)->point1, (*line)->point2}) {
      p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    }
    (*line)->setPen(pen);
    (*line)->setVisible(false);
  }
  m.magnitude->setObjectName(QString::fromLatin1(name));
  m.label = new QCPItemText(plot_);
  m.label->setClipAxisRect(magnitude_rect_);
  m.label->position->setAxes(magnitude_rect_->axis(QCPAxis::atBottom),
                             magnitude_rect_->axis(QCPAxis::atLeft));
  m.label->position->setAxisRect(magnitude_rect_);
  m.label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  m.label->position->setCoords(1.0, label_y);
  m.label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  m.label->setPadding(QMargins(3, 0, 3, 0));
  m.label->setBrush(QBrush(QColor(255, 255, 255, 200)));
  m.label->setLayer(QStringLiteral("legend"));
  m.label->setVisible(false);
  return m;
}

void FrequencyTab::placeMarker(Marker& m, double f_hz, const QString& text) {
  const bool shown = std::isfinite(f_hz) && f_hz > 0.0;
  for (QCPItemStraightLine* line : {m.magnitude, m.phase}) {
    line->setVisible(shown);
    if (!shown) continue;
    line->point1->setCoords(f_hz, 0.0);
    line->point2->setCoords(f_hz, 1.0);
  }
  m.label->setVisible(shown);
  if (!shown) return;
  m.label->position->setCoords(f_hz, m.label->position->coords().y());
  // Left of its line in the right part of the plot, where a label to the right would be cut off.
  const QCPRange x = magnitude_rect_->axis(QCPAxis::atBottom)->range();
  const bool right = std::log(f_hz / x.lower) > 0.6 * std::log(x.upper / x.lower);
  m.label->setPositionAlignment((right ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
  m.label->setText(QStringLiteral("%1 %2 Hz").arg(text, hz(f_hz)));
}

void FrequencyTab::scenarioChanged() {
  recompute_timer_.start();
}

void FrequencyTab::recompute() {
  const Scenario& s = model_.scenario();
  try {
    const OperatingPoint point = start_point(s);
    const LinearPlant plant = linearise_plant(s, point);
    const std::vector<double> f = log_grid(kFromHz, kToHz, kPoints);
    plant_ = plant_bode(plant, f);
    const ModalFrequencies m = modal_frequencies(plant);
    const std::vector<Root> poles = plant_poles(plant);
    // The load mode: the resonance below the two-inertia pair (K and gravity hold the load).
    double load_hz = std::numeric_limits<double>::quiet_NaN();
    if (!m.resonances_hz.empty() && m.resonances_hz.front() < m.resonance_hz) {
      load_hz = m.resonances_hz.front();
    }
    placeMarker(load_mode_, load_hz, tr("load mode"));
    placeMarker(antiresonance_, m.antiresonance_hz, tr("antiresonance"));
    placeMarker(transmission_, m.resonance_hz, tr("transmission mode"));
    QString text = tr("<b>At θ0 = %1 rad</b>, friction %2, K = %3 N·m/rad")
                       .arg(point.theta0_rad, 0, 'g', 4)
                       .arg(QString::fromUtf8(friction_linearisation_name(plant.friction)))
                       .arg(plant.K_Nm_per_rad, 0, 'g', 5);
    const auto mode = [&](const QString& name, double f_hz, bool pole) {
      if (!std::isfinite(f_hz)) return;
      text += QStringLiteral("<br>%1: %2 Hz").arg(name, hz(f_hz));
      if (pole) text += QStringLiteral(" (ζ %1)").arg(damping_at(poles, f_hz), 0, 'f', 3);
    };
    mode(tr("load mode"), load_hz, true);
    mode(tr("antiresonance (θ_pm)"), m.antiresonance_hz, false);
    mode(tr("transmission mode"), m.resonance_hz, true);
    loop_.reset();
    text += QStringLiteral("<br><br>");
    if (s.closed_loop()) {
      const SampledLoop loop = sampled_loop(s, point);
      // The loop's response repeats beyond its Nyquist frequency: drawn below it only.
      const double nyquist = 0.5 / loop.discrete.sample_period_s;
      std::vector<double> below;
      for (double x : f) {
        if (x < nyquist) below.push_back(x);
      }
      if (below.size() >= 2) loop_ = loop_bode(loop, below);
      text += margins_text(loop, margins(loop));
    } else {
      text += tr("open loop: no loop gain");
    }
    readout_->setText(text);
    showMessage(QString(), false);
  } catch (const std::exception& e) {
    plant_ = {};
    loop_.reset();
    for (Marker* mk : {&load_mode_, &antiresonance_, &transmission_}) {
      placeMarker(*mk, std::numeric_limits<double>::quiet_NaN(), QString());
    }
    readout_->clear();
    showMessage(tr("The scenario cannot be linearised: %1").arg(QString::fromUtf8(e.what())), true);
  }
  drawModel();
}

void FrequencyTab::drawModel() {
  const BodeCurve* curve = nullptr;
  switch (output_->currentData().toInt()) {
    case LinearPlant::kThetaPm:
      curve = &plant_.theta_pm;
      break;
    case LinearPlant::kTheta:
      curve = &plant_.theta;
      break;
    default:
      curve = &plant_.omega;
      break;
  }
  const QVector<double> f = qvec(plant_.f_hz);
  model_magnitude_->setData(f, qvec(curve->magnitude_db), true);
  model_phase_->setData(f, qvec(curve->phase_deg), true);
  model_magnitude_->setName(tr("T_pm → %1").arg(output_->currentText()));
  const bool loop = loop_.has_value();
  const bool st = loop && show_st_->isChecked();
  const QVector<double> fl = loop ? qvec(loop_->f_hz) : QVector<double>();
  loop_magnitude_->setData(fl, loop ? qvec(loop_->L.magnitude_db) : QVector<double>(), true);
  loop_phase_->setData(fl, loop ? qvec(loop_->L.phase_deg) : QVector<double>(), true);
  const QVector<double> fst = st ? fl : QVector<double>();
  sensitivity_->setData(fst, st ? qvec(loop_->S.magnitude_db) : QVector<double>(), true);
  complementary_->setData(fst, st ? qvec(loop_->T.magnitude_db) : QVector<double>(), true);
  for (QCPGraph* g : {loop_magnitude_, loop_phase_}) g->setVisible(loop);
  for (QCPGraph* g : {sensitivity_, complementary_}) g->setVisible(st);
  show_st_->setEnabled(loop);
  // Hidden graphs stay out of the legend, so it names only what is drawn.
  for (QCPGraph* g : {loop_magnitude_, sensitivity_, complementary_}) {
    if (g->visible()) {
      g->addToLegend();
    } else {
      g->removeFromLegend();
    }
  }
  rescale();
  plot_->replot();
}

void FrequencyTab::rescale() {
  for (QCPAxisRect* rect : {magnitude_rect_, phase_rect_}) {
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    bool found = false;
    QCPRange range;
    for (QCPGraph* g : rect->graphs()) {
      if (!g->visible() || g->dataCount() == 0) continue;
      bool ok = false;
      const QCPRange r = g->getValueRange(ok);
      if (!ok) continue;
      range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
      found = true;
    }
    if (!found) continue;
    const double pad = std::max(0.05 * range.size(), 1.0);
    y->setRange(range.lower - pad, range.upper + pad);
  }
}

void FrequencyTab::pin() {
  if (ghost_magnitude_ == nullptr) {
    ghost_magnitude_ = add_graph(magnitude_rect_, tr("pinned"), QPen(kGhost, 1.5));
    ghost_phase_ = add_graph(phase_rect_, QString(), QPen(kGhost, 1.5));
    ghost_phase_->removeFromLegend();
    for (QCPGraph* g : {ghost_magnitude_, ghost_phase_}) {
      g->setObjectName(QStringLiteral("frequency.ghost"));
      g->setLayer(QStringLiteral("grid"));  // under the live curves
    }
  }
  // A copy: the live curves get new data on every edit.
  ghost_magnitude_->data()->set(*model_magnitude_->data());
  ghost_phase_->data()->set(*model_phase_->data());
  ghost_magnitude_->setName(tr("pinned: %1").arg(model_magnitude_->name()));
  rescale();
  plot_->replot();
  showMessage(tr("Pinned the model curves (grey)"), false);
}

bool FrequencyTab::exportCsv(const QString& path) {
  if (plant_.f_hz.empty()) {
    showMessage(tr("Nothing to export: the scenario has no model curves"), true);
    return false;
  }
  QString text =
      QStringLiteral("f_hz,theta_pm_db,theta_pm_deg,theta_db,theta_deg,omega_db,omega_deg");
  if (loop_) text += QStringLiteral(",L_db,L_deg,S_db,T_db");
  text += u'\n';
  for (std::size_t i = 0; i < plant_.f_hz.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", plant_.f_hz[i]);
    QString row = QLatin1String(buf);
    for (const BodeCurve* c : {&plant_.theta_pm, &plant_.theta, &plant_.omega}) {
      put(row, c->magnitude_db[i]);
      put(row, c->phase_deg[i]);
    }
    if (loop_) {
      // The loop's rows end at its Nyquist frequency; beyond it the cells are nan.
      if (i < loop_->f_hz.size()) {
        put(row, loop_->L.magnitude_db[i]);
        put(row, loop_->L.phase_deg[i]);
        put(row, loop_->S.magnitude_db[i]);
        put(row, loop_->T.magnitude_db[i]);
      } else {
        row += QStringLiteral(",nan,nan,nan,nan");
      }
    }
    text += row;
    text += u'\n';
  }
  // QSaveFile: a failed write leaves no partial file behind.
  QSaveFile file(path);
  const QByteArray bytes = text.toUtf8();
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    showMessage(tr("Could not write %1: %2").arg(path, file.errorString()), true);
    return false;
  }
  showMessage(tr("Exported the Bode curves to %1").arg(path), false);
  return true;
}

void FrequencyTab::loadMeasured(const QString& path) {
  if (measuring_.isRunning()) return;  // the button is disabled meanwhile
  load_->setEnabled(false);
  showMessage(tr("Estimating the FRF of %1…").arg(path), false);
  measuring_.setFuture(
      QtConcurrent::run([file = path.toStdString(), input = frf_input_->text().toStdString(),
                         output = frf_output_->text().toStdString()] {
        Measured m;
        try {
          const LogColumns log = read_log_columns(file, input, output);
          m.frf = estimate_frf(log.input, log.output, log.dt_s, 8);  // vsa-sim frf's default
        } catch (const std::exception& e) {
          m.error = e.what();
        }
        return m;
      }));
}

void FrequencyTab::drawMeasured(const Measured& m) {
  if (!m.error.empty()) {
    showMessage(tr("No measured FRF: %1").arg(QString::fromStdString(m.error)), true);
    emit measuredShown();
    return;
  }
  const std::vector<double> phase = unwrap_deg(m.frf.h);
  QVector<double> fg, mg, pg, ff, mf, pf;
  for (std::size_t i = 0; i < m.frf.f_hz.size(); ++i) {
    const bool good = m.frf.coherence[i] >= kGoodCoherence;
    (good ? fg : ff).push_back(m.frf.f_hz[i]);
    (good ? mg : mf).push_back(magnitude_db(m.frf.h[i]));
    (good ? pg : pf).push_back(phase[i]);
  }
  measured_magnitude_->setData(fg, mg, true);
  measured_phase_->setData(fg, pg, true);
  faded_magnitude_->setData(ff, mf, true);
  faded_phase_->setData(ff, pf, true);
  coherence_->setData(qvec(m.frf.f_hz), qvec(m.frf.coherence), true);
  for (QCPGraph* g : {measured_magnitude_, faded_magnitude_}) g->addToLegend();
  no_measurement_->setVisible(false);
  rescale();
  plot_->replot();
  showMessage(tr("Measured: %1 segments of %2 samples, %3 of %4 bins with γ² ≥ 0.95")
                  .arg(m.frf.segments)
                  .arg(m.frf.segment_length)
                  .arg(fg.size())
                  .arg(m.frf.f_hz.size()),
              false);
  emit measuredShown();
}

void FrequencyTab::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: %1").arg(QLatin1String(kRed)) : QString());
  if (!text.isEmpty()) emit message(text, error);
}

}  // namespace vsa::widgets
