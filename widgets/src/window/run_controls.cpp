#include "vsa/widgets/window/run_controls.hpp"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>
#include <algorithm>

namespace vsa::widgets {

RunControls::RunControls(workbench::Workbench& model, QMainWindow* window)
    : QObject(window), model_(model) {
  auto* menu = window->menuBar()->addMenu(tr("&Run"));
  auto* bar = window->addToolBar(tr("Run"));
  bar->setObjectName(QStringLiteral("toolbar.run"));
  auto add = [&](const QString& text, const char* name, QKeySequence key, const QString& tip,
                 auto&& slot) {
    QAction* a = menu->addAction(text, this, slot);
    a->setObjectName(QString::fromLatin1(name));
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    a->setToolTip(tip);
    bar->addAction(a);
    return a;
  };
  run_ = add(tr("Run"), "action.run", Qt::Key_Space, tr("Run / pause the live simulation (Space)"),
             [this] {
               model_.run_pause();
               showRunState();
               emit runCommanded();
             });
  // The button is as wide as its widest text, so that Run → Pause → Resume moves no other button.
  if (QWidget* button = bar->widgetForAction(run_)) {
    int width = 0;
    for (const QString& text : {tr("Pause"), tr("Resume"), tr("Run")}) {
      run_->setText(text);
      width = std::max(width, button->sizeHint().width());
    }
    button->setMinimumWidth(width);
  }
  add(tr("Reset"), "action.reset", Qt::Key_R, tr("Back to t = 0 (R)"), [this] {
    model_.reset();
    showRunState();
    emit runCommanded();
  });
  step_ = add(tr("Step"), "action.step", Qt::Key_Period, tr("One output sample (.)"), [this] {
    model_.step();
    showRunState();
    emit runCommanded();
  });
  add(tr("Pin as reference"), "action.pin", Qt::Key_P,
      tr("Keep the live run as a dashed reference (P)"), [this] { model_.pin_reference(); });
  add(tr("Autoscale"), "action.autoscale", Qt::Key_A, QString(),
      [this] { emit autoscaleRequested(); });

  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Variant: "), bar));
  variants_ = new QComboBox(bar);
  variants_->setObjectName(QStringLiteral("variant"));
  variants_->setToolTip(tr("The study variant that runs live"));
  variants_->setMinimumWidth(160);
  bar->addWidget(variants_);
  connect(variants_, &QComboBox::activated, this, [this](int index) {
    model_.select_variant(index);
    showRunState();
  });
}

void RunControls::showVariants() {
  const QSignalBlocker block(variants_);
  variants_->clear();
  for (const Variant& v : model_.document().study().variants)
    variants_->addItem(QString::fromStdString(v.label));
  variants_->setCurrentIndex(model_.document().variant());
}

void RunControls::showSelectedVariant() {
  const QSignalBlocker block(variants_);
  variants_->setCurrentIndex(model_.document().variant());
}

void RunControls::showOutputStep(double output_dt_s) {
  step_->setToolTip(tr("Advance one output sample, %1 ms (.)").arg(output_dt_s * 1e3, 0, 'g', 4));
}

void RunControls::showRunState() {
  switch (model_.run_state()) {
    case workbench::RunState::kRunning:
      run_->setText(tr("Pause"));
      break;
    case workbench::RunState::kPaused:
      run_->setText(tr("Resume"));
      break;
    case workbench::RunState::kReady:
      run_->setText(tr("Run"));
      break;
  }
}

}  // namespace vsa::widgets
