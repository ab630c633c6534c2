#include "vsa/widgets/panels/number_field.hpp"

#include <QLocale>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace vsa::widgets {

namespace {

std::optional<double> parse(const QString& text) {
  const QString t = text.trimmed();
  bool ok = false;
  double v = QLocale().toDouble(t, &ok);
  if (!ok) v = QLocale::c().toDouble(t, &ok);
  if (!ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

// What a number can look like while it is being typed: "", "-", "1.", "1e", "1e-".
bool could_become_a_number(const QString& text) {
  for (const QChar c : text.trimmed()) {
    if (!c.isDigit() && !QStringLiteral("+-.,eE").contains(c) &&
        c != QLocale().decimalPoint().front() && c != QLocale().groupSeparator().front()) {
      return false;
    }
  }
  return true;
}

}  // namespace

NumberField::NumberField(QWidget* parent) : QDoubleSpinBox(parent) {
  // Qt binds every value to the range: wide, so that a typed value reaches the range check as it
  // was typed; and rounds it to the decimals: Qt's largest (DBL_MAX_10_EXP + DBL_DIG), so that no
  // small value (h = 10⁻⁷ s) is rounded away.
  setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  setDecimals(std::numeric_limits<double>::max_exponent10 + std::numeric_limits<double>::digits10);
  setKeyboardTracking(false);
}

void NumberField::setStepRange(double lo, double hi) {
  lo_ = lo;
  hi_ = hi;
  setSingleStep((hi - lo) / 100.0);
}

QValidator::State NumberField::validate(QString& text, int& pos) const {
  (void)pos;
  if (parse(text)) return QValidator::Acceptable;
  return could_become_a_number(text) ? QValidator::Intermediate : QValidator::Invalid;
}

double NumberField::valueFromText(const QString& text) const {
  return parse(text).value_or(value());
}

QString NumberField::textFromValue(double value) const {
  return QLocale().toString(value, 'g', digits_);
}

void NumberField::fixup(QString& text) const {
  if (!parse(text)) emit unreadable(text);
}

void NumberField::stepBy(int steps) {
  setValue(std::clamp(value() + steps * singleStep(), lo_, hi_));
  selectAll();
}

}  // namespace vsa::widgets
