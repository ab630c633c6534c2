#pragma once
// A slider for one scenario key: its symbol, unit, doc, range and whether it restarts the run come
// from the key registry (vsa/core/keys.hpp). A user's change is emitted as the edit
// "controller.kp1 = 1500", named by the key as messages and files name it; the object name is the
// key's path, so a test finds the slider a user sees by the key it sets.
#include <string_view>

#include "vsa/core/keys.hpp"
#include "vsa/widgets/panels/param_slider.hpp"
#include "vsa/widgets/panels/scenario_edit.hpp"

namespace vsa::widgets {

class KeySlider : public ParamSlider {
  Q_OBJECT

 public:
  // `path` must be a number key with a slider range (a typo throws std::logic_error).
  explicit KeySlider(std::string_view path, QWidget* parent = nullptr);
  const ScenarioKey& key() const { return key_; }
  // The key's value in `s`; enabled while the model uses the key (its in-use rule).
  void show(const Scenario& s);

 signals:
  void edited(const vsa::widgets::ScenarioEdit& edit);

 private:
  KeySlider(const ScenarioKey& key, QWidget* parent);  // `key` checked by slider_key

  const ScenarioKey& key_;
};

// The spec of a key's slider: the paper's symbol, unit, doc with the key's path, slider range.
ParamSpec key_spec(const ScenarioKey& key);

}  // namespace vsa::widgets
