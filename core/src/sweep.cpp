#include "vsa/core/sweep.hpp"

#include <atomic>
#include <charconv>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/core/sweep_metrics.hpp"

namespace vsa::sweep {

namespace {

constexpr std::string_view kOrigin = "sweep point";

std::size_t parse_part(std::string_view text, std::string_view whole) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
    throw SpecError("--shard '" + std::string(whole) + "': expected K/N, two integers");
  }
  return v;
}

std::string grid_text(const GridAxis& a) {
  return std::string(a.key->path) + "=" + number_text(a.from) + ":" + number_text(a.to) + ":" +
         std::to_string(a.n);
}

std::string random_text(const RandomAxis& a) {
  return std::string(a.key->path) + "=" +
         (a.distribution == Distribution::kNormal ? "normal:" : "uniform:") + number_text(a.a) +
         ":" + number_text(a.b);
}

// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + "\"";
}

// Sets the point's values on a copy of the base. An integer key's value outside its range is
// refused here: the registry's set casts to int, which a value beyond int's range cannot survive.
Scenario point_scenario(const Sweep& sweep, const std::vector<double>& values,
                        std::string& refusal) {
  Scenario s = sweep.base;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const ScenarioKey& key = k < sweep.spec.grid.size()
                                 ? *sweep.spec.grid[k].key
                                 : *sweep.spec.random[k - sweep.spec.grid.size()].key;
    if (key.type == KeyType::kInteger && (values[k] < key.range.lo || values[k] > key.range.hi)) {
      refusal = "key '" + std::string(key.path) + "': must be in " + range_text(key.range) +
                " (got " + number_text(values[k]) + ")";
      return s;
    }
    key.set(s, values[k]);
  }
  return s;
}

// Threads that take the indices 0 … count − 1 in turn, each once, and run body(j) on them until
// stopped. The destructor stops and joins them, on every way out (a throwing sink included).
class Workers {
 public:
  Workers(std::size_t count, unsigned threads, std::function<void(std::size_t)> body)
      : body_(std::move(body)) {
    const std::size_t n = std::min<std::size_t>(std::max(threads, 1u), count);
    for (std::size_t t = 0; t < n; ++t) {
      pool_.emplace_back([this, count] {
        for (std::size_t j; !stop_ && (j = next_++) < count;) body_(j);
      });
    }
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  ~Workers() {
    stop_ = true;
    pool_.clear();
  }
  // Returns when every index has been taken and run.
  void wait() { pool_.clear(); }

 private:
  std::function<void(std::size_t)> body_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::jthread> pool_;
};

std::string without_origin(const std::string& what) {
  const std::string prefix = std::string(kOrigin) + ": ";
  return what.starts_with(prefix) ? what.substr(prefix.size()) : what;
}

}  // namespace

std::size_t Shard::count(std::size_t points) const {
  return points / n + (points % n > k - 1 ? 1 : 0);
}

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) {
    throw SpecError("--shard '" + std::string(text) + "': expected K/N, e.g. 2/8");
  }
  Shard s;
  s.k = parse_part(text.substr(0, slash), text);
  s.n = parse_part(text.substr(slash + 1), text);
  if (s.n == 0 || s.k == 0 || s.k > s.n) {
    throw SpecError("--shard '" + std::string(text) + "': need 1 <= K <= N");
  }
  return s;
}

Sweep make_sweep(Scenario base, SweepSpec spec, std::vector<std::string> metrics,
                 nlohmann::json source) {
  check_metrics(metrics, base);
  nlohmann::json grid = nlohmann::json::array(), random = nlohmann::json::array();
  for (const GridAxis& a : spec.grid) grid.push_back(grid_text(a));
  for (const RandomAxis& a : spec.random) random.push_back(random_text(a));
  source["grid"] = std::move(grid);
  source["random"] = std::move(random);
  source["samples"] = spec.samples;
  source["seed"] = spec.seed;
  source["metrics"] = metrics;
  source["points"] = spec.points();
  return Sweep{std::move(base), std::move(spec), std::move(metrics), std::move(source)};
}

PointResult run_point(const Sweep& sweep, std::size_t i) {
  std::string refusal;
  const Scenario s = point_scenario(sweep, sweep.spec.values(i), refusal);
  if (!refusal.empty()) return {"invalid: " + refusal, {}};
  try {
    const ValidatedScenario checked = ValidatedScenario::check(s, std::string(kOrigin));
    Simulation sim(checked);
    RunSummary summary(checked.get());
    summary.add(sim.current());
    while (!sim.finished()) summary.add(sim.advance());
    const nlohmann::json result = summary.result();
    PointResult r{"ok", {}};
    for (const std::string& m : sweep.metrics) r.metrics.push_back(metric_text(result, m));
    return r;
  } catch (const ScenarioError& e) {
    return {"invalid: " + without_origin(e.what()), {}};
  } catch (const DivergenceError&) {
    return {"diverged", {}};
  } catch (const std::exception& e) {
    return {"failed: " + std::string(e.what()), {}};
  }
}

std::string header_text(const Sweep& sweep, const std::optional<Shard>& part) {
  std::string text = "# vsa-sim sweep " + sweep.description.dump() + "\n";
  if (part) text += "# shard " + std::to_string(part->k) + "/" + std::to_string(part->n) + "\n";
  text += "point";
  for (const std::string& k : sweep.spec.keys()) text += ',' + k;
  for (const std::string& m : sweep.metrics) text += ',' + m;
  return text + ",status\n";
}

std::string row_text(const Sweep& sweep, std::size_t i, const PointResult& result) {
  std::string text = std::to_string(i);
  for (const double v : sweep.spec.values(i)) {
    text += ',';
    text += number_text(v);
  }
  for (std::size_t m = 0; m < sweep.metrics.size(); ++m) {
    text += ",";
    if (m < result.metrics.size()) text += result.metrics[m];
  }
  return text + "," + csv_field(result.status) + "\n";
}

void run_sweep(const Sweep& sweep, const std::optional<Shard>& part, unsigned threads,
               const RowSink& sink, const ProgressSink& progress) {
  const Shard shard = part.value_or(Shard{});
  const std::size_t count = shard.count(sweep.spec.points());
  // Slot j holds the row of the part's j-th point (index k − 1 + j·n) once a worker made it.
  std::vector<std::optional<std::string>> rows(count);
  std::vector<char> bad(count, 0);  // 1 invalid, 2 diverged or failed (for the progress)
  std::mutex mutex;
  std::condition_variable ready;
  const Workers workers(count, threads, [&](std::size_t j) {
    const std::size_t i = shard.k - 1 + j * shard.n;
    const PointResult r = run_point(sweep, i);
    std::string row = row_text(sweep, i, r);
    const char kind = r.status == "ok" ? 0 : r.status.starts_with("invalid") ? 1 : 2;
    {
      const std::lock_guard lock(mutex);
      rows[j] = std::move(row);
      bad[j] = kind;
    }
    ready.notify_one();
  });
  Progress p{0, count, 0, 0};
  std::vector<std::string> batch;
  while (p.done < count) {
    {
      std::unique_lock lock(mutex);
      ready.wait(lock, [&] { return rows[p.done].has_value(); });
      for (std::size_t j = p.done; j < count && rows[j]; ++j) {
        batch.push_back(std::move(*rows[j]));
        rows[j].reset();
        p.invalid += bad[j] == 1;
        p.diverged += bad[j] == 2;
      }
    }
    for (const std::string& row : batch) sink(row);
    p.done += batch.size();
    batch.clear();
    if (progress) progress(p);
  }
}

void run_points(const Sweep& sweep, unsigned threads, const std::atomic<bool>& cancel,
                const PointSink& done) {
  Workers workers(sweep.spec.points(), threads, [&](std::size_t i) {
    if (!cancel) done(i, run_point(sweep, i));
  });
  workers.wait();
}

}  // namespace vsa::sweep
