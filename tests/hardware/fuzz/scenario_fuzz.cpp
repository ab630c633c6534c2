// libFuzzer target for the scenario and study reader: arbitrary bytes as a study or scenario file
// (JSON text), optionally followed by a NUL and "--set" overrides, one per line. The reader must
// either return a valid study or throw ScenarioError: any other exception, a crash, a leak or a
// hang is a bug. A study it accepts must round-trip through to_json.
// Built and run by scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = all.find('\0');
  const std::string_view text = all.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string_view::npos) {
    std::string_view rest = all.substr(nul + 1);
    while (!rest.empty()) {
      const std::size_t nl = rest.find('\n');
      sets.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    }
  }
  vsa::Study study;
  try {
    study = vsa::parse_study_text(text, "fuzz.json", sets);
  } catch (const vsa::ScenarioError&) {
    return 0;  // refused with a message: the expected outcome for most inputs
  }
  if (study.variants.empty()) __builtin_trap();
  for (const vsa::Variant& v : study.variants) {
    // What was accepted is valid, and reads back as itself.
    vsa::validate(v.scenario, "fuzz");
    const nlohmann::json j = vsa::to_json(v.scenario);
    const vsa::Scenario back = vsa::parse_scenario(j, "round trip");
    if (vsa::to_json(back) != j) __builtin_trap();
  }
  return 0;
}
