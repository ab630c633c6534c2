#pragma once
// One change made in a control panel, as a function on a scenario: the window applies it to the
// live run and to every variant of the open study, so a study's variants keep their differences.
#include <QMetaType>
#include <QString>
#include <functional>

#include "vsa/core/scenario.hpp"

namespace vsa::widgets {

struct ScenarioEdit {
  QString what;                          // for messages, e.g. "k_p2 = 50"
  std::function<void(Scenario&)> apply;  // changes only what the control shows
  bool restart = false;                  // not live-tunable (integrator, step, duration)
};

}  // namespace vsa::widgets

Q_DECLARE_METATYPE(vsa::widgets::ScenarioEdit)
