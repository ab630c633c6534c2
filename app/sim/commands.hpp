#pragma once
// Each vsa-sim subcommand lives in its own file and registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace vsa::cli {

// Exit codes of vsa-sim (README, "Exit codes"). CLI11's own parse errors keep CLI11's codes.
// main.cpp maps what a command throws: vsa::DivergenceError → kExitDiverged, vsa::IoError
// (vsa/core/output_file.hpp) → kExitIoError, any other std::exception → kExitInvalidInput; a
// failed write to standard output is kExitIoError too.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalidInput = 1;  // a scenario, study or option that is refused
inline constexpr int kExitBenchFault = 2;    // rig: the run did not complete (disarm, link, arm)
inline constexpr int kExitDiverged = 3;      // a simulation diverged (the variant is named)
inline constexpr int kExitIoError = 4;       // an output could not be written (path and reason)
inline constexpr int kExitSigint = 130;      // rig: Ctrl+C (e-stop first)
inline constexpr int kExitSigterm = 143;     // rig: SIGTERM (e-stop first)

void register_run(CLI::App& app);     // vsa-sim run FILE.json …
void register_bench(CLI::App& app);   // vsa-sim bench
void register_lmi(CLI::App& app);     // vsa-sim lmi --xi --omega
void register_table2(CLI::App& app);  // vsa-sim table2
void register_rig(CLI::App& app);     // vsa-sim rig --port … --study … (bench mode)
void register_keys(CLI::App& app);    // vsa-sim keys [--json | --markdown]
void register_sweep(CLI::App& app);   // vsa-sim sweep FILE --grid … and sweep-merge PART.csv…
void register_bode(CLI::App& app);    // vsa-sim bode FILE [--loop] --out bode.csv (issue 14)
void register_frf(CLI::App& app);     // vsa-sim frf LOG.csv --input … --output … --out frf.csv
void register_spectrum(CLI::App& app);  // vsa-sim spectrum LOG.csv --column … --out (issue 16)
void register_identify(CLI::App& app);  // vsa-sim identify LOG.csv --fit … --out fitted.json
#ifdef VSA_SIM_PLOT
void register_plot(CLI::App& app);  // vsa-sim plot STUDY.json --out fig.png|svg|pdf (GUI builds)
#endif

}  // namespace vsa::cli
