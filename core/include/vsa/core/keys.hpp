#pragma once
// Every scenario key, declared once (core/src/keys.cpp): its dotted path, type, unit, the paper's
// symbol, a one-line doc, the per-field rule (a range, checked while the key is in use) and the
// range a panel's slider offers. The table drives JSON reading and writing (scenarios, sessions),
// per-field validation, the panels' rows and sliders, `vsa-sim keys` and the key table of
// docs/scenarios.md. Rules across fields (T_s ≥ T_c, r > r_t, multiples of dt, torque feasibility,
// the LMI) stay hand-written in core/src/scenario_validate.cpp. Defaults are those of a
// default-constructed Scenario (read through `get`), so they too are written once.
#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>

#include "vsa/core/scenario.hpp"

namespace vsa {

enum class KeyType {
  kNumber,   // double
  kInteger,  // int, read only from JSON integers
  kBoolean,
  kChoice,  // one of `choices`, stored as the index into them
  kString,
  kPoints,  // stiffness.table.points: [[x, K], …], read and written by hand
};

// [lo, hi], or (lo, hi] when lo_open.
struct ValueRange {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
};

// What a panel's slider offers for a number (none when lo == hi).
struct SliderRange {
  double lo = 0.0;
  double hi = 0.0;
  bool log = false;  // logarithmic (lo > 0)
  int decimals = 3;  // of the spin box
};

struct ScenarioKey {
  std::string_view path{};  // "plant.K_a"
  KeyType type = KeyType::kNumber;
  std::string_view unit{};                      // SI unit, "" when unitless
  std::string_view symbol{};                    // the paper's notation, UTF-8 ("K_a", "δ0")
  std::string_view doc{};                       // one line, with the equation the key enters
  ValueRange range{};                           // kNumber, kInteger
  SliderRange slider{};                         // kNumber shown on a slider
  std::span<const std::string_view> choices{};  // kChoice, in enum order
  bool (*in_use)(const Scenario&) = nullptr;    // the range is checked only when this holds
  // kNumber and kInteger: the value; kBoolean: 0 or 1; kChoice: the index into `choices`.
  double (*get)(const Scenario&) = nullptr;
  void (*set)(Scenario&, double) = nullptr;
  std::string Scenario::*text = nullptr;  // kString
  bool restarts_run = false;              // not live-tunable: a change restarts the live run

  bool has_slider() const { return slider.hi > slider.lo; }
};

// The x of a stiffness table's point (the K of a point has the range of the points key).
inline constexpr ValueRange kTablePointXRange{-1e6, 1e6, false};

// Every key `vsa-sim run` accepts, grouped by object, in the order docs/scenarios.md lists them.
std::span<const ScenarioKey> scenario_keys();
// The key at `path`, or nullptr.
const ScenarioKey* find_scenario_key(std::string_view path);
// The key at `path`; throws std::logic_error when there is none (a typo in code, not in input).
const ScenarioKey& scenario_key(std::string_view path);

// "number", "integer", "bool", "string", "constant | sine | …", "[[x, K], …]"
std::string key_type_text(const ScenarioKey& k);
// "[0, 100]" / "(0, 1e+07]" (numbers that read back exactly).
std::string range_text(const ValueRange& r);
// The same for a key ("x [-1e+06, 1e+06], K [0, 1e+06]" for the points), "" without a range.
std::string key_range_text(const ScenarioKey& k);
// The key's value in `s` as text: "0.018433", "true", "sine", "\"fig2\"", "" for points.
std::string key_value_text(const ScenarioKey& k, const Scenario& s);
// The same as JSON, as a scenario file writes it (core/src/scenario_json.cpp).
nlohmann::json key_value_json(const ScenarioKey& k, const Scenario& s);

// `vsa-sim keys --json`: an array of {key, type, unit, default, doc, symbol, range, choices}.
nlohmann::json keys_json();
// The key table of docs/scenarios.md, one row per key (a test checks the docs against it).
std::string keys_markdown();

}  // namespace vsa
