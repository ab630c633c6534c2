#include "vsa/control/controller.hpp"

#include "vsa/control/laws.hpp"

namespace vsa::control {

namespace {
ControllerGains no_law() {
  ControllerGains g;
  g.type = ControllerType::kNone;
  return g;
}
}  // namespace

Controller::Controller(const ControllerModel& model)
    : gains_(no_law()), model_(model), observer_(gains_.X, model.J) {}

Command Controller::update(const Measurement& y, const ReferenceSample& r, double dt) {
  switch (gains_.type) {
    case ControllerType::kNone:
      return {};
    case ControllerType::kPd:
      return pd_law(gains_, y, r);
    case ControllerType::kSmc:
      return smc_law(gains_, model_, nullptr, y, r, dt);
    case ControllerType::kDobSmc:
      return smc_law(gains_, model_, &observer_, y, r, dt);
  }
  return {};
}

GainStatus Controller::set_gains(const ControllerGains& g) {
  const GainStatus status = validate_gains(g);
  if (!status.ok()) return status;
  if (g.type == ControllerType::kNone) return {GainError::kNoLaw, GainField::kType};
  if (g.type != gains_.type) observer_.reset();
  gains_ = g;
  observer_.set_gain(g.X, model_.J);
  return status;
}

void Controller::set_model(const ControllerModel& m) {
  model_ = m;
  observer_.set_gain(gains_.X, m.J);
}

}  // namespace vsa::control
