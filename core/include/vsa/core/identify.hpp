#pragma once
// Identification of the rig (issue 15): fit a chosen subset of scenario keys to a record of θ,
// θ_pm (and θ̇ where present) driven by the recorded T_pm, by output error with multiple shooting
// (each segment's starting state fitted) and a cluster-robust covariance over the segments
// (docs/model.md, "Identification (issue 15)"). Qt-free; Ceres stays behind this header.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vsa/core/scenario.hpp"

namespace vsa {

// A record or a request that cannot be fitted; what() names the file, row, column or key.
class IdentifyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A measured record: one entry per row, time strictly increasing. The measured T_pm is the input
// in open and in closed loop alike.
struct IdentRecord {
  std::string origin;                // file name (or "record") for messages
  std::vector<double> t_s;           // s
  std::vector<double> theta_rad;     // θ
  std::vector<double> theta_pm_rad;  // θ_pm
  std::vector<double> T_pm_Nm;       // T_pm, between rows as IdentifyOptions::hold says
  // θ̇ and θ̇_pm when the record has them (else empty): fitted as extra channels when
  // IdentifyOptions::fit_velocities is set, and the segments' first guess of their starting
  // velocity either way.
  std::vector<double> omega_rad_s;
  std::vector<double> omega_pm_rad_s;

  std::size_t size() const { return t_s.size(); }
  bool has_velocities() const { return !omega_rad_s.empty(); }
};

// Throws IdentifyError naming the row and the column of the first NaN or infinity, the row where
// time does not increase, columns of unequal length, or a record of fewer than kMinIdentRows.
void validate_record(const IdentRecord& r);
inline constexpr std::size_t kMinIdentRows = 50;

// A record from CSV text with a header row, columns matched by name: t, theta, theta_pm, T_pm and
// optionally omega, omega_pm (a `vsa-sim run` CSV; with a "variant" column only the rows of
// `variant`, or of the only variant). Throws IdentifyError naming the missing column or the
// malformed line; the result is validated.
IdentRecord parse_run_csv(std::string_view text, const std::string& origin,
                          const std::string& variant = {});
IdentRecord read_run_csv(const std::filesystem::path& csv, const std::string& variant = {});

// How T_pm acts between two rows.
enum class InputHold {
  // Held: a row's T_pm is the torque applied over the interval that ends at that row (a sampled
  // command logged with the state it produced: `vsa-sim run` in closed loop, a rig's T_meas).
  kZeroOrder,
  kSmooth,  // a cubic (Catmull–Rom) through the rows: a continuous open-loop signal sampled by
            // the logger (a straight line would be off by (ω·h)²/8 and bias K_a)
};

struct IdentifyOptions {
  double segment_s = 0.1;   // s, multiple-shooting segment length (docs/model.md: why 0.1)
  double substep_s = 2e-5;  // s, RK4 step inside a row (stable for the transmission mode)
  InputHold hold = InputHold::kZeroOrder;
  bool fit_velocities = false;  // fit θ̇, θ̇_pm too (only when the record has them)
  int max_iterations = 50;
  int threads = 2;  // residual blocks evaluated in parallel
};

// After each solver iteration. Return false to cancel (the result then has cancelled = true and
// the values of the last completed iteration).
struct IdentifyProgress {
  int iteration = 0;
  double cost = 0.0;  // ½·Σ r², r the scaled residuals (docs/model.md)
};
using IdentifyCallback = std::function<bool(const IdentifyProgress&)>;

struct IdentifyRequest {
  IdentRecord record;
  Scenario base;                  // every value not fitted, and the starting values
  std::vector<std::string> keys;  // scenario keys to fit (kIdentifiableKeys)
  IdentifyOptions options{};
  IdentifyCallback progress{};                // may be empty
  const std::atomic<bool>* cancel = nullptr;  // may be null; set from another thread to cancel
};

// The keys `identify` can fit.
inline constexpr std::string_view kIdentifiableKeys[] = {
    "plant.J",      "plant.C",         "plant.m",         "plant.L1",        "plant.K_a",
    "plant.C_a",    "plant.J_pm",      "plant.C_pm",      "friction.T_c",    "friction.T_s",
    "friction.v_s", "friction.delta0", "friction.delta1", "friction.delta2", "stiffness.K0",
};

struct FittedParameter {
  std::string key;
  double value = 0.0;      // the estimate, in the key's unit
  double std_error = 0.0;  // the sandwich over the segments (docs/model.md); NaN when not
                           // identifiable
  double initial = 0.0;    // the base scenario's value
  bool at_bound = false;   // the estimate sits on the key's range limit
};

struct ChannelFit {
  std::string channel;           // "theta", "theta_pm", "omega", "omega_pm"
  double nrmse = 0.0;            // rms(sim − measured) / std(measured)
  std::vector<double> residual;  // sim − measured per row, in the channel's unit (at a segment's
                                 // first row its fitted start)
};

struct IdentifyResult {
  std::vector<FittedParameter> parameters;       // in the order of the request's keys
  std::vector<std::vector<double>> correlation;  // parameters × parameters
  std::vector<ChannelFit> channels;
  std::vector<double> t_s;            // the rows' times, for the residual plots
  std::vector<std::string> warnings;  // not identifiable, highly correlated, never reverses, …
  Scenario fitted;                    // the base with the estimates in place
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  std::size_t segments = 0;
  bool cancelled = false;
};

// Fits `keys` to the record. Throws IdentifyError (a key that is not a scenario key or not
// identifiable, m and L1 together, a stiffness chain that the record does not measure, an
// invalid record) before any work; a simulation that diverges for every parameter is reported as
// IdentifyError too.
IdentifyResult identify(const IdentifyRequest& request);

// The report `vsa-sim identify --report` writes: {"parameters": {key: {value, std_error,
// initial, at_bound}}, "correlation", "nrmse": {channel: …}, "warnings", "cost", "iterations",
// "segments", "record"}.
nlohmann::json identify_report_json(const IdentifyResult& result, const IdentRecord& record);

// Item 5 of issue 15, the paper as data: the load inertia J (kg·m²) in [lo, hi] at which the
// first variant of the Table 2 study (`table2`) has the response time `target_s` (2 % band), by
// bisection on the monotone part (docs/model.md, "Table 2 as data"). Throws IdentifyError when
// the response time does not bracket the target on [lo, hi].
struct InertiaFromResponse {
  double J_kgm2 = 0.0;
  double response_time_s = 0.0;  // at J_kgm2
  int evaluations = 0;
};
InertiaFromResponse load_inertia_for_response_time(const Study& table2, double target_s,
                                                   double lo_kgm2, double hi_kgm2,
                                                   double tolerance_s = 1e-5);

}  // namespace vsa
