// BenchPanel: a bench log opened again — the rig's armed rows in the plots with the simulation of
// the same scenario, reference and gains over them (theory against experiment, Figure 12).
#include <qcustomplot.h>

#include <QCheckBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "vsa/hardware/log.hpp"
#include "vsa/hardware/overlay.hpp"
#include "vsa/widgets/bench_panel.hpp"
#include "vsa/widgets/plot_view.hpp"

namespace vsa::widgets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t column_index(const hw::BenchLog& log, const std::string& name) {
  for (std::size_t i = 0; i < log.columns.size(); ++i) {
    if (log.columns[i] == name) return i;
  }
  throw std::runtime_error("the log has no column " + name);
}
}  // namespace

void BenchPanel::hideEmptySimTraces() {
  // The simulation series has only θ and e1: its other traces (all NaN) leave the legends.
  QCustomPlot* cp = plot_->customPlot();
  for (int i = 0; i < cp->plottableCount(); ++i) {
    QCPAbstractPlottable* p = cp->plottable(i);
    const QString name = p->name();
    if (!name.endsWith(tr(" (ref)"))) continue;
    if (name.startsWith(QStringLiteral("θ ")) || name.startsWith(QStringLiteral("e1 "))) continue;
    if (auto* legend =
            qobject_cast<QCPLegend*>(p->keyAxis()->axisRect()->insetLayout()->elementAt(0))) {
      p->removeFromLegend(legend);
    }
  }
}

bool BenchPanel::openLog(const QString& csv) {
  if (conn_ || disconnecting()) {
    showBanner(tr("Disconnect before opening a log"), true);
    return false;
  }
  try {
    const hw::BenchLog log = hw::read_bench_csv(csv.toStdString());
    std::ifstream sidecar(csv.toStdString() + ".json");
    if (!sidecar) throw std::runtime_error("no sidecar " + csv.toStdString() + ".json");
    const nlohmann::json meta = nlohmann::json::parse(sidecar);
    const Scenario sc = parse_scenario(meta.at("scenario"), csv.toStdString() + ".json");
    const hw::Overlay overlay = hw::overlay_simulation(log, sc);

    const std::size_t t = column_index(log, "t"), armed = column_index(log, "armed"),
                      theta = column_index(log, "theta"), theta_d = column_index(log, "theta_d"),
                      e1 = column_index(log, "e1"), T_cmd = column_index(log, "T_cmd"),
                      T_meas = column_index(log, "T_meas"), T_d_hat = column_index(log, "T_d_hat");
    std::vector<Sample> rig, sim;
    for (const std::vector<double>& row : log.rows) {
      if (row[armed] == 0.0) continue;
      Sample s;
      s.t = row[t];
      s.theta = row[theta];
      s.theta_d = row[theta_d];
      s.e1 = row[e1];
      s.T_pm = row[T_cmd];
      s.T_a = row[T_meas];
      s.T_d_hat = row[T_d_hat];
      rig.push_back(s);
    }
    // The simulation at the log's instants: θ, and its tracking error against the same θd.
    for (std::size_t i = 0, j = 0; i < overlay.t.size(); ++i) {
      while (j + 1 < rig.size() && rig[j].t < overlay.t[i]) ++j;
      Sample s;
      s.t = overlay.t[i];
      s.theta = overlay.theta_sim[i];
      s.theta_d = kNaN;
      s.e1 = j < rig.size() ? overlay.theta_sim[i] - rig[j].theta_d : kNaN;
      s.T_pm = s.T_a = s.T_d_hat = kNaN;
      sim.push_back(s);
    }
    window_ = rig;
    plot_->removeSeries(SeriesRole::kReference);
    plot_->setSeriesData(series_, rig);
    const int sim_series = plot_->addSeries(tr("simulation"), SeriesRole::kReference);
    plot_->setSeriesData(sim_series, sim);
    hideEmptySimTraces();
    plot_->setAutoscale(true);
    if (!rig.empty()) plot_->setTimeRange(rig.front().t, rig.back().t);
    plot_->redraw();
    replay_overlay_ = overlay;
    log_label_->setText(tr("Replay of %1: %2 armed rows. Simulation of the same scenario and gains "
                           "(dashed): θ residual rms %3 mrad, max %4 mrad")
                            .arg(csv)
                            .arg(rig.size())
                            .arg(overlay.rms * 1e3, 0, 'g', 3)
                            .arg(overlay.max_abs * 1e3, 0, 'g', 3));
    showBanner(QString(), false);
    return true;
  } catch (const std::exception& e) {
    showBanner(tr("Cannot replay %1: %2").arg(csv, QString::fromUtf8(e.what())), true);
    return false;
  }
}

}  // namespace vsa::widgets
