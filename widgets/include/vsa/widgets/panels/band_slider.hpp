#pragma once
// A horizontal QSlider that paints an allowed band (fractions 0…1 of its range) on its groove.
#include <QSlider>
#include <optional>
#include <utility>

namespace vsa::widgets {

class BandSlider : public QSlider {
  Q_OBJECT

 public:
  explicit BandSlider(QWidget* parent = nullptr) : QSlider(Qt::Horizontal, parent) {}
  void setBand(std::optional<std::pair<double, double>> fractions) {
    band_ = fractions;
    update();
  }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::optional<std::pair<double, double>> band_;
};

}  // namespace vsa::widgets
