#pragma once
// The typed half of a ParamSlider: a spin box that reads any finite number, in the user's locale
// or the C locale and in scientific notation ("1e-6"), and shows values as %g does. It does not
// clamp what is typed to a range (Qt's spin box would, without a word): the ParamSlider checks the
// range and says why a value is refused. Text that is not a number is reported by unreadable().
#include <QDoubleSpinBox>

namespace vsa::widgets {

class NumberField : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit NumberField(QWidget* parent = nullptr);
  // The arrows and the wheel step within [lo, hi]; typed values may leave it.
  void setStepRange(double lo, double hi);
  void setSignificantDigits(int digits) { digits_ = digits; }

  QValidator::State validate(QString& text, int& pos) const override;
  double valueFromText(const QString& text) const override;
  QString textFromValue(double value) const override;
  void fixup(QString& text) const override;
  void stepBy(int steps) override;

 signals:
  // Return or leaving the field with `text` that is not a number; the field shows its value again.
  void unreadable(const QString& text) const;

 private:
  double lo_ = 0.0, hi_ = 1.0;
  int digits_ = 6;
};

}  // namespace vsa::widgets
