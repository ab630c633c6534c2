#pragma once
// Each vsa-sim subcommand lives in its own file and registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace vsa::cli {

void register_run(CLI::App& app);     // vsa-sim run FILE.json …
void register_bench(CLI::App& app);   // vsa-sim bench
void register_lmi(CLI::App& app);     // vsa-sim lmi --xi --omega
void register_table2(CLI::App& app);  // vsa-sim table2
void register_rig(CLI::App& app);     // vsa-sim rig --port … --study … (bench mode)
#ifdef VSA_SIM_PLOT
void register_plot(CLI::App& app);  // vsa-sim plot STUDY.json --out fig.png|svg|pdf (GUI builds)
#endif

}  // namespace vsa::cli
