#pragma once
// One tunable parameter: symbol, slider, number field and unit on one row. The slider is linear or
// logarithmic; an optional band (e.g. the LMI-feasible range of X) is drawn on the groove.
// valueChanged is emitted for user changes only, never for setValue. A typed value outside
// [min, max], or text that is not a number, is refused with a message under the row naming the
// parameter, the value and the range; the field shows the value in effect again.
#include <QWidget>
#include <optional>
#include <utility>

class QLabel;

namespace vsa::widgets {

class BandSlider;
class NumberField;

struct ParamSpec {
  QString name;     // what messages call it, e.g. "controller.kp2"
  QString symbol;   // paper notation, e.g. "k_p2"
  QString unit;     // e.g. "N·m·s/rad"
  QString tooltip;  // what the parameter is, with the equation it enters
  double min = 0.0;
  double max = 1.0;
  bool log = false;  // logarithmic slider (min > 0)
  int decimals = 3;  // a slider position's value is rounded to these decimals
};

class ParamSlider : public QWidget {
  Q_OBJECT

 public:
  explicit ParamSlider(const ParamSpec& spec, QWidget* parent = nullptr);

  double value() const;
  void setValue(double v);
  // Draws [lo, hi] as the allowed band on the slider; nullopt removes it.
  void setBand(std::optional<std::pair<double, double>> band);
  std::optional<std::pair<double, double>> band() const;
  const ParamSpec& spec() const { return spec_; }
  // Moves the slider as a user would (tests drive the GUI through this).
  void setSliderPosition(int position);
  int sliderPosition() const;
  NumberField* field() const { return spin_; }
  // Why the last typed value was refused; empty after an accepted change.
  QString refusal() const;
  static constexpr int kSteps = 1000;

 signals:
  void valueChanged(double value);
  void refused(const QString& why);

 private:
  int toSlider(double v) const;
  double fromSlider(int pos) const;
  void refuse(const QString& why);
  void typed(double v);

  ParamSpec spec_;
  BandSlider* slider_ = nullptr;
  NumberField* spin_ = nullptr;
  QLabel* refusal_ = nullptr;
  double shown_ = 0.0;  // the value in effect (the field shows it again after a refusal)
  std::optional<std::pair<double, double>> band_;
};

}  // namespace vsa::widgets
