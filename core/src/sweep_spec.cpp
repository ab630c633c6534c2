#include "vsa/core/sweep_spec.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "vsa/core/constants.hpp"

namespace vsa::sweep {

namespace {

std::string in_quotes(std::string_view s) {
  return "'" + std::string(s) + "'";
}

// A finite number, the whole of `text` (no NaN, no infinity, nothing after it).
double parse_number(std::string_view text, std::string_view what, std::string_view option) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
    throw SpecError(std::string(option) + ": " + std::string(what) + " " + in_quotes(text) +
                    " is not a number");
  }
  if (!std::isfinite(v)) {
    throw SpecError(std::string(option) + ": " + std::string(what) + " " + in_quotes(text) +
                    " is not finite");
  }
  return v;
}

std::size_t parse_count(std::string_view text, std::string_view what, std::string_view option) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || n == 0 ||
      n > kMaxAxisCount) {
    throw SpecError(std::string(option) + ": " + std::string(what) + " " + in_quotes(text) +
                    " must be an integer from 1 to " + std::to_string(kMaxAxisCount));
  }
  return n;
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == sep) {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

// KEY=REST: the key must be a number or integer key of the registry.
const ScenarioKey& split_key(std::string_view text, std::string_view option, std::string_view form,
                             std::string_view& rest) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw SpecError(std::string(option) + " " + in_quotes(text) + ": expected " +
                    std::string(form));
  }
  const std::string_view path = text.substr(0, eq);
  rest = text.substr(eq + 1);
  const ScenarioKey* key = find_scenario_key(path);
  if (key == nullptr) {
    throw SpecError(std::string(option) + ": unknown key " + in_quotes(path) +
                    " (vsa-sim keys lists them)");
  }
  if (key->type != KeyType::kNumber && key->type != KeyType::kInteger) {
    throw SpecError(std::string(option) + ": key " + in_quotes(path) + " is " +
                    key_type_text(*key) + "; a sweep varies number and integer keys");
  }
  return *key;
}

bool is_integer(double v) {
  return std::floor(v) == v;
}

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijection with full avalanche.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double GridAxis::value(std::size_t k) const {
  if (n == 1 || k == 0) return from;
  if (k == n - 1) return to;
  return from + (to - from) * (static_cast<double>(k) / static_cast<double>(n - 1));
}

GridAxis parse_grid_axis(std::string_view text) {
  constexpr std::string_view kForm = "KEY=FROM:TO:N";
  std::string_view rest;
  GridAxis axis;
  axis.key = &split_key(text, "--grid", kForm, rest);
  const auto parts = split(rest, ':');
  if (parts.size() != 3) {
    throw SpecError("--grid " + in_quotes(text) + ": expected " + std::string(kForm));
  }
  axis.from = parse_number(parts[0], "FROM", "--grid");
  axis.to = parse_number(parts[1], "TO", "--grid");
  axis.n = parse_count(parts[2], "N", "--grid");
  if (axis.n == 1 && axis.from != axis.to) {
    throw SpecError("--grid " + in_quotes(text) + ": N = 1 needs FROM = TO");
  }
  if (axis.key->type == KeyType::kInteger) {
    const double span = axis.to - axis.from;
    if (!is_integer(axis.from) || !is_integer(axis.to) ||
        (axis.n > 1 && !is_integer(span / static_cast<double>(axis.n - 1)))) {
      throw SpecError("--grid " + in_quotes(text) + ": " + std::string(axis.key->path) +
                      " is an integer key: FROM, TO and the spacing (TO - FROM)/(N - 1) must be "
                      "integers");
    }
  }
  return axis;
}

RandomAxis parse_random_axis(std::string_view text) {
  constexpr std::string_view kForm = "KEY=normal:MEAN:SD or KEY=uniform:LO:HI";
  std::string_view rest;
  RandomAxis axis;
  axis.key = &split_key(text, "--random", kForm, rest);
  if (axis.key->type == KeyType::kInteger) {
    throw SpecError("--random: " + std::string(axis.key->path) +
                    " is an integer key; Monte Carlo draws real numbers (use --grid)");
  }
  const auto parts = split(rest, ':');
  if (parts.size() != 3 || (parts[0] != "normal" && parts[0] != "uniform")) {
    throw SpecError("--random " + in_quotes(text) + ": expected " + std::string(kForm));
  }
  const bool normal = parts[0] == "normal";
  axis.distribution = normal ? Distribution::kNormal : Distribution::kUniform;
  axis.a = parse_number(parts[1], normal ? "MEAN" : "LO", "--random");
  axis.b = parse_number(parts[2], normal ? "SD" : "HI", "--random");
  if (normal && axis.b < 0.0) {
    throw SpecError("--random " + in_quotes(text) + ": SD must be >= 0");
  }
  if (!normal && axis.b < axis.a) {
    throw SpecError("--random " + in_quotes(text) + ": HI must be >= LO");
  }
  return axis;
}

SweepSpec make_spec(const std::vector<std::string>& grid, const std::vector<std::string>& random,
                    std::size_t samples, std::uint64_t seed, std::size_t max_points) {
  SweepSpec spec;
  for (const std::string& g : grid) spec.grid.push_back(parse_grid_axis(g));
  for (const std::string& r : random) spec.random.push_back(parse_random_axis(r));
  if (spec.grid.empty() && spec.random.empty()) {
    throw SpecError("nothing to sweep: give --grid KEY=FROM:TO:N or --random KEY=… --samples N");
  }
  if (!spec.random.empty() && samples == 0) {
    throw SpecError("--random needs --samples N (N >= 1)");
  }
  if (spec.random.empty() && samples != 0) {
    throw SpecError("--samples needs --random KEY=…");
  }
  if (samples > kMaxAxisCount) {
    throw SpecError("--samples must be at most " + std::to_string(kMaxAxisCount));
  }
  spec.samples = samples == 0 ? 1 : samples;
  spec.seed = seed;
  std::set<std::string> seen;
  for (const std::string& k : spec.keys()) {
    if (!seen.insert(k).second) throw SpecError("key " + in_quotes(k) + " is swept twice");
  }
  std::size_t n = spec.samples;
  for (const GridAxis& a : spec.grid) {
    if (__builtin_mul_overflow(n, a.n, &n)) n = static_cast<std::size_t>(-1);
  }
  if (n > max_points) {
    throw SpecError(
        "the sweep has " +
        (n == static_cast<std::size_t>(-1) ? std::string("too many") : std::to_string(n)) +
        " points, more than the maximum of " + std::to_string(max_points) +
        " (--max-points raises it)");
  }
  return spec;
}

std::size_t SweepSpec::points() const {
  std::size_t n = samples;
  for (const GridAxis& a : grid) n *= a.n;
  return n;
}

std::vector<double> SweepSpec::values(std::size_t i) const {
  std::vector<double> v(grid.size() + random.size());
  // Row-major over the grid (the last axis varies fastest), the samples innermost.
  std::size_t g = i / samples;
  for (std::size_t a = grid.size(); a-- > 0;) {
    v[a] = grid[a].value(g % grid[a].n);
    g /= grid[a].n;
  }
  for (std::size_t r = 0; r < random.size(); ++r) {
    const RandomAxis& ax = random[r];
    const double u1 = uniform01(seed, i, 2 * r);
    if (ax.distribution == Distribution::kUniform) {
      v[grid.size() + r] = ax.a + (ax.b - ax.a) * u1;
    } else {
      // Box–Muller: 1 − u1 is in (0, 1], so the logarithm is finite.
      const double u2 = uniform01(seed, i, 2 * r + 1);
      v[grid.size() + r] =
          ax.a + ax.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2);
    }
  }
  return v;
}

std::vector<std::string> SweepSpec::keys() const {
  std::vector<std::string> k;
  for (const GridAxis& a : grid) k.emplace_back(a.key->path);
  for (const RandomAxis& a : random) k.emplace_back(a.key->path);
  return k;
}

std::string number_text(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

double uniform01(std::uint64_t seed, std::uint64_t point, std::uint64_t u) {
  const std::uint64_t h = mix(mix(mix(seed) ^ point) ^ (u * 0x9e3779b97f4a7c15ULL + 1));
  return static_cast<double>(h >> 11) * 0x1.0p-53;  // the top 53 bits: exact doubles in [0, 1)
}

}  // namespace vsa::sweep
