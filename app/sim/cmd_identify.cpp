// vsa-sim identify LOG.csv --fit KEY,KEY… [--from scenario.json] [--variant V] [--hold zoh|smooth]
//   [--segment S] --out fitted.json [--report report.json]
// Fits scenario keys to a `vsa-sim run` CSV or a bench log by output error (issue 15): the
// fitted scenario loads everywhere a scenario loads; the report has value, std_error and initial
// per key and the NRMSE per channel (docs/model.md, "Identification (issue 15)").
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "vsa/core/identify.hpp"
#include "vsa/core/output_file.hpp"
#include "vsa/hardware/identify_log.hpp"

namespace vsa::cli {

namespace {

struct IdentifyOptionsCli {
  std::string log;
  std::vector<std::string> fit;
  std::string from;
  std::string variant;
  std::string hold = "zoh";
  double segment_s = IdentifyOptions{}.segment_s;
  int iterations = 50;
  std::string out;
  std::string report;
};

// A scenario file, or the variant of a study that made the record (by --variant's label).
Scenario base_scenario(const std::string& file, const std::string& label) {
  const Study study = load_study(file);
  if (study.variants.size() == 1) return study.variants.front().scenario;
  for (const Variant& v : study.variants) {
    if (v.label == label) return v.scenario;
  }
  std::string labels;
  for (const Variant& v : study.variants) labels += " \"" + v.label + "\"";
  throw std::runtime_error(file + ": a study of " + std::to_string(study.variants.size()) +
                           " variants: name the record's with --variant (one of" + labels + ")");
}

void identify_command(const IdentifyOptionsCli& o) {
  for (const std::string* path : {&o.out, &o.report}) {
    if (!path->empty() && same_file(*path, o.log)) {
      throw std::runtime_error(*path + " is the input " + o.log + ": refusing to overwrite it");
    }
  }
  IdentifyRequest q;
  q.base = o.from.empty() ? Scenario{} : base_scenario(o.from, o.variant);
  q.keys = o.fit;
  q.options.hold = o.hold == "smooth" ? InputHold::kSmooth : InputHold::kZeroOrder;
  q.options.segment_s = o.segment_s;
  q.options.max_iterations = o.iterations;
  q.record = hw::read_identification_record(o.log, o.variant);
  // Opened first: an unwritable output fails before the fit, not after.
  OutputFile fitted(o.out);
  std::unique_ptr<OutputFile> report;
  if (!o.report.empty()) report = std::make_unique<OutputFile>(o.report);
  if (isatty(STDERR_FILENO) == 1) {
    q.progress = [](const IdentifyProgress& p) {
      std::fprintf(stderr, "\rvsa-sim: identify: iteration %3d, cost %.6e", p.iteration, p.cost);
      return true;
    };
  }
  const IdentifyResult r = identify(q);
  if (q.progress) std::fputc('\n', stderr);
  fitted.write(to_json(r.fitted).dump(2) + '\n');
  if (report) report->write(identify_report_json(r, q.record).dump(2) + '\n');
  fitted.commit();
  if (report) report->commit();
  for (const FittedParameter& p : r.parameters) {
    std::fprintf(stderr, "vsa-sim: identify: %s = %.6g ± %.2g (from %.6g)\n", p.key.c_str(),
                 p.value, p.std_error, p.initial);
  }
  for (const ChannelFit& c : r.channels) {
    std::fprintf(stderr, "vsa-sim: identify: NRMSE %s %.3g\n", c.channel.c_str(), c.nrmse);
  }
  for (const std::string& w : r.warnings) {
    std::fprintf(stderr, "vsa-sim: identify: warning: %s\n", w.c_str());
  }
  std::fprintf(stderr, "vsa-sim: identify: %d iterations over %zu segments, cost %.6g → %.6g\n",
               r.iterations, r.segments, r.initial_cost, r.final_cost);
}

}  // namespace

void register_identify(CLI::App& app) {
  auto opts = std::make_shared<IdentifyOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "fit scenario keys to a run CSV or a bench log (output error, issue 15)");
  cmd->add_option("log", opts->log, "CSV with a header: a `vsa-sim run` output or a bench log")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--fit", opts->fit, "scenario keys to fit, e.g. plant.J,plant.C,friction.T_c")
      ->required()
      ->delimiter(',');
  cmd->add_option("--from", opts->from,
                  "scenario or study JSON: the values not fitted and the start")
      ->check(CLI::ExistingFile);
  cmd->add_option("--variant", opts->variant, "the variant's rows of a study's run CSV");
  cmd->add_option("--hold", opts->hold,
                  "T_pm between rows: zoh (sampled command, bench logs) or smooth (a continuous "
                  "open-loop input)")
      ->check(CLI::IsMember({"zoh", "smooth"}));
  cmd->add_option("--segment", opts->segment_s, "multiple-shooting segment length, s")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--iterations", opts->iterations, "most solver iterations")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--out", opts->out, "the fitted scenario (JSON)")->required();
  cmd->add_option("--report", opts->report,
                  "JSON: per key value, std_error, initial; nrmse per channel; warnings");
  cmd->callback([opts] { identify_command(*opts); });
}

}  // namespace vsa::cli
