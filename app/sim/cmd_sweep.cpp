// vsa-sim sweep FILE --grid KEY=FROM:TO:N… [--random KEY=normal:MEAN:SD|uniform:LO:HI…
//   --samples N --seed S] [--metrics a,b,…] [--threads N] [--shard K/N] --out sweep.csv
// vsa-sim sweep-merge PART.csv… --out sweep.csv
// docs/sweeps.md: the point order, the seeding, the statuses and the shard/merge rules. The output
// appears only complete (OutputFile): a write error (exit 4) leaves a file that existed as it was.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "variant_choice.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/core/sweep.hpp"
#include "vsa/core/sweep_merge.hpp"
#include "vsa/core/sweep_metrics.hpp"

namespace vsa::cli {

namespace {

unsigned all_cores() {
  return std::max(1u, std::thread::hardware_concurrency());
}

struct SweepOptions {
  std::string file;
  std::optional<std::size_t> variant;
  std::vector<std::string> sets;
  std::vector<std::string> grid;
  std::vector<std::string> random;
  std::size_t samples = 0;  // 0: not given
  std::uint64_t seed = 1;
  std::vector<std::string> metrics;  // empty: the defaults for the scenario
  std::string out;
  unsigned threads = all_cores();
  std::string shard;
  std::size_t max_points = sweep::kDefaultMaxPoints;
};

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error("cannot read " + path);
  return text;
}

// FNV-1a, 64 bits: names the scenario's content in the sweep's description, so that parts run
// from copies of one file at different paths still merge, and parts of an edited file do not.
std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// "[#####.....] 37/100 points, 1 invalid, 0 diverged", redrawn in place at most 10 times a second.
class ProgressBar {
 public:
  void operator()(const sweep::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.done < p.total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = p.total == 0 ? kWidth : kWidth * p.done / p.total;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu points, %zu invalid, %zu diverged",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 p.done, p.total, p.invalid, p.diverged);
    if (p.done == p.total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::chrono::steady_clock::time_point last_{};
};

void sweep_command(const SweepOptions& o) {
  if (same_file(o.out, o.file)) {
    throw std::runtime_error("--out " + o.out + " is the input " + o.file +
                             ": refusing to overwrite it");
  }
  const Study study = load_study(o.file, o.sets);
  const std::size_t variant = choose_variant(study, o.variant, o.file);
  const Scenario& base = study.variants[variant].scenario;
  sweep::SweepSpec spec = sweep::make_spec(o.grid, o.random, o.samples, o.seed, o.max_points);
  std::optional<sweep::Shard> part;
  if (!o.shard.empty()) part = sweep::parse_shard(o.shard);
  const nlohmann::json source = {{"file", std::filesystem::path(o.file).filename().string()},
                                 {"file_fnv1a", fnv1a_hex(read_file(o.file))},
                                 {"variant", variant},
                                 {"set", o.sets}};
  const sweep::Sweep sw = sweep::make_sweep(
      base, std::move(spec), o.metrics.empty() ? sweep::default_metrics(base) : o.metrics, source);
  // Opened first: an unwritable output fails before the runs, not after.
  OutputFile out(o.out == "/dev/stdout" ? std::string("-") : o.out);
  out.write(sweep::header_text(sw, part));
  const auto start = std::chrono::steady_clock::now();
  sweep::Progress last;
  ProgressBar bar;
  const bool terminal = isatty(STDERR_FILENO) == 1;
  sweep::run_sweep(
      sw, part, o.threads, [&](std::string_view row) { out.write(row); },
      [&](const sweep::Progress& p) {
        last = p;
        if (terminal) bar(p);
      });
  out.commit();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "vsa-sim: sweep: " << last.done << " points (" << last.invalid << " invalid, "
            << last.diverged << " diverged or failed) in " << wall << " s on " << o.threads
            << " thread(s)\n";
}

void merge_command(const MergeOptions& o) {
  std::vector<sweep::PartText> parts;
  for (const std::string& p : o.parts) {
    if (same_file(o.out, p)) {
      throw std::runtime_error("--out " + o.out + " is the part " + p +
                               ": refusing to overwrite it");
    }
    parts.push_back({p, read_file(p)});
  }
  write_file_atomically(o.out == "/dev/stdout" ? std::string("-") : o.out,
                        sweep::merge_parts(parts));
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto opts = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "run a grid or Monte Carlo sweep of one scenario on all cores (docs/sweeps.md)");
  cmd->add_option("file", opts->file, "scenario or study JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--variant", opts->variant,
                  "index of the study's variant to sweep (needed when it has more than one)");
  cmd->add_option("--set", opts->sets, "override a key of the base, e.g. --set sim.dt=2e-5");
  cmd->add_option("--grid", opts->grid, "KEY=FROM:TO:N, N evenly spaced values (ends included)");
  cmd->add_option("--random", opts->random, "KEY=normal:MEAN:SD or KEY=uniform:LO:HI");
  cmd->add_option("--samples", opts->samples, "Monte Carlo samples per grid point");
  cmd->add_option("--seed", opts->seed, "Monte Carlo seed (point i's draws depend on it and i)");
  cmd->add_option("--metrics", opts->metrics,
                  "comma-separated metrics (" + sweep::metric_names_text() + ")")
      ->delimiter(',');
  cmd->add_option("--out", opts->out, "CSV, one row per point (- is stdout)")->required();
  cmd->add_option("--threads", opts->threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--shard", opts->shard, "K/N: run only the points i with i % N == K - 1");
  cmd->add_option(
      "--max-points", opts->max_points,
      "refuse a sweep of more points (default " + std::to_string(sweep::kDefaultMaxPoints) + ")");
  cmd->callback([opts] { sweep_command(*opts); });

  auto merge = std::make_shared<MergeOptions>();
  CLI::App* m = app.add_subcommand(
      "sweep-merge", "join the parts of a sharded sweep into the unsharded run's output");
  m->add_option("parts", merge->parts, "the parts (vsa-sim sweep --shard K/N)")
      ->required()
      ->check(CLI::ExistingFile);
  m->add_option("--out", merge->out, "the merged CSV (- is stdout)")->required();
  m->callback([merge] { merge_command(*merge); });
}

}  // namespace vsa::cli
