#pragma once
// A scenario fully describes one run; a study is a base scenario plus labelled variants and the
// plots that show them (docs/scenarios.md is the reference for every key).
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/control/velocity_estimator.hpp"
#include "vsa/core/controller.hpp"
#include "vsa/core/params.hpp"
#include "vsa/core/plant.hpp"
#include "vsa/core/reference.hpp"
#include "vsa/core/signal.hpp"
#include "vsa/core/state.hpp"
#include "vsa/core/stiffness.hpp"

namespace vsa {

// A scenario or study that cannot run; what() names the file (if any) and the key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class IntegratorType { kRk4, kDopri5 };

struct SimSettings {
  IntegratorType integrator = IntegratorType::kRk4;
  double dt = 1e-6;         // s, fixed step (RK4) or initial step (DOPRI5)
  double duration = 4.0;    // s
  double output_dt = 1e-3;  // s, spacing of the output samples
  double rtol = 1e-9;       // DOPRI5 relative tolerance
  double atol = 1e-10;      // DOPRI5 absolute tolerance
  double max_dt = 1e-3;     // s, DOPRI5 largest step
};

// The longest command delay a scenario may ask for, in control periods (loop.delay_periods).
inline constexpr int kMaxDelayPeriods = 10;

// Where the controller's θ̇ and θ̇_pm come from (loop.velocity_source).
enum class VelocitySource {
  kIdeal,    // the plant's velocities (plus loop.noise_rad_s)
  kEncoder,  // the rig's control::VelocityEstimator over the quantised counts (sampled loop only)
};

// Realism of the sampled control loop (all off for the paper's presets).
struct LoopSettings {
  double sample_period = 0.0;  // s, controller period with zero-order hold; 0 = every step
  int encoder_bits = 0;        // counts per revolution = 2^bits; 0 = ideal
  double noise_rad = 0.0;      // rad, standard deviation of angle noise
  double noise_rad_s = 0.0;    // rad/s, standard deviation of velocity noise
  unsigned seed = 1;           // noise seed (runs are reproducible)
  int delay_periods = 0;       // control periods from sampling to the command at the motor
  VelocitySource velocity_source = VelocitySource::kIdeal;
  double velocity_cutoff_Hz = control::kDefaultVelocityCutoff_Hz;  // f_c of the estimator (encoder)
};

struct Scenario {
  std::string name;
  std::string description;
  PlantParams plant{};
  FrictionParams friction{};
  bool gravity = true;
  StiffnessProfile stiffness = StiffnessProfile::constant(100.0);
  StiffnessChainParams chain{};
  Signal input{Signal::Type::kSine, 25.0, 0.0, 1.0};  // open-loop T_pm: the paper's 25·sin(2πt)
  Signal stiffness_input{};                           // T_sm
  Signal disturbance{};                               // T_dd
  ControllerGains controller{ControllerType::kNone};
  bool gravity_compensation = true;  // the controller's nominal model includes m·g·L1
  double model_J_ratio = 1.0;  // J_model / J: the controller's nominal load inertia ÷ plant.J
  Reference reference{};
  LoopSettings loop{};
  SimSettings sim{};
  StateVector initial{};  // all zero unless the scenario says otherwise

  bool closed_loop() const { return controller.type != ControllerType::kNone; }
};

// One panel of a plot: the columns (CSV names) on its left y axis and, in other units, on axes
// right of it (one per unit, in the order the units first appear in y2), against time or against
// another column (an X–Y panel).
struct PlotSpec {
  std::string title;
  std::vector<std::string> y;  // CSV column names, on the left axis
  std::string x = "t";
  std::vector<std::string> y2{};  // on the right axes (initialised: {title, y, x} is complete)
  bool operator==(const PlotSpec&) const = default;
};

struct Variant {
  std::string label;
  Scenario scenario;
};

struct Study {
  std::string name;
  std::string title;
  std::string description;
  std::vector<Variant> variants;  // a plain scenario file gives one variant
  std::vector<PlotSpec> plots;
};

// Parses a scenario from JSON, applying "key=value" overrides (dotted keys, JSON values, or bare
// strings) before validation. `origin` names the file in messages. Throws ScenarioError.
Scenario parse_scenario(const nlohmann::json& j, const std::string& origin,
                        const std::vector<std::string>& overrides = {});
// A study file ({"study":…, "base":…, "variants":[…]}) or a plain scenario file.
Study parse_study(const nlohmann::json& j, const std::string& origin,
                  const std::vector<std::string>& overrides = {});
// The same from JSON text: refuses duplicate keys and nesting deeper than 64 levels, naming the
// key (docs/scenarios.md). load_study reads its file this way.
Study parse_study_text(std::string_view text, const std::string& origin,
                       const std::vector<std::string>& overrides = {});
Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});

// A panel from a study's "plots" entry or a session's layout, `where` naming it in messages
// ("plots[2]"): {"title", "y": [...], "x", "y2": [...]}, every name a Sample column.
PlotSpec parse_plot_spec(const nlohmann::json& j, const std::string& where,
                         const std::string& origin);
// The panel as parse_plot_spec reads it (round-trips).
nlohmann::json to_json(const PlotSpec& p);

// The scenario as JSON, in the same vocabulary parse_scenario reads (round-trips).
nlohmann::json to_json(const Scenario& s);

// Throws ScenarioError naming the key of the first impossible value.
void validate(const Scenario& s, const std::string& origin);

// The plant model of a (valid) scenario.
PlantModel plant_model(const Scenario& s);
// The nominal model the controller of a scenario uses: the scenario's own plant parameters, with
// the load inertia J scaled by `model_J_ratio` (a model error, for robustness studies).
ControllerModel controller_model(const Scenario& s);

}  // namespace vsa
