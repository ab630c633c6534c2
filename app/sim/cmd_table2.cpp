// vsa-sim table2: the paper's Table 2 beside the same step responses measured on this model.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "vsa/core/paper_table2.hpp"
#include "vsa/core/report.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/core/simulation.hpp"

namespace vsa::cli {

namespace {

void table2_command(const std::string& file) {
  const Study study = load_study(file);
  if (study.variants.size() != kPaperTable2.size()) {
    throw std::runtime_error(file + ": Table 2 needs exactly four variants");
  }
  std::printf("%-34s | %-28s | %-28s\n", "", "paper", "this model");
  std::printf("%-34s | %8s %9s %9s | %8s %9s %9s\n", "condition, controller", "resp. s", "stat. %",
              "overs. %", "resp. s", "stat. %", "overs. %");
  for (std::size_t i = 0; i < study.variants.size(); ++i) {
    const Variant& v = study.variants[i];
    RunSummary acc(v.scenario);
    try {
      run_streamed(v.scenario, [&acc](const Sample& s) { acc.add(s); });
    } catch (const DivergenceError& e) {
      throw DivergenceError("variant \"" + v.label + "\": " + e.what());
    }
    const nlohmann::json step = acc.result().at("step");
    std::printf("%-34s | %8.5f %9.3f %9.2f | %8.5f %9.4f %9.4f\n", v.label.c_str(),
                kPaperTable2[i].response_time_s, kPaperTable2[i].stationary_error_pct,
                kPaperTable2[i].overshoot_pct, step.at("response_time_s").get<double>(),
                step.at("stationary_error_pct").get<double>(),
                step.at("overshoot_pct").get<double>());
  }
  std::printf(
      "response time: 2 %% band; stationary error: mean of the last 10 %% of the run; "
      "both in %% of the step (docs/model.md)\n");
}

}  // namespace

void register_table2(CLI::App& app) {
  auto file = std::make_shared<std::string>(
      (resource_dir() / "studies" / "table2_step_response.json").string());
  CLI::App* cmd = app.add_subcommand("table2", "the paper's Table 2 beside this model's");
  cmd->add_option("--study", *file, "the Table 2 study")->check(CLI::ExistingFile);
  cmd->callback([file] { table2_command(*file); });
}

}  // namespace vsa::cli
