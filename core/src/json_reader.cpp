#include "json_reader.hpp"

#include <cmath>

namespace vsa::detail {

std::string scenario_message(const std::string& origin, const std::string& key,
                             const std::string& what) {
  std::string msg = origin.empty() ? std::string("scenario") : origin;
  if (!key.empty()) msg += ": key '" + key + "'";
  return msg + ": " + what;
}

JsonReader::JsonReader(const nlohmann::json& j, std::string path, const std::string& origin)
    : j_(j), path_(std::move(path)), origin_(origin) {
  if (!j_.is_object()) {
    throw ScenarioError(
        scenario_message(origin_, path_, "expected an object, got " + std::string(j_.type_name())));
  }
}

std::string JsonReader::key_path(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void JsonReader::fail(const char* key, const std::string& what) const {
  throw ScenarioError(scenario_message(origin_, key_path(key), what));
}

const nlohmann::json& JsonReader::raw(const char* key) {
  used_.insert(key);
  return j_.at(key);
}

double JsonReader::number(const char* key, double current) {
  if (!has(key)) return current;
  const nlohmann::json& v = raw(key);
  if (!v.is_number()) fail(key, "expected a number, got " + std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite");
  return d;
}

int JsonReader::integer(const char* key, int current) {
  if (!has(key)) return current;
  const nlohmann::json& v = raw(key);
  if (!v.is_number_integer()) fail(key, "expected an integer, got " + std::string(v.type_name()));
  return v.get<int>();
}

bool JsonReader::boolean(const char* key, bool current) {
  if (!has(key)) return current;
  const nlohmann::json& v = raw(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + std::string(v.type_name()));
  return v.get<bool>();
}

std::string JsonReader::string(const char* key, const std::string& current) {
  if (!has(key)) return current;
  const nlohmann::json& v = raw(key);
  if (!v.is_string()) fail(key, "expected a string, got " + std::string(v.type_name()));
  return v.get<std::string>();
}

JsonReader JsonReader::object(const char* key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  if (!has(key)) return JsonReader(kEmpty, key_path(key), origin_);
  return JsonReader(raw(key), key_path(key), origin_);
}

void JsonReader::finish() const {
  for (const auto& [key, value] : j_.items()) {
    if (!used_.count(key)) {
      throw ScenarioError(scenario_message(origin_, key_path(key.c_str()), "unknown key"));
    }
  }
}

}  // namespace vsa::detail
