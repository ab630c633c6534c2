#pragma once
// Strict reading of a JSON object: typed, finite, and every key accounted for (private to core).
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "vsa/core/scenario.hpp"

namespace vsa::detail {

class JsonReader {
 public:
  // `path` is the dotted key of this object ("" at the top), `origin` the file for messages.
  JsonReader(const nlohmann::json& j, std::string path, const std::string& origin);

  bool has(const char* key) const { return j_.contains(key); }
  // An absent key is `current`; a value that is not an int (or beyond int) fails with the key.
  double number(const char* key, double current);
  int integer(const char* key, int current);
  bool boolean(const char* key, bool current);
  std::string string(const char* key, const std::string& current);
  // The index of the value among `options`; an unknown value fails naming them.
  std::size_t choice_index(const char* key, std::size_t current,
                           std::span<const std::string_view> options);
  JsonReader object(const char* key);          // an absent key reads as an empty object
  const nlohmann::json& raw(const char* key);  // marks the key used; fails when it is absent
  // Throws for the first key that nothing read.
  void finish() const;

  [[noreturn]] void fail(const char* key, const std::string& what) const;
  std::string key_path(const char* key) const;

 private:
  const nlohmann::json& j_;
  std::string path_;
  const std::string& origin_;
  std::set<std::string> used_;
};

// "origin: key 'path': what"
std::string scenario_message(const std::string& origin, const std::string& key,
                             const std::string& what);

// The shortest text that reads back as exactly `v` ("0.1", "1e+308", "3.9493588689615936").
std::string number_text(double v);

// JSON text -> value, refusing what nlohmann would accept silently or what could exhaust the
// stack later: objects and arrays nested deeper than kMaxJsonDepth, and duplicate keys in an
// object (nlohmann keeps the last). Throws ScenarioError naming `origin` and the key.
inline constexpr int kMaxJsonDepth = 64;
nlohmann::json parse_json_text(std::string_view text, const std::string& origin);
// For JSON built elsewhere (a session file, a bench log's sidecar): throws ScenarioError when `j`
// nests deeper than kMaxJsonDepth, walking it without recursion (copying or dumping it would
// recurse once per level).
void check_json_depth(const nlohmann::json& j, const std::string& origin);
// The same, but text that is not JSON returns false (and where it stopped) instead of throwing.
bool parse_json_value(std::string_view text, const std::string& origin, nlohmann::json& out,
                      std::size_t* error_byte = nullptr);

}  // namespace vsa::detail
