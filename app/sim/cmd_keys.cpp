// vsa-sim keys: every scenario key `vsa-sim run` accepts, from the registry (vsa/core/keys.hpp);
// with --columns, every output column (vsa/core/sample.hpp).
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "vsa/core/keys.hpp"
#include "vsa/core/sample.hpp"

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

// One line per output column: name, symbol, unit, when the CSV has it, doc.
void print_columns(bool markdown) {
  if (markdown) {
    std::cout << columns_markdown();
    return;
  }
  static constexpr const char* kUse[] = {"", " (closed loop)", " (plots only)"};
  for (const SampleColumn& c : kSampleColumns) {
    std::string line(c.name);
    line.resize(10, ' ');
    std::cout << line << c.symbol << " [" << c.unit << "]" << kUse[static_cast<int>(c.use)] << " — "
              << c.doc << '\n';
  }
}

}  // namespace

void register_keys(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "every scenario key with its type, unit, default and doc");
  struct Format {
    bool json = false, markdown = false, columns = false;
  };
  auto format = std::make_shared<Format>();
  auto* json =
      cmd->add_flag("--json", format->json, "a JSON array of {key, type, unit, default, doc, …}");
  auto* markdown =
      cmd->add_flag("--markdown", format->markdown, "the key table of docs/scenarios.md");
  auto* columns = cmd->add_flag("--columns", format->columns,
                                "the output columns (CSV and plots) instead of the keys");
  json->excludes(markdown);
  json->excludes(columns);
  cmd->callback([format] {
    if (format->columns) {
      print_columns(format->markdown);
    } else if (format->json) {
      std::cout << keys_json().dump(2) << '\n';
    } else if (format->markdown) {
      std::cout << keys_markdown();
    } else {
      print_table();
    }
  });
}

}  // namespace vsa::cli
