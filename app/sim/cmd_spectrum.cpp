// vsa-sim spectrum LOG.csv --column T_pm [--from S] [--to S] [--window hann] [--segments N]
//   [--scaling amplitude|psd] [--peak-from HZ] --out spectrum.csv
// The amplitude spectrum or PSD of one column of a `vsa-sim run` CSV (one variant) or a bench log
// between two times (the cursors), with the dominant peak: the chattering frequency of T_pm.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/core/measure.hpp"
#include "vsa/core/output_file.hpp"

namespace vsa::cli {

namespace {

struct SpectrumCliOptions {
  std::string log;
  std::string column = "T_pm";
  std::optional<double> from_s, to_s;
  std::string window = "hann";
  std::string scaling = "amplitude";
  int segments = 1;
  double peak_from_hz = 0.0;
  std::string out;
};

void spectrum_command(const SpectrumCliOptions& o) {
  if (same_file(o.out, o.log)) {
    throw std::runtime_error("--out " + o.out + " is the input " + o.log +
                             ": refusing to overwrite it");
  }
  const std::optional<measure::Window> window = measure::window_from_string(o.window);
  if (!window) {
    throw std::runtime_error("--window " + o.window +
                             ": one of rectangular, hann, hamming, blackman-harris, flattop");
  }
  if (o.from_s && o.to_s && !(*o.from_s < *o.to_s)) {
    throw std::runtime_error("--from must be before --to");
  }
  const LogColumns log = read_log_columns(o.log, o.column, o.column, 16);
  std::vector<double> y;
  for (std::size_t i = 0; i < log.t.size(); ++i) {
    if (o.from_s && log.t[i] < *o.from_s) continue;
    if (o.to_s && log.t[i] > *o.to_s) continue;
    y.push_back(log.input[i]);
  }
  measure::SpectrumOptions so;
  so.window = *window;
  so.scaling = o.scaling == "psd" ? measure::Scaling::kPsd : measure::Scaling::kAmplitude;
  so.segments = o.segments;
  so.peak_from_hz = o.peak_from_hz;
  measure::Spectrum s;
  try {
    s = measure::spectrum(y, log.dt_s, so);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(o.log + ", " + o.column + " between --from and --to: " + e.what());
  }
  OutputFile csv(o.out == "/dev/stdout" ? std::string("-") : o.out);
  std::string text = so.scaling == measure::Scaling::kPsd ? "f_hz,psd\n" : "f_hz,amplitude\n";
  for (std::size_t k = 0; k < s.f_hz.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g,%.10g\n", s.f_hz[k], s.value[k]);
    text += buf;
  }
  csv.write(text);
  csv.commit();
  std::printf(
      "%s: peak at %.6g Hz, %s %.6g; %d segment(s) of %zu samples (%s), %.6g Hz "
      "resolution\n",
      o.column.c_str(), s.peak_hz, so.scaling == measure::Scaling::kPsd ? "PSD" : "amplitude",
      s.peak_value, s.segments, s.segment_length, o.window.c_str(), s.resolution_hz);
}

}  // namespace

void register_spectrum(CLI::App& app) {
  auto opts = std::make_shared<SpectrumCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "spectrum", "amplitude spectrum or PSD of one column of a run CSV or a bench log");
  cmd->add_option("log", opts->log, "CSV with a header: a `vsa-sim run` output or a bench log")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--column", opts->column, "the column (e.g. T_pm, e1, s1)");
  cmd->add_option("--from", opts->from_s, "start of the window, s (a cursor)");
  cmd->add_option("--to", opts->to_s, "end of the window, s (the other cursor)");
  cmd->add_option("--window", opts->window,
                  "rectangular, hann, hamming, blackman-harris or flattop");
  cmd->add_option("--segments", opts->segments, "Welch segments (50 % overlap)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--peak-from", opts->peak_from_hz,
                  "Hz: the peak is searched from here up (above the tracking torque's content)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scaling", opts->scaling, "amplitude or psd")
      ->check(CLI::IsMember({"amplitude", "psd"}));
  cmd->add_option("--out", opts->out, "CSV: f_hz and the amplitude or the PSD")->required();
  cmd->callback([opts] { spectrum_command(*opts); });
}

}  // namespace vsa::cli
