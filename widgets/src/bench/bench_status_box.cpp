#include "vsa/widgets/bench/bench_status_box.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "vsa/widgets/bench/bench_text.hpp"

namespace vsa::widgets {

namespace {
constexpr int kBannerPaddingPx = 6;

QString banner_style(bool alarm) {
  return QStringLiteral(
             "QLabel { background: %1; color: white; padding: %2px; "
             "border-radius: 3px; }")
      .arg(alarm ? QStringLiteral("#c0392b") : QStringLiteral("#2e86c1"))
      .arg(kBannerPaddingPx);
}

// Lines of text each label keeps room for, shown or not, so that the box never changes height
// as the state, the banner and the statistics come and go (on a safety screen nothing moves).
constexpr int kStateLines = 3;
constexpr int kBannerLines = 4;
constexpr int kRigLines = 3;
constexpr int kLinkLines = 4;
constexpr int kMinAckWidthPx = 200;  // before the first layout

QLabel* make_label(int lines, bool bold) {
  auto* label = new QLabel;
  if (bold) {
    QFont f = label->font();
    f.setBold(true);
    label->setFont(f);
  }
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  label->setMinimumHeight(label->fontMetrics().lineSpacing() * lines);
  return label;
}
}  // namespace

BenchStatusBox::BenchStatusBox(QWidget* parent) : QGroupBox(tr("Rig"), parent) {
  auto* v = new QVBoxLayout(this);
  // The buttons first: the text below them may need another line now and then, and must never
  // move what a hand is reaching for.
  estop_ = new QPushButton(tr("E-STOP  (Esc / F1)"));
  estop_->setObjectName(QStringLiteral("bench.estop"));
  estop_->setToolTip(
      tr("Zero torque now and latch: the rig stays disarmed until Clear. Keys: Esc "
         "or F1, anywhere in the window"));
  estop_->setMinimumHeight(64);
  QFont big = estop_->font();
  big.setPointSizeF(big.pointSizeF() * 1.8);
  big.setBold(true);
  estop_->setFont(big);
  estop_->setStyleSheet(
      QStringLiteral("QPushButton { background: #d0021b; color: white; border: 3px solid #7a0010; "
                     "border-radius: 6px; } QPushButton:pressed { background: #8b0000; }"));
  estop_->setFocusPolicy(Qt::NoFocus);
  v->addWidget(estop_);
  arm_ = new QPushButton(tr("Arm"));
  arm_->setObjectName(QStringLiteral("bench.arm"));
  arm_->setToolTip(tr("Let the controller drive the rig (the reference time starts at 0)"));
  disarm_ = new QPushButton(tr("Disarm"));
  disarm_->setObjectName(QStringLiteral("bench.disarm"));
  clear_estop_ = new QPushButton(tr("Clear E-STOP"));
  clear_estop_->setObjectName(QStringLiteral("bench.clearEstop"));
  auto* row = new QHBoxLayout;
  row->addWidget(arm_);
  row->addWidget(disarm_);
  row->addWidget(clear_estop_);
  v->addLayout(row);

  state_label_ = make_label(kStateLines, true);
  state_label_->setObjectName(QStringLiteral("bench.state"));
  v->addWidget(state_label_);
  banner_ = make_label(kBannerLines, false);
  banner_->setObjectName(QStringLiteral("bench.banner"));
  // Its room stays when it is hidden; the padding of its style is room too.
  banner_->setMinimumHeight(banner_->minimumHeight() + 2 * kBannerPaddingPx);
  QSizePolicy keep = banner_->sizePolicy();
  keep.setRetainSizeWhenHidden(true);
  banner_->setSizePolicy(keep);
  banner_->setVisible(false);
  banner_->setStyleSheet(banner_style(true));
  v->addWidget(banner_);
  rig_label_ = make_label(kRigLines, false);
  v->addWidget(rig_label_);
  link_label_ = make_label(kLinkLines, false);
  v->addWidget(link_label_);
  connect(estop_, &QPushButton::pressed, this, &BenchStatusBox::estopPressed);
  connect(arm_, &QPushButton::clicked, this, &BenchStatusBox::armClicked);
  connect(disarm_, &QPushButton::clicked, this, &BenchStatusBox::disarmClicked);
  connect(clear_estop_, &QPushButton::clicked, this, &BenchStatusBox::clearEstopClicked);
}

void BenchStatusBox::showBanner(const QString& text, bool alarm) {
  banner_->setText(text);
  banner_->setVisible(!text.isEmpty());
  banner_->setStyleSheet(banner_style(alarm));
}

QString BenchStatusBox::bannerText() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

void BenchStatusBox::showStatus(const hw::BenchStatus& st, bool live, bool closing,
                                const std::string& describe) {
  QString state = bench_state_text(live ? st.state : hw::BenchState::kStopped);
  if (live && st.state != hw::BenchState::kArmed && st.reason != hw::DisarmReason::kNone) {
    state += tr(" — last disarm: %1").arg(bench_reason_text(st.reason));
  }
  showState(state, live ? st.state : hw::BenchState::kStopped, closing);
  link_label_->setToolTip(QString());  // the on-rig Ack's
  if (!live) {
    rig_label_->setText(tr("Choose a link and Connect. The virtual rig needs no hardware."));
    link_label_->clear();
  } else {
    rig_label_->setText(QString::fromStdString(describe) + QStringLiteral("\n") +
                        bench_rig_text(st));
    link_label_->setText(bench_link_text(st) +
                         tr("\ncycles %1 · gain updates %2").arg(st.cycles).arg(st.gain_updates));
  }
  arm_->setEnabled(live && st.state == hw::BenchState::kDisarmed);
  disarm_->setEnabled(live && st.state == hw::BenchState::kArmed);
  clear_estop_->setEnabled(live && st.state == hw::BenchState::kEStopped);
  estop_->setEnabled(true);  // always
}

void BenchStatusBox::showOnRigStatus(const hw::OnRigStatus& st, hw::BenchState shown, bool closing,
                                     const std::string& describe,
                                     const hw::OnRigSettings& settings) {
  QString state =
      shown == hw::BenchState::kEStopped ? bench_state_text(shown) : on_rig_state_text(st.state);
  if (st.state != hw::OnRigState::kArmed && !st.reason.empty()) {
    state += tr(" — %1").arg(QString::fromStdString(st.reason));
  }
  showState(state, shown, closing);
  rig_label_->setText(QString::fromStdString(describe) + QStringLiteral("\n") +
                      on_rig_rig_text(st, settings));
  // The rig's last Ack on one line (the banner has a refusal in full; so has the tooltip): the
  // box keeps its height whatever the rig answers.
  const QString ack =
      tr("last Ack: %1")
          .arg(st.last_ack.empty() ? tr("none yet") : QString::fromStdString(st.last_ack));
  const int width = std::max(link_label_->contentsRect().width(), kMinAckWidthPx);
  link_label_->setText(on_rig_link_text(st) + QStringLiteral("\n") +
                       link_label_->fontMetrics().elidedText(ack, Qt::ElideRight, width));
  link_label_->setToolTip(ack);
  arm_->setEnabled(shown == hw::BenchState::kDisarmed);
  disarm_->setEnabled(shown == hw::BenchState::kArmed);
  clear_estop_->setEnabled(shown == hw::BenchState::kEStopped);
  estop_->setEnabled(true);  // always
}

void BenchStatusBox::showState(QString state, hw::BenchState shown, bool closing) {
  if (closing) state += tr(" (closing the link…)");
  state_label_->setText(state);
  QString color = QStringLiteral("palette(text)");
  if (shown == hw::BenchState::kArmed) color = QStringLiteral("#1e8449");
  if (shown == hw::BenchState::kEStopped || shown == hw::BenchState::kError) {
    color = QStringLiteral("#c0392b");
  }
  state_label_->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(color));
}

}  // namespace vsa::widgets
