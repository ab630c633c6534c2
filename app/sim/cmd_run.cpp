// vsa-sim run FILE.json [--set key=value]... [--out run.csv] [--summary summary.json]
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa::cli {

namespace {

struct RunOptions {
  std::string file;
  std::vector<std::string> sets;
  std::string out;
  std::string summary;
};

std::unique_ptr<std::ostream> open_output(const std::string& path) {
  if (path == "-" || path == "/dev/stdout")
    return std::make_unique<std::ostream>(std::cout.rdbuf());
  auto f = std::make_unique<std::ofstream>(path);
  if (!*f) throw std::runtime_error("cannot write " + path);
  return f;
}

void run_command(const RunOptions& o) {
  const Study study = load_study(o.file, o.sets);
  const bool many = study.variants.size() > 1;
  bool closed = false;
  for (const Variant& v : study.variants) closed |= v.scenario.closed_loop();
  std::unique_ptr<std::ostream> csv;
  if (!o.out.empty()) {
    csv = open_output(o.out);
    write_csv_header(*csv, closed, many);
  }
  nlohmann::json summary = {
      {"study", study.name}, {"title", study.title}, {"variants", nlohmann::json::array()}};
  for (const Variant& v : study.variants) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Sample> samples = run(v.scenario);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (csv) write_csv_rows(*csv, samples, closed, many ? v.label : std::string{});
    nlohmann::json s = summarize(v.scenario, samples);
    s["label"] = v.label;
    s["wall_s"] = wall;
    summary["variants"].push_back(std::move(s));
    std::cerr << "vsa-sim: " << v.label << ": " << samples.size() << " samples in " << wall
              << " s\n";
  }
  if (!o.summary.empty()) *open_output(o.summary) << summary.dump(2) << '\n';
}

}  // namespace

void register_run(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run a scenario or a study (all its variants)");
  cmd->add_option("file", opts->file, "scenario or study JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", opts->sets, "override a key, e.g. --set friction.enabled=false");
  cmd->add_option("--out", opts->out, "CSV of every output sample (a study adds a variant column)");
  cmd->add_option("--summary", opts->summary, "JSON summary: peaks and metrics per variant");
  cmd->callback([opts] { run_command(*opts); });
}

}  // namespace vsa::cli
