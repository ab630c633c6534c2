// Studies: a base scenario, labelled variants ("set" overrides) and the plots that show them.
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <string_view>

#include "json_reader.hpp"
#include "vsa/core/sample.hpp"
#include "vsa/core/scenario.hpp"

namespace vsa {

using nlohmann::json;

namespace {

json read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file.string() + ": cannot read the file");
  return detail::parse_json_text(text.str(), file.string());
}

// A plot's column: one of the columns of sample.hpp, or the message lists them.
void check_column(const detail::JsonReader& p, const char* key, const std::string& name) {
  if (find_sample_column(name)) return;
  std::string valid;
  for (const SampleColumn& c : kSampleColumns) {
    valid += (valid.empty() ? "" : ", ") + std::string(c.name);
  }
  p.fail(key, "unknown column '" + name + "' (valid: " + valid + ")");
}

// A variant's "set": {"friction.enabled": false, …} as key=value overrides.
std::vector<std::string> set_overrides(const json& set, const std::string& origin,
                                       const std::string& key) {
  if (!set.is_object()) {
    throw ScenarioError(detail::scenario_message(origin, key, "expected an object of overrides"));
  }
  std::vector<std::string> out;
  for (const auto& [k, v] : set.items()) out.push_back(k + "=" + v.dump());
  return out;
}

}  // namespace

Study parse_study(const json& j, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  detail::check_json_depth(j, origin);  // variants' "set" values are dumped (recursively)
  Study study;
  if (!j.is_object() || !j.contains("base")) {
    Scenario s = parse_scenario(j, origin, overrides);
    study.name = study.title = s.name;
    study.variants.push_back({s.name, std::move(s)});
    return study;
  }
  detail::JsonReader r(j, "", origin);
  {
    detail::JsonReader meta = r.object("study");
    study.name = meta.string("name", origin);
    study.title = meta.string("title", study.name);
    study.description = meta.string("description", "");
    (void)meta.string("figure", "");
    meta.finish();
  }
  const json& base = r.raw("base");
  if (!r.has("variants")) {
    study.variants.push_back({study.name, parse_scenario(base, origin, overrides)});
  } else {
    const json& variants = r.raw("variants");
    if (!variants.is_array() || variants.empty()) r.fail("variants", "expected a non-empty array");
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const std::string key = "variants[" + std::to_string(i) + "]";
      detail::JsonReader v(variants[i], key, origin);
      const std::string label = v.string("label", "variant " + std::to_string(i + 1));
      std::vector<std::string> sets;
      if (v.has("set")) sets = set_overrides(v.raw("set"), origin, key + ".set");
      v.finish();
      sets.insert(sets.end(), overrides.begin(), overrides.end());  // the caller's --set wins
      Scenario s = parse_scenario(base, origin + " (" + label + ")", sets);
      s.name = label;
      study.variants.push_back({label, std::move(s)});
    }
  }
  if (r.has("plots")) {
    const json& plots = r.raw("plots");
    if (!plots.is_array()) r.fail("plots", "expected an array");
    for (std::size_t i = 0; i < plots.size(); ++i) {
      study.plots.push_back(parse_plot_spec(plots[i], "plots[" + std::to_string(i) + "]", origin));
    }
  }
  r.finish();
  return study;
}

PlotSpec parse_plot_spec(const json& j, const std::string& where, const std::string& origin) {
  detail::JsonReader p(j, where, origin);
  PlotSpec spec;
  spec.title = p.string("title", "");
  spec.x = p.string("x", "t");
  check_column(p, "x", spec.x);
  const auto columns = [&](const char* key, std::vector<std::string>& out) {
    const json& names = p.raw(key);
    if (!names.is_array()) p.fail(key, "expected an array of column names");
    for (const json& name : names) {
      if (!name.is_string()) p.fail(key, "column names must be strings");
      out.push_back(name.get<std::string>());
      check_column(p, key, out.back());
    }
  };
  columns("y", spec.y);
  if (p.has("y2")) columns("y2", spec.y2);
  p.finish();
  return spec;
}

json to_json(const PlotSpec& p) {
  json j{{"title", p.title}, {"y", p.y}, {"x", p.x}};
  if (!p.y2.empty()) j["y2"] = p.y2;
  return j;
}

Study parse_study_text(std::string_view text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
  return parse_study(detail::parse_json_text(text, origin), origin, overrides);
}

Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return parse_study(read_file(file), file.string(), overrides);
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  return parse_scenario(read_file(file), file.string(), overrides);
}

}  // namespace vsa
