#pragma once
// One change made in a control panel, as a function on a scenario: the model applies it to the
// live run and to every variant of the open study, so a study's variants keep their differences.
#include <QMetaType>
#include <QString>
#include <functional>

#include "vsa/core/scenario.hpp"
#include "vsa/workbench/study_document.hpp"

namespace vsa::widgets {

struct ScenarioEdit {
  QString what;                          // for messages, e.g. "k_p2 = 50"
  std::function<void(Scenario&)> apply;  // changes only what the control shows
  bool restart = false;                  // not live-tunable (integrator, step, duration)
};

// The same edit as the model takes it.
inline workbench::Edit to_model(const ScenarioEdit& edit) {
  return {edit.what.toStdString(), edit.apply, edit.restart};
}

}  // namespace vsa::widgets

Q_DECLARE_METATYPE(vsa::widgets::ScenarioEdit)
