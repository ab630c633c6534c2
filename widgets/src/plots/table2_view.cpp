#include "vsa/widgets/plots/table2_view.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "vsa/core/paper_table2.hpp"

namespace vsa::widgets {

namespace {
// One column per condition; the paper's row above the model's for each quantity, so the pairs
// are compared at a glance in a narrow dock.
enum Row { kPaperTr, kModelTr, kPaperEss, kModelEss, kPaperOs, kModelOs, kRows };
constexpr const char* kShortConditions[] = {"K const\nLMIDOB\n+SMC", "K const\nSMC",
                                            "K var\nLMIDOB\n+SMC", "K var\nSMC"};

QTableWidgetItem* cell(double value, int precision) {
  auto* item = new QTableWidgetItem(QString::number(value, 'g', precision));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}
}  // namespace

Table2View::Table2View(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  table_ = new QTableWidget(kRows, static_cast<int>(kPaperTable2.size()), this);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setVerticalHeaderLabels({tr("t_r paper [ms]"), tr("t_r model [ms]"), tr("e_ss paper [%]"),
                                   tr("e_ss model [%]"), tr("σ paper [%]"), tr("σ model [%]")});
  table_->setToolTip(
      tr("Response time t_r (2 % band), stationary error e_ss (mean of the last 10 % of the run) "
         "and overshoot σ, both in % of the step; definitions in docs/model.md"));
  for (std::size_t i = 0; i < kPaperTable2.size(); ++i) {
    const PaperStepRow& row = kPaperTable2[i];
    const int c = static_cast<int>(i);
    auto* header = new QTableWidgetItem(QString::fromUtf8(kShortConditions[i]));
    header->setToolTip(QString::fromUtf8(row.condition));
    table_->setHorizontalHeaderItem(c, header);
    table_->setItem(kPaperTr, c, cell(1e3 * row.response_time_s, 4));
    table_->setItem(kPaperEss, c, cell(row.stationary_error_pct, 4));
    table_->setItem(kPaperOs, c, cell(row.overshoot_pct, 4));
  }
  layout->addWidget(table_, 1);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  layout->addWidget(note_);
  open_ = new QPushButton(tr("Open the Table 2 study"), this);
  layout->addWidget(open_);
  connect(open_, &QPushButton::clicked, this, &Table2View::openTable2Requested);
  clearModel(tr("Open the Table 2 study to measure this model."));
}

void Table2View::clearModel(const QString& why) {
  for (int c = 0; c < table_->columnCount(); ++c) {
    for (int r : {kModelTr, kModelEss, kModelOs}) table_->setItem(r, c, new QTableWidgetItem);
  }
  measured_ = false;
  note_->setText(why);
  open_->setVisible(true);
}

void Table2View::setResults(const Study& study, const std::vector<workbench::RunResult>& runs) {
  if (study.name != kTable2StudyName || study.variants.size() != kPaperTable2.size() ||
      runs.size() != kPaperTable2.size()) {
    clearModel(tr("Open the Table 2 study to measure this model."));
    return;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].error.empty() || runs[i].samples.empty()) {
      clearModel(tr("%1: %2").arg(QString::fromStdString(runs[i].label),
                                  QString::fromStdString(runs[i].error)));
      return;
    }
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& s = runs[i].summary;
    if (!s.contains("step")) {
      clearModel(tr("%1 has no step reference: nothing to compare")
                     .arg(QString::fromStdString(runs[i].label)));
      return;
    }
    const nlohmann::json& step = s.at("step");
    const int c = static_cast<int>(i);
    table_->setItem(kModelTr, c, cell(1e3 * step.at("response_time_s").get<double>(), 3));
    table_->setItem(kModelEss, c, cell(step.at("stationary_error_pct").get<double>(), 2));
    table_->setItem(kModelOs, c, cell(step.at("overshoot_pct").get<double>(), 2));
  }
  measured_ = true;
  note_->setText(
      tr("This model: the Table 2 study as last run, with the gains in effect "
         "(edit a gain and the columns follow)."));
  open_->setVisible(false);
}

}  // namespace vsa::widgets
