#include "vsa/widgets/panels/key_slider.hpp"

#include <stdexcept>
#include <string>

#include "vsa/widgets/utf8.hpp"

namespace vsa::widgets {

namespace {

const ScenarioKey& slider_key(std::string_view path) {
  const ScenarioKey& k = scenario_key(path);
  if (k.type != KeyType::kNumber || !k.has_slider()) {
    throw std::logic_error("scenario key " + std::string(path) + " has no slider range");
  }
  return k;
}

}  // namespace

ParamSpec key_spec(const ScenarioKey& key) {
  ParamSpec spec;
  spec.name = utf8(key.path);
  spec.symbol = utf8(key.symbol.empty() ? key.path : key.symbol);
  spec.unit = utf8(key.unit);
  spec.tooltip =
      QStringLiteral("%1<br><tt>%2</tt>%3")
          .arg(utf8(key.doc), utf8(key.path),
               key.restarts_run ? QObject::tr("; changing it restarts the run") : QString());
  spec.min = key.slider.lo;
  spec.max = key.slider.hi;
  spec.log = key.slider.log;
  spec.decimals = key.slider.decimals;
  return spec;
}

KeySlider::KeySlider(std::string_view path, QWidget* parent)
    : KeySlider(slider_key(path), parent) {}

KeySlider::KeySlider(const ScenarioKey& key, QWidget* parent)
    : ParamSlider(key_spec(key), parent), key_(key) {
  setObjectName(utf8(key_.path));
  connect(this, &ParamSlider::valueChanged, this, [this](double v) {
    emit edited({QStringLiteral("%1 = %2").arg(utf8(key_.path)).arg(v, 0, 'g', 5),
                 [set = key_.set, v](Scenario& s) { set(s, v); }, key_.restarts_run});
  });
}

void KeySlider::show(const Scenario& s) {
  setValue(key_.get(s));
  setEnabled(key_.in_use(s));
}

}  // namespace vsa::widgets
