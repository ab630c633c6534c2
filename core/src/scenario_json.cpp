// Scenario <-> JSON in the public vocabulary of docs/scenarios.md, key by key from the registry
// (vsa/core/keys.hpp).
#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "json_reader.hpp"
#include "vsa/core/keys.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

using detail::JsonReader;
using nlohmann::json;

namespace {

// Where a key lives: "stiffness.geometry" and "E" for "stiffness.geometry.E".
std::pair<std::string, std::string> split_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos) return {"", std::string(path)};
  return {std::string(path.substr(0, dot)), std::string(path.substr(dot + 1))};
}

// One strict reader per object of the scenario, made on first use; finish() checks every object
// for keys that nothing read.
class Readers {
 public:
  Readers(const json& j, const std::string& origin) {
    order_.emplace_back("", JsonReader(j, "", origin));
  }
  JsonReader& at(const std::string& object) {
    for (auto& [path, reader] : order_) {
      if (path == object) return reader;
    }
    const auto [parent, leaf] = split_path(object);
    JsonReader child = at(parent).object(leaf.c_str());
    return order_.emplace_back(object, std::move(child)).second;
  }
  void finish() const {
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) it->second.finish();
  }

 private:
  std::deque<std::pair<std::string, JsonReader>> order_;  // deque: references stay valid
};

// stiffness.table.points: [[x, K], …]
void read_points(JsonReader& r, const char* leaf, Scenario& s) {
  const json& points = r.raw(leaf);
  if (!points.is_array()) r.fail(leaf, "expected an array of [x, K] pairs");
  StiffnessSettings k = s.stiffness.settings();
  k.table.x.clear();
  k.table.K.clear();
  for (const json& p : points) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      r.fail(leaf, "every point must be a pair of numbers [x, K]");
    }
    k.table.x.push_back(p[0].get<double>());
    k.table.K.push_back(p[1].get<double>());
  }
  s.stiffness = StiffnessProfile::from_settings(std::move(k));
}

// Every key of the registry (vsa/core/keys.hpp) that `j` has, into `s`.
void read_keys(const json& j, const std::string& origin, Scenario& s) {
  Readers readers(j, origin);
  for (const ScenarioKey& k : scenario_keys()) {
    const auto [object, leaf_text] = split_path(k.path);
    JsonReader& r = readers.at(object);
    const char* leaf = leaf_text.c_str();
    if (!r.has(leaf)) continue;
    switch (k.type) {
      case KeyType::kNumber:
        k.set(s, r.number(leaf, k.get(s)));
        break;
      case KeyType::kInteger: {
        const int v = r.integer(leaf, static_cast<int>(k.get(s)));
        // Below the range an unsigned field (loop.seed) could not hold it: refuse it here.
        if (v < k.range.lo) r.fail(leaf, "must be >= " + detail::number_text(k.range.lo));
        k.set(s, v);
        break;
      }
      case KeyType::kBoolean:
        k.set(s, r.boolean(leaf, k.get(s) != 0.0) ? 1.0 : 0.0);
        break;
      case KeyType::kChoice:
        k.set(s, static_cast<double>(
                     r.choice_index(leaf, static_cast<std::size_t>(k.get(s)), k.choices)));
        break;
      case KeyType::kString:
        s.*(k.text) = r.string(leaf, s.*(k.text));
        break;
      case KeyType::kPoints:
        read_points(r, leaf, s);
        break;
    }
  }
  readers.finish();
}

}  // namespace

namespace {

// Sets the dotted `key` ("plant.J") of `j` to `value`, creating objects on the way. Every part
// must be non-empty, and every object on the way an object (or absent).
void apply_override(json& j, const std::string& key, json value, const std::string& origin) {
  const auto fail = [&](const std::string& what) {
    throw ScenarioError(detail::scenario_message(origin, key, "cannot override: " + what));
  };
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (parts.back().empty())
      fail("a dotted key has an empty part (a leading, trailing or double dot)");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  json* cur = &j;
  std::string path;
  for (const std::string& part : parts) {
    if (cur->is_null()) *cur = json::object();
    if (!cur->is_object()) {
      fail((path.empty() ? std::string("the scenario") : "'" + path + "'") + " is " +
           cur->type_name() + ", not an object");
    }
    cur = &(*cur)[part];
    path += (path.empty() ? "" : ".") + part;
  }
  *cur = std::move(value);
}

}  // namespace

Scenario parse_scenario(const json& input, const std::string& origin,
                        const std::vector<std::string>& overrides) {
  detail::check_json_depth(input, origin);  // before the copy, which recurses once per level
  json j = input;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ScenarioError(detail::scenario_message(
          origin, "", "override '" + o + "' is not of the form key=value"));
    }
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    json value;
    if (!detail::parse_json_value(text, origin + " (--set " + key + ")", value)) {
      value = text;  // a bare word is a string
      try {
        (void)value.dump();  // what is not UTF-8 could not be written back (summary, session)
      } catch (const json::type_error&) {
        throw ScenarioError(detail::scenario_message(origin, key, "the value is not valid UTF-8"));
      }
    }
    apply_override(j, key, std::move(value), origin);
  }

  Scenario s;
  s.name = origin;
  read_keys(j, origin, s);
  validate(s, origin);
  return s;
}

json key_value_json(const ScenarioKey& k, const Scenario& s) {
  switch (k.type) {
    case KeyType::kNumber:
      return k.get(s);
    case KeyType::kInteger:
      return static_cast<long long>(k.get(s));
    case KeyType::kBoolean:
      return k.get(s) != 0.0;
    case KeyType::kChoice:
      return std::string(k.choices[static_cast<std::size_t>(k.get(s))]);
    case KeyType::kString:
      return s.*(k.text);
    case KeyType::kPoints: {
      const StiffnessTable& t = s.stiffness.table_data();
      json points = json::array();
      for (std::size_t i = 0; i < t.x.size(); ++i) points.push_back({t.x[i], t.K[i]});
      return points;
    }
  }
  return nullptr;
}

json to_json(const Scenario& s) {
  json j = json::object();
  for (const ScenarioKey& k : scenario_keys()) {
    // An empty table is no table: `stiffness.table.points` must have two points when written.
    if (k.type == KeyType::kPoints && s.stiffness.table_data().x.empty()) continue;
    json* object = &j;
    std::string_view rest = k.path;
    for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      object = &(*object)[std::string(rest.substr(0, dot))];
      rest.remove_prefix(dot + 1);
    }
    (*object)[std::string(rest)] = key_value_json(k, s);
  }
  return j;
}

}  // namespace vsa
