// vsa-sim frf LOG.csv [--input T_pm] [--output theta] [--segments N] [--skip S] [--from HZ]
//   [--to HZ] --out frf.csv
// The measured frequency response input → output of a `vsa-sim run` CSV or a bench log (columns
// by name, a uniform `t`): H1 with Welch averaging (Hann, 50 % overlap) and the coherence.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/core/output_file.hpp"

namespace vsa::cli {

namespace {

struct FrfOptions {
  std::string log;
  std::string input = "T_pm";
  std::string output = "theta";
  int segments = 8;
  double skip_s = 0.0;
  std::optional<double> from_hz, to_hz;
  std::string out;
};

void frf_command(const FrfOptions& o) {
  if (same_file(o.out, o.log)) {
    throw std::runtime_error("--out " + o.out + " is the input " + o.log +
                             ": refusing to overwrite it");
  }
  const LogColumns log = read_log_columns(o.log, o.input, o.output);
  const double nyquist = 0.5 / log.dt_s;
  if (o.to_hz && *o.to_hz > nyquist) {
    throw std::runtime_error("--to " + std::to_string(*o.to_hz) + " Hz is beyond the Nyquist " +
                             "frequency " + std::to_string(nyquist) + " Hz of " + o.log +
                             " (sample period " + std::to_string(log.dt_s) + " s)");
  }
  if (o.from_hz && o.to_hz && !(*o.from_hz < *o.to_hz)) {
    throw std::runtime_error("--from must be below --to");
  }
  std::vector<double> u, y;
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    if (log.t[i] - log.t.front() < o.skip_s - 1e-9 * log.dt_s) continue;
    u.push_back(log.input[i]);
    y.push_back(log.output[i]);
  }
  if (u.size() < 64) {
    throw std::runtime_error(o.log + ": " + std::to_string(u.size()) + " samples after --skip " +
                             std::to_string(o.skip_s) + " s; at least 64 are needed");
  }
  OutputFile csv(o.out == "/dev/stdout" ? std::string("-") : o.out);
  const Frf r = estimate_frf(u, y, log.dt_s, o.segments);
  const std::vector<double> phase = unwrap_deg(r.h);
  std::string text = "f_hz,magnitude_db,phase_deg,coherence\n";
  for (std::size_t k = 0; k < r.f_hz.size(); ++k) {
    if (o.from_hz && r.f_hz[k] < *o.from_hz) continue;
    if (o.to_hz && r.f_hz[k] > *o.to_hz) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g\n", r.f_hz[k], magnitude_db(r.h[k]),
                  phase[k], r.coherence[k]);
    text += buf;
  }
  csv.write(text);
  csv.commit();
  std::fprintf(stderr, "vsa-sim: %s -> %s: %d segments of %d samples, %.6g Hz resolution\n",
               o.input.c_str(), o.output.c_str(), r.segments, r.segment_length,
               1.0 / (r.segment_length * log.dt_s));
}

}  // namespace

void register_frf(CLI::App& app) {
  auto opts = std::make_shared<FrfOptions>();
  CLI::App* cmd = app.add_subcommand(
      "frf", "measured frequency response (H1, Welch, coherence) of a run CSV or a bench log");
  cmd->add_option("log", opts->log, "CSV with a header: a `vsa-sim run` output or a bench log")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--input", opts->input, "input column (bench logs: T_meas or T_cmd)");
  cmd->add_option("--output", opts->output, "output column");
  cmd->add_option("--segments", opts->segments, "Welch segments (50 % overlap)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--skip", opts->skip_s, "seconds dropped at the start (the transient)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--from", opts->from_hz, "lowest frequency written, Hz")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--to", opts->to_hz, "highest frequency written, Hz (≤ Nyquist)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", opts->out, "CSV: f_hz, magnitude_db, phase_deg, coherence")->required();
  cmd->callback([opts] { frf_command(*opts); });
}

}  // namespace vsa::cli
