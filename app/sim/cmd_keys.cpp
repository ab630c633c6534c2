// vsa-sim keys: every scenario key `vsa-sim run` accepts, from the registry (vsa/core/keys.hpp).
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "commands.hpp"
#include "vsa/core/keys.hpp"

namespace vsa::cli {

namespace {

// One line per key: key, type, unit, default and doc, in columns.
void print_table() {
  const Scenario defaults;
  std::size_t width = 0;
  for (const ScenarioKey& k : scenario_keys()) width = std::max(width, k.path.size());
  for (const ScenarioKey& k : scenario_keys()) {
    std::string line(k.path);
    line.resize(width + 2, ' ');
    line += key_type_text(k);
    if (!k.unit.empty()) line += ", " + std::string(k.unit);
    if (const std::string value = key_value_text(k, defaults); !value.empty()) {
      line += "; default " + value;
    }
    if (const std::string range = key_range_text(k); !range.empty()) line += "; range " + range;
    line += " — " + std::string(k.doc);
    std::cout << line << '\n';
  }
}

}  // namespace

void register_keys(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "every scenario key with its type, unit, default and doc");
  auto format = std::make_shared<std::pair<bool, bool>>();  // --json, --markdown
  auto* json =
      cmd->add_flag("--json", format->first, "a JSON array of {key, type, unit, default, doc, …}");
  auto* markdown =
      cmd->add_flag("--markdown", format->second, "the key table of docs/scenarios.md");
  json->excludes(markdown);
  cmd->callback([format] {
    if (format->first) {
      std::cout << keys_json().dump(2) << '\n';
    } else if (format->second) {
      std::cout << keys_markdown();
    } else {
      print_table();
    }
  });
}

}  // namespace vsa::cli
