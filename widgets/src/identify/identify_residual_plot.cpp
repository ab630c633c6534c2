#include "vsa/widgets/identify/identify_residual_plot.hpp"

#include <qcustomplot.h>

#include <QVector>
#include <string_view>

#include "vsa/widgets/plots/plot_style.hpp"

namespace vsa::widgets {

namespace {

// The channel's symbol as the plots name its column (kSampleColumns), e.g. "θ_pm".
QString channel_symbol(const std::string& channel) {
  for (const SampleColumn& c : kSampleColumns) {
    if (c.name == channel) return QString::fromUtf8(c.symbol.data(), qsizetype(c.symbol.size()));
  }
  return QString::fromStdString(channel);
}

bool is_velocity(const std::string& channel) {
  return channel.starts_with("omega");
}

}  // namespace

void clear_residuals(QCustomPlot* plot) {
  plot->clearGraphs();
  plot->yAxis2->setVisible(false);
  plot->legend->setVisible(false);
  plot->replot();
}

void show_residuals(QCustomPlot* plot, const IdentifyResult& r) {
  clear_residuals(plot);
  // The legend in a column of its own right of the axes: in the axis rect's corner (QCustomPlot's
  // default) it covered the residuals' start and end.
  if (plot->axisRect()->insetLayout()->take(plot->legend)) {
    plot->axisRect()->insetLayout()->simplify();
    plot->plotLayout()->addElement(0, 1, plot->legend);
    plot->plotLayout()->setColumnStretchFactor(1, 0.001);
  }
  plot->xAxis->setLabel(QStringLiteral("t [s]"));
  plot->yAxis->setLabel(QObject::tr("residual, sim − measured [rad]"));
  plot->yAxis2->setLabel(QObject::tr("residual [rad/s]"));
  const QVector<double> t(r.t_s.begin(), r.t_s.end());
  bool velocity = false;
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    const ChannelFit& c = r.channels[i];
    if (c.residual.size() != r.t_s.size()) continue;
    const bool v = is_velocity(c.channel);
    velocity = velocity || v;
    QCPGraph* g = plot->addGraph(plot->xAxis, v ? plot->yAxis2 : plot->yAxis);
    g->setName(channel_symbol(c.channel));
    g->setPen(QPen(trace_color(static_cast<int>(i)), 1.0));
    g->setData(t, QVector<double>(c.residual.begin(), c.residual.end()), true);
  }
  plot->yAxis2->setVisible(velocity);
  plot->legend->setVisible(plot->graphCount() > 0);
  plot->rescaleAxes();
  plot->replot();
}

}  // namespace vsa::widgets
