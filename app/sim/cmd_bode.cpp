// vsa-sim bode FILE [--variant N] [--set k=v]... [--from HZ] [--to HZ] [--points N] [--loop]
//   [--theta0 RAD] [--omega0 RAD_S] --out bode.csv [--summary summary.json]
// The linearised plant's T_pm → θ_pm, θ, θ̇ (and with --loop the sampled loop's L, S, T) on a log
// grid; the summary gives poles, zeros, antiresonance, resonance and the margins (issue 14).
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "variant_choice.hpp"
#include "vsa/core/frequency_response.hpp"
#include "vsa/core/output_file.hpp"

namespace vsa::cli {

namespace {

struct BodeOptions {
  std::string file;
  std::vector<std::string> sets;
  std::optional<std::size_t> variant;
  double from_hz = 0.1;
  double to_hz = 1000.0;
  int points = 500;
  bool loop = false;
  std::optional<double> theta0, omega0;
  std::string out;
  std::string summary;
};

nlohmann::json roots_json(const std::vector<Root>& roots) {
  nlohmann::json a = nlohmann::json::array();
  for (const Root& r : roots) {
    a.push_back({{"re", r.s.real()},
                 {"im", r.s.imag()},
                 {"frequency_hz", r.frequency_hz},
                 {"damping", r.damping}});
  }
  return a;
}

// A finite number, or null (no crossover: an infinite margin).
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

void put(std::string& row, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.10g", v);
  row += buf;
}

void bode_command(const BodeOptions& o) {
  const Study study = load_study(o.file, o.sets);
  const Scenario& s = study.variants[choose_variant(study, o.variant, o.file)].scenario;
  for (const auto& [flag, path] :
       {std::pair{"--out", &o.out}, std::pair{"--summary", &o.summary}}) {
    if (!path->empty() && same_file(*path, o.file)) {
      throw std::runtime_error(std::string(flag) + " " + *path + " is the input " + o.file +
                               ": refusing to overwrite it");
    }
  }
  if (!o.summary.empty() && o.summary == o.out) {
    throw std::runtime_error("--out and --summary are the same file " + o.out);
  }
  OperatingPoint point = start_point(s);
  if (o.theta0) point.theta0_rad = *o.theta0;
  if (o.omega0) point.omega0_rad_s = *o.omega0;
  std::optional<SampledLoop> loop;
  if (s.closed_loop()) loop = sampled_loop(s, point);
  if (o.loop) {
    if (!loop) {
      throw std::runtime_error(o.file + ": --loop needs a controller (controller.type is none)");
    }
    const double nyquist = 0.5 / loop->discrete.sample_period_s;
    if (o.to_hz >= nyquist) {
      throw std::runtime_error("--to " + std::to_string(o.to_hz) +
                               " Hz is at or beyond the loop's Nyquist frequency " +
                               std::to_string(nyquist) + " Hz (sample period " +
                               std::to_string(loop->discrete.sample_period_s) + " s)");
    }
  }
  const std::vector<double> f = log_grid(o.from_hz, o.to_hz, o.points);
  // Opened first: an unwritable output fails before any work.
  OutputFile csv(o.out == "/dev/stdout" ? std::string("-") : o.out);
  std::optional<OutputFile> summary_file;
  if (!o.summary.empty()) summary_file.emplace(o.summary);

  const LinearPlant plant = linearise_plant(s, point);
  const PlantBode b = plant_bode(plant, f);
  std::optional<LoopBode> lb;
  if (o.loop) lb = loop_bode(*loop, f);
  std::string text = "f_hz,theta_pm_db,theta_pm_deg,theta_db,theta_deg,omega_db,omega_deg";
  if (lb) text += ",L_db,L_deg,S_db,T_db";
  text += '\n';
  for (std::size_t i = 0; i < f.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", f[i]);
    std::string row = buf;
    for (const BodeCurve* c : {&b.theta_pm, &b.theta, &b.omega}) {
      put(row, c->magnitude_db[i]);
      put(row, c->phase_deg[i]);
    }
    if (lb) {
      put(row, lb->L.magnitude_db[i]);
      put(row, lb->L.phase_deg[i]);
      put(row, lb->S.magnitude_db[i]);
      put(row, lb->T.magnitude_db[i]);
    }
    text += row;
    text += '\n';
  }
  csv.write(text);
  csv.commit();
  if (summary_file) {
    const ModalFrequencies m = modal_frequencies(plant);
    nlohmann::json j = {{"scenario", s.name},
                        {"operating_point",
                         {{"theta0_rad", point.theta0_rad},
                          {"t0_s", point.t0_s},
                          {"omega0_rad_s", point.omega0_rad_s},
                          {"friction", friction_linearisation_name(plant.friction)},
                          {"K_Nm_per_rad", plant.K_Nm_per_rad},
                          {"k_g_Nm_per_rad", plant.k_g_Nm_per_rad},
                          {"k_f_Nm_per_rad", plant.k_f_Nm_per_rad},
                          {"c_f_Nms_per_rad", plant.c_f_Nms_per_rad}}},
                        {"antiresonance_hz", number(m.antiresonance_hz)},
                        {"resonance_hz", number(m.resonance_hz)},
                        {"antiresonances_hz", m.antiresonances_hz},
                        {"resonances_hz", m.resonances_hz},
                        {"poles", roots_json(plant_poles(plant))},
                        {"zeros",
                         {{"theta_pm", roots_json(plant_zeros(plant, LinearPlant::kThetaPm))},
                          {"theta", roots_json(plant_zeros(plant, LinearPlant::kTheta))},
                          {"omega", roots_json(plant_zeros(plant, LinearPlant::kOmega))}}},
                        {"gain_margin_db", nullptr},
                        {"phase_margin_deg", nullptr}};
    if (loop) {
      const Margins mg = margins(*loop);
      j["gain_margin_db"] = number(mg.gain_margin_db);
      j["phase_margin_deg"] = number(mg.phase_margin_deg);
      j["delay_margin_s"] = number(mg.delay_margin_s);
      j["gain_crossover_hz"] = number(mg.gain_crossover_hz);
      j["phase_crossover_hz"] = number(mg.phase_crossover_hz);
      j["spectral_radius"] = mg.spectral_radius;
      j["stable"] = mg.stable;
      j["sample_period_s"] = loop->discrete.sample_period_s;
      j["delay_periods"] = loop->delay_periods;
      j["switching"] = loop->controller.switching_note;
    }
    summary_file->write(j.dump(2) + '\n');
    summary_file->commit();
  }
}

}  // namespace

void register_bode(CLI::App& app) {
  auto opts = std::make_shared<BodeOptions>();
  CLI::App* cmd =
      app.add_subcommand("bode", "Bode plots of the linearised plant (and loop) at a point");
  cmd->add_option("file", opts->file, "scenario or study JSON")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--variant", opts->variant, "index of the study's variant (needed with many)");
  cmd->add_option("--set", opts->sets, "override a key, e.g. --set stiffness.K0=200");
  cmd->add_option("--from", opts->from_hz, "lowest frequency, Hz")->check(CLI::PositiveNumber);
  cmd->add_option("--to", opts->to_hz, "highest frequency, Hz (below the loop's Nyquist)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--points", opts->points, "frequencies, log-spaced")
      ->check(CLI::Range(2, 1000000));
  cmd->add_flag("--loop", opts->loop, "add the sampled loop L, S, T (closed-loop scenarios)");
  cmd->add_option("--theta0", opts->theta0, "operating angle, rad (default: θd(0) or initial θ)");
  cmd->add_option("--omega0", opts->omega0,
                  "operating velocity, rad/s: 0 linearises friction in presliding, else sliding");
  cmd->add_option("--out", opts->out, "CSV of the curves (- is stdout)")->required();
  cmd->add_option("--summary", opts->summary, "JSON: poles, zeros, resonances, margins");
  cmd->callback([opts] { bode_command(*opts); });
}

}  // namespace vsa::cli
