// The registry as text for people and tools: `vsa-sim keys` and the key table of
// docs/scenarios.md.
#include <nlohmann/json.hpp>
#include <string>

#include "vsa/core/keys.hpp"

namespace vsa {

nlohmann::json keys_json() {
  const Scenario defaults;
  nlohmann::json keys = nlohmann::json::array();
  for (const ScenarioKey& k : scenario_keys()) {
    nlohmann::json j = {{"key", k.path},
                        {"type", key_type_text(k)},
                        {"unit", k.unit},
                        {"default", key_value_json(k, defaults)},
                        {"doc", k.doc}};
    if (!k.symbol.empty()) j["symbol"] = k.symbol;
    if (const std::string range = key_range_text(k); !range.empty()) j["range"] = range;
    if (k.type == KeyType::kChoice) j["choices"] = k.choices;
    keys.push_back(std::move(j));
  }
  return keys;
}

std::string keys_markdown() {
  const Scenario defaults;
  // A '|' inside a cell would end it (the choices, |A| ≤ K0): it is escaped.
  const auto cell = [](std::string text) {
    for (std::size_t i = text.find('|'); i != std::string::npos; i = text.find('|', i + 2)) {
      text.replace(i, 1, "\\|");
    }
    return text;
  };
  std::string md = "| key | type | unit | default | range | symbol | meaning |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const ScenarioKey& k : scenario_keys()) {
    const std::string value = key_value_text(k, defaults);
    md += "| `" + std::string(k.path) + "` | " + cell(key_type_text(k)) + " | " +
          std::string(k.unit) + " | " + (value.empty() ? "" : "`" + value + "`") + " | " +
          key_range_text(k) + " | " + std::string(k.symbol) + " | " + cell(std::string(k.doc)) +
          " |\n";
  }
  return md;
}

}  // namespace vsa
