// vsa-sim run FILE.json [--set key=value]... [--out run.csv] [--summary summary.json]
// The samples stream to the CSV as they are computed (none is held), and both outputs appear only
// complete: a write error (exit 4) or a divergence (exit 3) leaves a file that existed as it was.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "vsa/core/output_file.hpp"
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

std::string output_path(const std::string& path) {
  return path == "/dev/stdout" ? std::string("-") : path;
}

// Refuses outputs that would overwrite the scenario or each other (same device and inode).
void check_outputs(const RunOptions& o) {
  for (const auto& [flag, path] :
       {std::pair{"--out", &o.out}, std::pair{"--summary", &o.summary}}) {
    if (!path->empty() && *path != "-" && same_file(*path, o.file)) {
      throw std::runtime_error(std::string(flag) + " " + *path + " is the input " + o.file +
                               ": refusing to overwrite it");
    }
  }
  // Both to /dev/null or a terminal is fine; both to one file would keep only the last.
  std::error_code ec;
  const bool special =
      o.out == "-" || o.out.starts_with("/dev/") ||
      (std::filesystem::exists(o.out, ec) && !std::filesystem::is_regular_file(o.out, ec));
  if (!o.out.empty() && !o.summary.empty() && !special &&
      (o.out == o.summary || same_file(o.out, o.summary))) {
    throw std::runtime_error("--out and --summary are the same file " + o.out);
  }
}

// Rows go to the CSV in batches: bounded memory, and one formatting path (write_csv_rows).
class CsvStream {
 public:
  CsvStream(OutputFile& file, bool closed, std::string variant)
      : file_(file), closed_(closed), variant_(std::move(variant)) {
    batch_.reserve(kBatch);
  }
  void add(const Sample& s) {
    batch_.push_back(s);
    if (batch_.size() == kBatch) flush();
  }
  void flush() {
    if (batch_.empty()) return;
    text_.str(std::string());
    text_.clear();
    write_csv_rows(text_, batch_, closed_, variant_);
    file_.write(text_.view());
    batch_.clear();
  }

 private:
  static constexpr std::size_t kBatch = 1024;
  OutputFile& file_;
  bool closed_;
  std::string variant_;
  std::vector<Sample> batch_;
  std::ostringstream text_;
};

void run_command(const RunOptions& o) {
  const Study study = load_study(o.file, o.sets);
  check_outputs(o);
  const bool many = study.variants.size() > 1;
  bool closed = false;
  for (const Variant& v : study.variants) closed |= v.scenario.closed_loop();
  // Opened first: an unwritable output fails before the simulation, not after.
  std::optional<OutputFile> csv, summary_file;
  if (!o.out.empty()) {
    csv.emplace(output_path(o.out));
    std::ostringstream header;
    write_csv_header(header, closed, many);
    csv->write(header.view());
  }
  if (!o.summary.empty()) summary_file.emplace(output_path(o.summary));
  nlohmann::json summary = {
      {"study", study.name}, {"title", study.title}, {"variants", nlohmann::json::array()}};
  for (const Variant& v : study.variants) {
    const auto start = std::chrono::steady_clock::now();
    RunSummary acc(v.scenario);
    std::optional<CsvStream> rows;
    if (csv) rows.emplace(*csv, closed, many ? v.label : std::string{});
    try {
      run_streamed(v.scenario, [&](const Sample& s) {
        acc.add(s);
        if (rows) rows->add(s);
      });
    } catch (const DivergenceError& e) {
      // The temporaries go with the OutputFiles; a destination that existed is untouched.
      throw DivergenceError("variant \"" + v.label + "\": " + e.what());
    }
    if (rows) rows->flush();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json s = acc.result();
    s["label"] = v.label;
    s["wall_s"] = wall;
    summary["variants"].push_back(std::move(s));
    std::cerr << "vsa-sim: " << v.label << ": " << acc.samples() << " samples in " << wall
              << " s\n";
  }
  if (csv) csv->commit();
  if (summary_file) {
    summary_file->write(summary.dump(2) + '\n');
    summary_file->commit();
  }
}

}  // namespace

void register_run(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run a scenario or a study (all its variants)");
  cmd->add_option("file", opts->file, "scenario or study JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", opts->sets, "override a key, e.g. --set friction.enabled=false");
  cmd->add_option("--out", opts->out,
                  "CSV of every output sample (a study adds a variant column; - is stdout)");
  cmd->add_option("--summary", opts->summary, "JSON summary: peaks and metrics per variant");
  cmd->callback([opts] { run_command(*opts); });
}

}  // namespace vsa::cli
