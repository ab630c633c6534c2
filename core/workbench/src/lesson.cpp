#include "vsa/workbench/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "vsa/core/keys.hpp"
#include "vsa/core/resources.hpp"

namespace vsa::workbench {

namespace {

using Kind = LessonValue::Kind;

struct Combination {
  const char* word;
  Kind kind;
};
constexpr Combination kCombinations[] = {{"sum", Kind::kSum},
                                         {"difference", Kind::kDifference},
                                         {"product", Kind::kProduct},
                                         {"ratio", Kind::kRatio}};

const LessonValue* find_value(const Lesson& l, const std::string& name) {
  const auto it = std::find_if(l.values.begin(), l.values.end(),
                               [&](const LessonValue& v) { return v.name == name; });
  return it == l.values.end() ? nullptr : &*it;
}

// The {name}s of a text, in order; throws on a brace that is not closed.
std::vector<std::string> placeholders(const std::string& text, const std::string& where) {
  std::vector<std::string> names;
  for (std::size_t open = text.find('{'); open != std::string::npos;
       open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) throw ScenarioError(where + ": a '{' is not closed");
    names.push_back(text.substr(open + 1, close - open - 1));
  }
  return names;
}

LessonValue read_value(const std::string& name, const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw ScenarioError(where + " must be an object");
  LessonValue v;
  v.name = name;
  int sources = 0;
  if (j.contains("key")) {
    ++sources;
    v.kind = Kind::kKey;
    v.path = j["key"].is_string() ? j["key"].get<std::string>() : std::string();
    const ScenarioKey* k = find_scenario_key(v.path);
    if (k == nullptr || (k->type != KeyType::kNumber && k->type != KeyType::kInteger)) {
      throw ScenarioError(where +
                          ": \"key\" must name a number key of the scenario (vsa-sim keys)");
    }
  }
  if (j.contains("metric")) {
    ++sources;
    v.kind = Kind::kMetric;
    if (!j["metric"].is_string()) throw ScenarioError(where + ": \"metric\" must be a string");
    v.path = j["metric"].get<std::string>();
  }
  for (const Combination& c : kCombinations) {
    if (!j.contains(c.word)) continue;
    ++sources;
    v.kind = c.kind;
    const nlohmann::json& ops = j[c.word];
    const std::size_t need = c.kind == Kind::kDifference || c.kind == Kind::kRatio ? 2 : 0;
    if (!ops.is_array() || ops.size() < 2 || (need != 0 && ops.size() != need)) {
      throw ScenarioError(where + ": \"" + c.word + "\" must be an array of " +
                          (need != 0 ? "2" : "at least 2") + " value names");
    }
    for (const auto& op : ops) {
      if (!op.is_string()) throw ScenarioError(where + ": \"" + c.word + "\" names values");
      v.operands.push_back(op.get<std::string>());
    }
  }
  if (sources != 1) {
    throw ScenarioError(where +
                        " needs exactly one of \"key\", \"metric\", \"sum\", \"difference\", "
                        "\"product\", \"ratio\"");
  }
  if (j.contains("run")) {
    if (!j["run"].is_string() || (v.kind != Kind::kKey && v.kind != Kind::kMetric)) {
      throw ScenarioError(where + ": \"run\" is the label of a variant, for a key or a metric");
    }
    v.run = j["run"].get<std::string>();
  }
  if (j.contains("scale")) {
    if (!j["scale"].is_number()) throw ScenarioError(where + ": \"scale\" must be a number");
    v.scale = j["scale"].get<double>();
  }
  if (j.contains("digits")) {
    if (!j["digits"].is_number_integer() || j["digits"].get<int>() < 1 ||
        j["digits"].get<int>() > 15) {
      throw ScenarioError(where + ": \"digits\" must be an integer in [1, 15]");
    }
    v.digits = j["digits"].get<int>();
  }
  for (const auto& [key, value] : j.items()) {
    static const std::vector<std::string> known = {
        "key", "metric", "sum", "difference", "product", "ratio", "run", "scale", "digits"};
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw ScenarioError(where + ": unknown key \"" + key + "\"");
    }
  }
  return v;
}

// True when `name` needs the run's metrics; throws on an unknown operand or a cycle.
bool needs_run(const Lesson& l, const std::string& name, const std::string& origin, int depth = 0) {
  const LessonValue* v = find_value(l, name);
  if (v == nullptr) throw ScenarioError(origin + ": no value \"" + name + "\" in \"values\"");
  if (depth > static_cast<int>(l.values.size())) {
    throw ScenarioError(origin + ": value \"" + name + "\" refers back to itself");
  }
  if (v->kind == Kind::kMetric) return true;
  bool run = false;
  for (const std::string& op : v->operands) run |= needs_run(l, op, origin, depth + 1);
  return run;
}

const Variant& variant_of(const Lesson& l, const LessonValue& v, const Study& study) {
  if (v.run.empty()) {
    if (l.variant >= static_cast<int>(study.variants.size())) {
      throw ScenarioError(l.file + ": the study has no variant " + std::to_string(l.variant));
    }
    return study.variants[static_cast<std::size_t>(l.variant)];
  }
  for (const Variant& var : study.variants) {
    if (var.label == v.run) return var;
  }
  throw ScenarioError(l.file + ": value \"" + v.name + "\": the study has no variant \"" + v.run +
                      "\"");
}

std::optional<double> metric(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* node = &summary;
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string part = path.substr(start, dot - start);
    if (!node->is_object() || !node->contains(part)) return std::nullopt;
    node = &(*node)[part];
    start = dot + 1;
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

// "2.50" → "2.5", "1.00" → "1", as %g writes them (and the Metrics panel shows them).
std::string without_trailing_zeros(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) out += digits[c - '0'];
  return out;
}

}  // namespace

Lesson load_lesson(const std::filesystem::path& file) {
  const std::string origin = file.string();
  std::ifstream in(file);
  if (!in) throw ScenarioError(origin + ": cannot open the file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw ScenarioError(origin + ": not valid JSON (" + e.what() + ")");
  }
  Lesson l;
  l.file = origin;
  auto text = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) {
      throw ScenarioError(origin + ": key \"" + key + "\" must be a string");
    }
    return j[key].get<std::string>();
  };
  l.title = text("title");
  l.study = text("study");
  l.intro = text("intro");
  l.predict = text("predict");
  l.explain = text("explain");
  if (j.contains("variant")) {
    if (!j["variant"].is_number_integer() || j["variant"].get<int>() < 0) {
      throw ScenarioError(origin + ": key \"variant\" must be an integer ≥ 0");
    }
    l.variant = j["variant"].get<int>();
  }
  if (j.contains("values")) {
    if (!j["values"].is_object()) throw ScenarioError(origin + ": \"values\" must be an object");
    for (const auto& [name, value] : j["values"].items()) {
      l.values.push_back(read_value(name, value, origin + ": value \"" + name + "\""));
    }
  }
  for (const LessonValue& v : l.values) needs_run(l, v.name, origin);  // operands exist, no cycle
  for (const auto& [key, body] : {std::pair{"title", &l.title}, std::pair{"intro", &l.intro},
                                  std::pair{"predict", &l.predict}}) {
    for (const std::string& name : placeholders(*body, origin + ": \"" + key + "\"")) {
      if (needs_run(l, name, origin)) {
        throw ScenarioError(origin + ": \"" + key + "\" is shown before the run, so it cannot " +
                            "quote the run's metric {" + name + "} (only \"explain\" can)");
      }
    }
  }
  for (const std::string& name : placeholders(l.explain, origin + ": \"explain\"")) {
    needs_run(l, name, origin);
  }
  return l;
}

std::vector<Lesson> load_lessons(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<Lesson> lessons;
  for (const auto& f : files) lessons.push_back(load_lesson(f));
  return lessons;
}

Study lesson_study(const Lesson& lesson) {
  return load_study(resource_dir() / "studies" / lesson.study);
}

bool lesson_uses_study(const Lesson& lesson, const std::filesystem::path& study_file) {
  if (study_file.empty()) return false;
  std::error_code ea, eb;
  const auto a = std::filesystem::weakly_canonical(resource_dir() / "studies" / lesson.study, ea);
  const auto b = std::filesystem::weakly_canonical(study_file, eb);
  return !ea && !eb && a == b;
}

std::optional<double> lesson_value(const Lesson& lesson, const std::string& name,
                                   const Study& study, const std::vector<MetricsColumn>& metrics) {
  const LessonValue* v = find_value(lesson, name);
  if (v == nullptr) throw ScenarioError(lesson.file + ": no value \"" + name + "\" in \"values\"");
  std::optional<double> x;
  switch (v->kind) {
    case Kind::kKey:
      x = scenario_key(v->path).get(variant_of(lesson, *v, study).scenario);
      break;
    case Kind::kMetric: {
      const std::string& label = variant_of(lesson, *v, study).label;
      for (const MetricsColumn& c : metrics) {
        if (c.label == label) x = metric(c.summary, v->path);
      }
      break;
    }
    default: {
      std::vector<double> ops;
      for (const std::string& op : v->operands) {
        const auto o = lesson_value(lesson, op, study, metrics);
        if (!o) return std::nullopt;
        ops.push_back(*o);
      }
      double r = ops.front();
      for (std::size_t i = 1; i < ops.size(); ++i) {
        if (v->kind == Kind::kSum) r += ops[i];
        if (v->kind == Kind::kDifference) r -= ops[i];
        if (v->kind == Kind::kProduct) r *= ops[i];
        if (v->kind == Kind::kRatio) r /= ops[i];
      }
      x = r;
    }
  }
  if (!x) return std::nullopt;
  return *x * v->scale;
}

std::string fill_lesson_text(const Lesson& lesson, const std::string& text, const Study& study,
                             const std::vector<MetricsColumn>& metrics) {
  std::string out;
  std::size_t done = 0;
  for (std::size_t open = text.find('{'); open != std::string::npos; open = text.find('{', done)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) break;  // load_lesson refused it; show the rest as it is
    out += text.substr(done, open - done);
    const std::string name = text.substr(open + 1, close - open - 1);
    const auto v = lesson_value(lesson, name, study, metrics);
    out += v ? format_lesson_number(*v, find_value(lesson, name)->digits) : "…";
    done = close + 1;
  }
  out += text.substr(done);
  return out;
}

std::string format_lesson_number(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "∞" : "−∞");
  if (v == 0.0) return "0";
  // The exponent after rounding to `digits` (9.996 to 3 digits is 10.0, exponent 1).
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  const std::string sci = buf;
  const std::size_t e = sci.find('e');
  const int exponent = std::stoi(sci.substr(e + 1));
  if (exponent >= -3 && exponent < 5) {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - exponent), v);
    return without_trailing_zeros(buf);
  }
  std::string out = without_trailing_zeros(sci.substr(0, e));
  out += "·10";
  out += superscript(exponent);
  return out;
}

}  // namespace vsa::workbench
