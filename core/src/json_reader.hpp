#pragma once
// Strict reading of a JSON object: typed, finite, and every key accounted for (private to core).
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

#include "vsa/core/scenario.hpp"

namespace vsa::detail {

class JsonReader {
 public:
  // `path` is the dotted key of this object ("" at the top), `origin` the file for messages.
  JsonReader(const nlohmann::json& j, std::string path, const std::string& origin);

  bool has(const char* key) const { return j_.contains(key); }
  double number(const char* key, double current);
  int integer(const char* key, int current);
  bool boolean(const char* key, bool current);
  std::string string(const char* key, const std::string& current);
  template <class E>
  E choice(const char* key, E current, std::initializer_list<std::pair<const char*, E>> options);
  JsonReader object(const char* key);          // an absent key reads as an empty object
  const nlohmann::json& raw(const char* key);  // marks the key used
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

template <class E>
E JsonReader::choice(const char* key, E current,
                     std::initializer_list<std::pair<const char*, E>> options) {
  if (!has(key)) return current;
  const std::string value = string(key, "");
  std::string names;
  for (const auto& [name, e] : options) {
    if (value == name) return e;
    names += names.empty() ? name : std::string(", ") + name;
  }
  fail(key, "unknown value \"" + value + "\" (expected one of: " + names + ")");
}

// "origin: key 'path': what"
std::string scenario_message(const std::string& origin, const std::string& key,
                             const std::string& what);

}  // namespace vsa::detail
