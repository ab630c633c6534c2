#include "vsa/widgets/panels/metrics_panel.hpp"

#include <QHeaderView>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

namespace vsa::widgets {

namespace {

// "tracking.rms_e1" → value, skipping bookkeeping and the times of the peaks.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (const auto& [key, value] : j.items()) {
    if (key == "name" || key == "samples" || key == "t_end" || key == "t_skip" ||
        key.rfind("t_m", 0) == 0) {
      continue;
    }
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      flatten(value, name, out);
    } else if (value.is_number() || value.is_boolean()) {
      out.emplace_back(name, value);
    }
  }
}

}  // namespace

MetricsPanel::MetricsPanel(QWidget* parent) : QWidget(parent), table_(new QTableWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(table_);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->setToolTip(tr("Metrics of each run (definitions in docs/model.md, \"Metrics\")"));
  table_->setTextElideMode(Qt::ElideNone);  // a value is shown whole, or scrolled to
  table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
}

void MetricsPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  fitNames();
}

// The names give way to the first run's values (down to a few characters; the full name is the
// name's tooltip), so that a narrow dock shows a value next to each name; further runs scroll.
void MetricsPanel::fitNames() {
  const int first = table_->columnCount() > 0 ? table_->columnWidth(0) : 0;
  const int room = table_->width() - 2 * table_->frameWidth() - first -
                   table_->verticalScrollBar()->sizeHint().width();
  const int floor = table_->fontMetrics().horizontalAdvance(QStringLiteral("tracking"));
  table_->verticalHeader()->setMaximumWidth(std::max(room, floor));
}

void MetricsPanel::setColumns(const std::vector<workbench::MetricsColumn>& runs) {
  std::vector<std::string> rows;
  std::vector<std::map<std::string, nlohmann::json>> columns;
  QStringList headers;
  for (const workbench::MetricsColumn& run : runs) {
    if (!run.summary.is_object()) continue;
    std::vector<std::pair<std::string, nlohmann::json>> flat;
    flatten(run.summary, "", flat);
    std::map<std::string, nlohmann::json> col;
    for (auto& [k, v] : flat) {
      if (std::find(rows.begin(), rows.end(), k) == rows.end()) rows.push_back(k);
      col[k] = v;
    }
    columns.push_back(std::move(col));
    headers << QString::fromStdString(run.label);
  }
  table_->clear();
  table_->setRowCount(static_cast<int>(rows.size()));
  table_->setColumnCount(static_cast<int>(columns.size()));
  table_->setHorizontalHeaderLabels(headers);
  QStringList row_names;
  for (const std::string& r : rows) row_names << QString::fromStdString(r);
  table_->setVerticalHeaderLabels(row_names);
  for (int r = 0; r < table_->rowCount(); ++r) {
    table_->verticalHeaderItem(r)->setToolTip(row_names[r]);
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto it = columns[c].find(rows[r]);
      if (it == columns[c].end()) continue;
      const QString text = it->second.is_boolean()
                               ? (it->second.get<bool>() ? tr("yes") : tr("no"))
                               : QString::number(it->second.get<double>(), 'g', 4);
      table_->setItem(static_cast<int>(r), static_cast<int>(c), new QTableWidgetItem(text));
    }
  }
  table_->resizeColumnsToContents();
  fitNames();
}

}  // namespace vsa::widgets
