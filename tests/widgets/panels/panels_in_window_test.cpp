// The panels as a user meets them in the window (issue 11): the lesson of the open study, a
// lesson's numbers against the Metrics panel, a refused value that says why, and every label, box
// and metric value in view in a 1024×700 window.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyleOptionComboBox>
#include <QTableWidget>
#include <QTextBrowser>

#include "test_support.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/widgets/panels/key_slider.hpp"
#include "vsa/widgets/panels/lessons_panel.hpp"
#include "vsa/widgets/panels/metrics_panel.hpp"
#include "vsa/widgets/panels/number_field.hpp"
#include "vsa/widgets/window/main_window.hpp"

namespace vsa::widgets {
namespace {

std::string study_file(const char* name) {
  return (resource_dir() / "studies" / name).string();
}

// What WindowDocks is to do (the lead's wiring, see the report): tell the lessons panel which
// study is open (WindowDocks::showStudy) and hand it the metrics (WindowDocks::showMetrics).
// Calling it again once the window does is harmless: the same study keeps its lesson.
bool open(MainWindow& w, const char* study) {
  return w.model().open_study(study_file(study));  // the window tells the Lessons panel
}

QString shown_lesson(const LessonsPanel& panel) {
  const QListWidgetItem* item = panel.list()->currentItem();
  return item == nullptr || !item->isSelected() ? QString() : item->text();
}

TEST(LessonsInTheWindow, ShowTheLessonOfTheOpenStudyOrNone) {
  MainWindow w;
  auto* panel = test::find<LessonsPanel>(w);
  w.model().open_default();  // Figure 7, as the workbench starts
  EXPECT_EQ(shown_lesson(*panel), QStringLiteral("Why a disturbance observer"));
  EXPECT_TRUE(panel->text()->toPlainText().contains(QStringLiteral("disturbance observer")));
  EXPECT_FALSE(panel->text()->toPlainText().contains(QStringLiteral("What friction does")));

  ASSERT_TRUE(open(w, "fig3_gravity_constant_k.json"));
  EXPECT_EQ(shown_lesson(*panel), QStringLiteral("What gravity does"));
  EXPECT_TRUE(panel->runButton()->isEnabled());

  ASSERT_TRUE(open(w, "table2_step_response.json"));  // no lesson uses it
  EXPECT_EQ(shown_lesson(*panel), QString());
  EXPECT_EQ(panel->current(), -1);
  EXPECT_TRUE(
      panel->text()->toPlainText().contains(QStringLiteral("No lesson uses the open study")))
      << panel->text()->toPlainText().toStdString();
  EXPECT_FALSE(panel->runButton()->isEnabled());
  EXPECT_FALSE(panel->explainButton()->isEnabled());
}

// The user clicks "What friction does", runs it and reads the explanation: its velocity peaks are
// the ones the Metrics panel shows for the two runs, not numbers typed into the lesson.
TEST(LessonsInTheWindow, AnExplanationQuotesTheNumbersTheMetricsPanelShows) {
  MainWindow w;
  w.resize(1500, 950);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  auto* panel = test::find<LessonsPanel>(w);
  QListWidget* list = panel->list();
  const QList<QListWidgetItem*> items =
      list->findItems(QStringLiteral("What friction does"), Qt::MatchExactly);
  ASSERT_EQ(items.size(), 1);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(items[0]).center());
  ASSERT_EQ(shown_lesson(*panel), QStringLiteral("What friction does"));
  EXPECT_TRUE(panel->text()->toPlainText().contains(QStringLiteral("25 N·m at 1 Hz")))
      << panel->text()->toPlainText().toStdString();
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);
  ASSERT_TRUE(w.model().document().path().ends_with("fig2_friction_constant_k.json"));
  w.model().set_speed(0.0);
  ASSERT_TRUE(test::wait_until([&] { return w.model().worker().finished(); }, 50000));
  ASSERT_TRUE(test::wait_until(
      [&] { return w.model().document().results().size() == 2 && !w.model().metrics().empty(); },
      50000));
  ASSERT_TRUE(test::wait_until([&] {
    return panel->text()->toPlainText().contains(QStringLiteral("What the plots show"));
  }));
  QTest::qWait(50);  // the results' queued notifications
  const QString shown = panel->text()->toPlainText();
  EXPECT_FALSE(shown.contains(QStringLiteral("…"))) << shown.toStdString();

  // The Metrics panel's cells of omega.max for the two runs.
  QTableWidget* metrics = test::find<MetricsPanel>(w)->table();
  int row = -1;
  for (int r = 0; r < metrics->rowCount(); ++r) {
    if (metrics->verticalHeaderItem(r)->text() == QStringLiteral("omega.max")) row = r;
  }
  ASSERT_GE(row, 0);
  for (const char* run : {"with friction", "without friction"}) {
    int column = -1;
    for (int c = 0; c < metrics->columnCount(); ++c) {
      if (metrics->horizontalHeaderItem(c)->text() == QLatin1String(run)) column = c;
    }
    ASSERT_GE(column, 0) << run;
    const QString peak = metrics->item(row, column)->text();
    EXPECT_TRUE(shown.contains(peak + QStringLiteral(" ")))
        << run << ": " << peak.toStdString() << " not in " << shown.toStdString();
  }
  EXPECT_FALSE(shown.contains(QStringLiteral("2.86")));
}

// Types `text` into the field of the slider of `key` as a user does: select all, type, Return.
void type_into(KeySlider* slider, const QString& text) {
  NumberField* field = slider->field();
  field->setFocus();
  QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(field, text);
  QTest::keyClick(field, Qt::Key_Return);
}

QDockWidget* dock_of(QWidget* w) {
  for (QWidget* p = w; p != nullptr; p = p->parentWidget()) {
    if (auto* dock = qobject_cast<QDockWidget*>(p)) return dock;
  }
  return nullptr;
}

TEST(PanelsInTheWindow, AnOutputStepBelowTheRangeIsRefusedWithWhy) {
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.model().open_default();
  auto* output_dt = w.findChild<KeySlider*>(QStringLiteral("sim.output_dt"));
  ASSERT_NE(output_dt, nullptr);
  dock_of(output_dt)->raise();
  const double before = w.model().scenario().sim.output_dt;
  type_into(output_dt, QStringLiteral("1e-6"));
  EXPECT_EQ(w.model().scenario().sim.output_dt, before);
  auto* refusal = output_dt->findChild<QLabel*>(QStringLiteral("refusal"));
  ASSERT_NE(refusal, nullptr);
  EXPECT_TRUE(refusal->isVisible());
  const QString why = refusal->text();
  for (const char* part : {"sim.output_dt", "1e-06", "1e-05", "0.1", " s"}) {
    EXPECT_TRUE(why.contains(QLatin1String(part))) << part << " not in " << why.toStdString();
  }
  EXPECT_EQ(output_dt->value(), before);  // the field shows the value in effect again

  type_into(output_dt, QStringLiteral("1e-"));
  EXPECT_TRUE(refusal->text().contains(QStringLiteral("not a number")))
      << refusal->text().toStdString();
  EXPECT_EQ(w.model().scenario().sim.output_dt, before);

  type_into(output_dt, QStringLiteral("2e-4"));  // in range: applied, and the message goes
  EXPECT_EQ(w.model().scenario().sim.output_dt, 2e-4);
  EXPECT_FALSE(refusal->isVisible());
}

// Every field a user can type into in the docked panels: a value beyond its range is refused
// with the key, the value and the range at the field, and the scenario keeps its value.
TEST(PanelsInTheWindow, EveryTypedValueOutOfRangeSaysWhy) {
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.model().open_default();
  int checked = 0;
  for (KeySlider* slider : w.findChildren<KeySlider*>()) {
    if (dock_of(slider) == nullptr || !slider->isEnabled()) continue;
    const std::string key(slider->key().path);
    SCOPED_TRACE(key);
    dock_of(slider)->raise();
    const double before = slider->key().get(w.model().scenario());
    const QString value = QString::number(slider->spec().max * 10 + 1, 'g', 6);
    type_into(slider, value);
    EXPECT_EQ(slider->key().get(w.model().scenario()), before);
    const QString why = slider->refusal();
    EXPECT_TRUE(why.contains(QString::fromStdString(key)) && why.contains(value) &&
                why.contains(QString::number(slider->spec().max, 'g', 6)))
        << why.toStdString();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// The widths a user needs to read each text in full, inside what the dock shows of it.
void expect_texts_shown(QWidget* panel, QDockWidget* dock) {
  const QRect in_view = dock->rect();
  for (QLabel* label : panel->findChildren<QLabel*>()) {
    if (!label->isVisible() || label->wordWrap() || label->text().isEmpty()) continue;
    SCOPED_TRACE(label->text().toStdString());
    EXPECT_LE(label->fontMetrics().horizontalAdvance(label->text()), label->contentsRect().width());
    const QRect r(label->mapTo(dock, QPoint(0, 0)), label->size());
    EXPECT_LE(r.right(), in_view.right()) << "cut off by the dock";
  }
  for (QComboBox* box : panel->findChildren<QComboBox*>()) {
    if (!box->isVisible()) continue;
    QStyleOptionComboBox opt;
    opt.initFrom(box);
    opt.editable = box->isEditable();
    const int room =
        box->style()
            ->subControlRect(QStyle::CC_ComboBox, &opt, QStyle::SC_ComboBoxEditField, box)
            .width();
    for (int i = 0; i < box->count(); ++i) {
      SCOPED_TRACE(box->itemText(i).toStdString());
      EXPECT_LE(box->fontMetrics().horizontalAdvance(box->itemText(i)), room);
    }
    const QRect r(box->mapTo(dock, QPoint(0, 0)), box->size());
    EXPECT_LE(r.right(), in_view.right()) << box->currentText().toStdString() << " cut off";
  }
  for (QAbstractButton* button : panel->findChildren<QAbstractButton*>()) {
    if (!button->isVisible() || button->text().isEmpty()) continue;
    SCOPED_TRACE(button->text().toStdString());
    EXPECT_GE(button->width(), button->sizeHint().width());
  }
}

TEST(PanelsInTheWindow, At1024x700EveryTextAndEveryMetricValueIsInView) {
  MainWindow w;
  w.resize(1024, 700);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.model().open_default();
  ASSERT_TRUE(test::wait_until([&] { return !w.model().document().results().empty(); }, 50000));
  QTest::qWait(50);
  for (const char* name : {"dock.controller", "dock.plant", "dock.stiffness", "dock.reference",
                           "dock.simulation", "dock.lessons", "dock.metrics"}) {
    SCOPED_TRACE(name);
    auto* dock = w.findChild<QDockWidget*>(QLatin1String(name));
    ASSERT_NE(dock, nullptr);
    dock->raise();
    QTest::qWait(20);
    ASSERT_TRUE(dock->isVisible());
    QWidget* content = dock->widget();
    if (auto* area = qobject_cast<QScrollArea*>(content)) content = area->widget();
    expect_texts_shown(content, dock);
  }

  // The Metrics panel: next to each name, the first run's value, in full; the other runs are a
  // scroll away.
  QTableWidget* table = test::find<MetricsPanel>(w)->table();
  ASSERT_GT(table->columnCount(), 1);
  for (int r = 0; r < table->rowCount(); ++r) {
    QTableWidgetItem* item = table->item(r, 0);
    ASSERT_NE(item, nullptr);
    const QRect cell = table->visualItemRect(item);
    SCOPED_TRACE(item->text().toStdString());
    EXPECT_GE(cell.left(), 0);
    EXPECT_LE(cell.right(), table->viewport()->width()) << "the first run's value is out of view";
    EXPECT_LE(table->fontMetrics().horizontalAdvance(item->text()), cell.width());
    // A name that gives way has its full text in its tooltip.
    EXPECT_EQ(table->verticalHeaderItem(r)->toolTip(), table->verticalHeaderItem(r)->text());
  }
  const int all = table->horizontalHeader()->length();
  if (all > table->viewport()->width()) {
    EXPECT_GE(table->horizontalScrollBar()->maximum(), all - table->viewport()->width());
  }
}

}  // namespace
}  // namespace vsa::widgets
