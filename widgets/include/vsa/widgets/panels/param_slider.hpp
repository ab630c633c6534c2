#pragma once
// One tunable parameter: symbol, slider, spin box and unit on one row. The slider is linear or
// logarithmic; an optional band (e.g. the LMI-feasible range of X) is drawn on the groove.
// valueChanged is emitted for user changes only, never for setValue.
#include <QWidget>
#include <optional>
#include <utility>

class QDoubleSpinBox;
class QLabel;

namespace vsa::widgets {

class BandSlider;

struct ParamSpec {
  QString symbol;   // paper notation, e.g. "k_p2"
  QString unit;     // e.g. "N·m·s/rad"
  QString tooltip;  // what the parameter is, with the equation it enters
  double min = 0.0;
  double max = 1.0;
  bool log = false;  // logarithmic slider (min > 0)
  int decimals = 3;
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
  static constexpr int kSteps = 1000;

 signals:
  void valueChanged(double value);

 private:
  int toSlider(double v) const;
  double fromSlider(int pos) const;

  ParamSpec spec_;
  BandSlider* slider_ = nullptr;
  QDoubleSpinBox* spin_ = nullptr;
  std::optional<std::pair<double, double>> band_;
};

}  // namespace vsa::widgets
