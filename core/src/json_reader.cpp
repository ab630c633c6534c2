#include "json_reader.hpp"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

#include "vsa/core/keys.hpp"

namespace vsa::detail {

using nlohmann::json;

std::string scenario_message(const std::string& origin, const std::string& key,
                             const std::string& what) {
  std::string msg = origin.empty() ? std::string("scenario") : origin;
  if (!key.empty()) msg += ": key '" + key + "'";
  return msg + ": " + what;
}

std::string number_text(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {

// Where the callback parser is: one frame per open object or array, for the key path.
struct Frame {
  bool object = false;
  std::set<std::string> keys;  // objects: the keys seen so far
  std::string key;             // objects: the key whose value is being read
  std::size_t index = 0;       // arrays: the element being read
};

std::string frame_path(const std::vector<Frame>& frames) {
  std::string path;
  for (const Frame& f : frames) {
    if (f.object) {
      path += (path.empty() ? "" : ".") + f.key;
    } else {
      path += "[" + std::to_string(f.index) + "]";
    }
  }
  return path;
}

}  // namespace

bool parse_json_value(std::string_view text, const std::string& origin, json& out,
                      std::size_t* error_byte) {
  std::vector<Frame> frames;
  const auto element_done = [&frames] {
    if (!frames.empty() && !frames.back().object) ++frames.back().index;
  };
  const json::parser_callback_t cb = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        // `depth` counts the enclosing containers: this one is at level depth + 1.
        if (depth >= kMaxJsonDepth) {
          throw ScenarioError(scenario_message(origin, frame_path(frames),
                                               "objects and arrays are nested deeper than " +
                                                   std::to_string(kMaxJsonDepth) +
                                                   " levels (the limit)"));
        }
        frames.push_back(Frame{event == json::parse_event_t::object_start, {}, {}, 0});
        break;
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) {
          throw ScenarioError(
              scenario_message(origin, frame_path(frames),
                               "duplicate key (it appears more than once in the same object)"));
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        element_done();
        break;
      case json::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    out = json::parse(text.begin(), text.end(), cb);
    return true;
  } catch (const json::parse_error& e) {
    if (error_byte) *error_byte = e.byte;
    return false;
  } catch (const json::out_of_range&) {  // 406: a number beyond a double, such as 1e400
    if (error_byte) *error_byte = 0;
    return false;
  }
}

json parse_json_text(std::string_view text, const std::string& origin) {
  json j;
  std::size_t byte = 0;
  if (!parse_json_value(text, origin, j, &byte)) {
    throw ScenarioError((origin.empty() ? std::string("scenario") : origin) + ": not valid JSON " +
                        (byte > 0 ? "(at byte " + std::to_string(byte) + ")"
                                  : std::string("(a number beyond the range of a double)")));
  }
  return j;
}

void check_json_depth(const json& j, const std::string& origin) {
  std::vector<std::pair<const json*, int>> todo{{&j, 1}};  // a container and its level
  while (!todo.empty()) {
    const auto [node, level] = todo.back();
    todo.pop_back();
    if (!node->is_structured()) continue;
    if (level > kMaxJsonDepth) {
      throw ScenarioError((origin.empty() ? std::string("scenario") : origin) +
                          ": objects and arrays are nested deeper than " +
                          std::to_string(kMaxJsonDepth) + " levels (the limit)");
    }
    for (const json& child : *node) todo.emplace_back(&child, level + 1);
  }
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
  if (!has(key)) fail(key, "is required");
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
  const bool fits = v.is_number_unsigned()
                        ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                        : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
  if (!fits) {
    const ScenarioKey* k = find_scenario_key(key_path(key));
    fail(key, (k ? "must be an integer in " + key_range_text(*k)
                 : std::string("must be an integer in [") + std::to_string(INT_MIN) + ", " +
                       std::to_string(INT_MAX) + "]") +
                  " (got " + v.dump() + ")");
  }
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

std::size_t JsonReader::choice_index(const char* key, std::size_t current,
                                     std::span<const std::string_view> options) {
  if (!has(key)) return current;
  const std::string value = string(key, "");
  std::string names;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (value == options[i]) return i;
    names += (names.empty() ? "" : ", ") + std::string(options[i]);
  }
  fail(key, "unknown value \"" + value + "\" (expected one of: " + names + ")");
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
