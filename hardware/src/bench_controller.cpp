#include "vsa/hardware/bench_controller.hpp"

#include <stdexcept>

namespace vsa::hw {

namespace {
std::unique_ptr<Controller> make_law(const ControllerGains& gains, const ControllerModel& model) {
  if (gains.type == ControllerType::kNone) {
    throw std::invalid_argument("bench mode needs a control law (PD, SMC or DOB-SMC)");
  }
  return make_controller(gains, model);
}
}  // namespace

BenchController::BenchController(const ControllerGains& gains, const ControllerModel& model)
    : model_(model), type_(gains.type), law_(make_law(gains, model)) {}

Command BenchController::update(const Measurement& y, const ReferenceSample& r, double dt) {
  return law_->update(y, r, dt);
}

void BenchController::reset() {
  law_->reset();
}

void BenchController::set_gains(const ControllerGains& gains) {
  if (gains.type == type_) {
    law_->set_gains(gains);
    return;
  }
  auto law = make_law(gains, model_);  // throws before anything changes
  law->reset();
  law_ = std::move(law);
  type_ = gains.type;
}

void BenchController::set_model(const ControllerModel& model) {
  model_ = model;
  law_->set_model(model);
}

}  // namespace vsa::hw
