// The scenario key registry: every key once (vsa/core/keys.hpp says what the table drives).
// Adding a scalar key is one entry here plus its use in the model (docs/architecture.md).
#include "vsa/core/keys.hpp"

#include <stdexcept>
#include <type_traits>
#include <utility>

#include "json_reader.hpp"
#include "vsa/core/constants.hpp"

namespace vsa {

namespace {

// A field of any scalar type as the registry's double, and back.
template <class T>
double to_number(T v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<int>(v));
  } else {
    return static_cast<double>(v);
  }
}
template <class T>
T from_number(double v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<int>(v));
  } else if constexpr (std::is_same_v<T, bool>) {
    return v != 0.0;
  } else {
    return static_cast<T>(v);
  }
}

// The table below is laid out by hand, one key per entry (clang-format would put every field of
// every key on its own line).
// clang-format off

// The get and set of a plain member of Scenario ("plant.J").
#define VSA_FIELD(member)                                               \
  .get = [](const Scenario& s) { return to_number(s.member); },        \
  .set = [](Scenario& s, double v) {                                    \
    s.member = from_number<std::remove_cvref_t<decltype(s.member)>>(v); \
  }

// The get and set of a field of the stiffness profile, rebuilt from its settings.
#define VSA_STIFFNESS(field)                                                         \
  .get = [](const Scenario& s) { return to_number(s.stiffness.settings().field); }, \
  .set = [](Scenario& s, double v) {                                                 \
    StiffnessSettings k = s.stiffness.settings();                                    \
    k.field = from_number<std::remove_cvref_t<decltype(k.field)>>(v);                \
    s.stiffness = StiffnessProfile::from_settings(std::move(k));                     \
  }

// When a key's range is checked (validate()): when the model uses it.
bool always(const Scenario&) { return true; }
bool chain_on(const Scenario& s) { return s.chain.enabled; }
bool friction_on(const Scenario& s) { return s.friction.enabled; }
bool stiffness_is(const Scenario& s, StiffnessMode m) { return s.stiffness.mode() == m; }
bool K0_used(const Scenario& s) {
  return stiffness_is(s, StiffnessMode::kConstant) || stiffness_is(s, StiffnessMode::kSine);
}
bool sine_used(const Scenario& s) { return stiffness_is(s, StiffnessMode::kSine); }
bool mechanism_used(const Scenario& s) { return stiffness_is(s, StiffnessMode::kMechanism); }
bool table_used(const Scenario& s) { return stiffness_is(s, StiffnessMode::kTable); }
bool closed_loop(const Scenario& s) { return s.closed_loop(); }
bool pd_used(const Scenario& s) { return s.controller.type == ControllerType::kPd; }
bool smc_used(const Scenario& s) {
  return s.controller.type == ControllerType::kSmc || s.controller.type == ControllerType::kDobSmc;
}
bool layer_used(const Scenario& s) {
  return smc_used(s) && s.controller.switching != SwitchingFunction::kSign;
}
bool observer_used(const Scenario& s) { return s.controller.type == ControllerType::kDobSmc; }
bool estimator_used(const Scenario& s) {
  return closed_loop(s) && s.loop.velocity_source == VelocitySource::kEncoder;
}
bool dopri5_used(const Scenario& s) { return s.sim.integrator == IntegratorType::kDopri5; }
template <Signal Scenario::*kSignal>
bool chirp_used(const Scenario& s) { return (s.*kSignal).type == Signal::Type::kChirp; }
template <Signal Scenario::*kSignal>
bool band_used(const Scenario& s) {  // f1_hz: the chirp's end, the multisine's highest line
  return (s.*kSignal).type == Signal::Type::kChirp || (s.*kSignal).type == Signal::Type::kMultisine;
}
template <Signal Scenario::*kSignal>
bool multisine_used(const Scenario& s) { return (s.*kSignal).type == Signal::Type::kMultisine; }
template <Signal Scenario::*kSignal>
bool prbs_used(const Scenario& s) { return (s.*kSignal).type == Signal::Type::kPrbs; }

constexpr std::string_view kSignalTypes[] = {"none", "constant", "step", "sine", "chirp",
                                             "multisine", "prbs"};
constexpr std::string_view kStiffnessModes[] = {"constant", "sine", "mechanism", "table"};
constexpr std::string_view kDrives[] = {"load", "chain"};
constexpr std::string_view kTableOver[] = {"angle", "time"};  // StiffnessTable::over_time
constexpr std::string_view kControllerTypes[] = {"none", "pd", "smc", "dob_smc"};
constexpr std::string_view kSwitching[] = {"sign", "sat", "tanh"};
constexpr std::string_view kReferenceTypes[] = {"none", "constant", "step", "sine"};
constexpr std::string_view kIntegrators[] = {"rk4", "dopri5"};
constexpr std::string_view kVelocitySources[] = {"ideal", "encoder"};  // VelocitySource

// The keys of one time signal: the open-loop input T_pm, T_sm or the disturbance T_dd.
#define VSA_SIGNAL_KEYS(object, member, what)                                                       \
  {.path = object ".type", .type = KeyType::kChoice, .doc = what ": its shape",                    \
   .choices = kSignalTypes, .in_use = always, VSA_FIELD(member.type)},                              \
  {.path = object ".amplitude_Nm", .type = KeyType::kNumber, .unit = "N·m",                         \
   .doc = what ": amplitude (the step's size)", .range = {-1e3, 1e3}, .in_use = always,             \
   VSA_FIELD(member.amplitude)},                                                                    \
  {.path = object ".offset_Nm", .type = KeyType::kNumber, .unit = "N·m",                            \
   .doc = what ": offset added to every shape", .range = {-1e3, 1e3}, .in_use = always,             \
   VSA_FIELD(member.offset)},                                                                       \
  {.path = object ".frequency_hz", .type = KeyType::kNumber, .unit = "Hz",                          \
   .doc = what ": sine frequency, chirp start frequency, multisine lowest line", .range = {0, 1e4}, \
   .in_use = always, VSA_FIELD(member.frequency_hz)},                                               \
  {.path = object ".phase_rad", .type = KeyType::kNumber, .unit = "rad",                            \
   .doc = what ": sine phase", .range = {-1e3, 1e3}, .in_use = always,                              \
   VSA_FIELD(member.phase_rad)},                                                                    \
  {.path = object ".t0", .type = KeyType::kNumber, .unit = "s",                                     \
   .doc = what ": step time, chirp, multisine and PRBS start", .range = {-1e5, 1e5},                \
   .in_use = always,                                                                                \
   VSA_FIELD(member.t0)},                                                                           \
  {.path = object ".f1_hz", .type = KeyType::kNumber, .unit = "Hz",                                 \
   .doc = what ": chirp end frequency, multisine highest line", .range = {0, 1e4},                  \
   .in_use = band_used<&Scenario::member>, VSA_FIELD(member.f1_hz)},                                \
  {.path = object ".sweep_s", .type = KeyType::kNumber, .unit = "s",                                \
   .doc = what ": chirp duration (linear sweep, then f1_hz)", .range = {0, 1e5, true},              \
   .in_use = chirp_used<&Scenario::member>, VSA_FIELD(member.sweep_s)},                             \
  {.path = object ".period_s", .type = KeyType::kNumber, .unit = "s",                               \
   .doc = what ": multisine period; its lines are the harmonics k/period_s in "                     \
          "[frequency_hz, f1_hz], Schroeder phases, the RMS of a sine of amplitude_Nm",             \
   .range = {0, 1e5, true}, .in_use = multisine_used<&Scenario::member>,                            \
   VSA_FIELD(member.period_s)},                                                                     \
  {.path = object ".prbs_order", .type = KeyType::kInteger,                                         \
   .doc = what ": PRBS register length n: a maximal-length sequence of 2^n − 1 bits, ±amplitude_Nm",\
   .range = {kMinPrbsOrder, kMaxPrbsOrder}, .in_use = prbs_used<&Scenario::member>,                 \
   VSA_FIELD(member.prbs_order)},                                                                   \
  {.path = object ".bit_s", .type = KeyType::kNumber, .unit = "s",                                  \
   .doc = what ": PRBS bit duration (flat spectrum to about 0.44/bit_s)", .range = {0, 1e5, true},  \
   .in_use = prbs_used<&Scenario::member>, VSA_FIELD(member.bit_s)}

#define VSA_INITIAL_KEY(name, index, si_unit, what)                                             \
  {.path = "initial." name, .type = KeyType::kNumber, .unit = si_unit, .doc = "initial " what, \
   .range = {-1e3, 1e3}, .in_use = always, VSA_FIELD(initial[index])}

const ScenarioKey kKeys[] = {
    {.path = "name", .type = KeyType::kString, .doc = "label of the run (default: the file name)",
     .in_use = always, .text = &Scenario::name},
    {.path = "description", .type = KeyType::kString, .doc = "free text", .in_use = always,
     .text = &Scenario::description},

    // plant (Eq. 1, Table 1)
    {.path = "plant.J", .type = KeyType::kNumber, .unit = "kg·m²", .symbol = "J",
     .doc = "Load inertia (Eq. 1)", .range = {0, 100, true}, .in_use = always, VSA_FIELD(plant.J)},
    {.path = "plant.C", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C",
     .doc = "Load damping (Eq. 1)", .range = {0, 1e3}, .in_use = always, VSA_FIELD(plant.C)},
    {.path = "plant.m", .type = KeyType::kNumber, .unit = "kg", .symbol = "m",
     .doc = "Mass of the lower leg (Table 1)", .range = {0, 1e3}, .in_use = always,
     VSA_FIELD(plant.m)},
    {.path = "plant.g", .type = KeyType::kNumber, .unit = "m/s²", .symbol = "g",
     .doc = "Gravitational acceleration", .range = {0, 100}, .in_use = always, VSA_FIELD(plant.g)},
    {.path = "plant.L1", .type = KeyType::kNumber, .unit = "m", .symbol = "L1",
     .doc = "Axis to centre of mass of the lower leg", .range = {0, 10}, .in_use = always,
     VSA_FIELD(plant.L1)},
    {.path = "plant.J_pm", .type = KeyType::kNumber, .unit = "kg·m²", .symbol = "J_pm",
     .doc = "Position-motor inertia (Table 1)", .range = {0, 100, true}, .in_use = always,
     VSA_FIELD(plant.J_pm)},
    {.path = "plant.C_pm", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C_pm",
     .doc = "Position-motor damping (Table 1)", .range = {0, 1e3}, .in_use = always,
     VSA_FIELD(plant.C_pm)},
    {.path = "plant.K_a", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "K_a",
     .doc = "Transmission stiffness of the position motor (Table 1)", .range = {0, 1e7, true},
     .in_use = always, VSA_FIELD(plant.K_a)},
    {.path = "plant.C_a", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C_a",
     .doc = "Transmission damping of the position motor (Table 1)", .range = {0, 1e3},
     .in_use = always, VSA_FIELD(plant.C_a)},
    {.path = "plant.J_sm", .type = KeyType::kNumber, .unit = "kg·m²", .symbol = "J_sm",
     .doc = "Stiffness-motor inertia (docs/model.md)", .range = {0, 100, true},
     .in_use = chain_on, VSA_FIELD(plant.J_sm)},
    {.path = "plant.C_sm", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C_sm",
     .doc = "Stiffness-motor damping", .range = {0, 1e3}, .in_use = chain_on,
     VSA_FIELD(plant.C_sm)},
    {.path = "plant.K_a1", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "K_a1",
     .doc = "Stiffness-chain transmission stiffness", .range = {0, 1e7, true},
     .in_use = chain_on, VSA_FIELD(plant.K_a1)},
    {.path = "plant.C_a1", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C_a1",
     .doc = "Stiffness-chain transmission damping", .range = {0, 1e3}, .in_use = chain_on,
     VSA_FIELD(plant.C_a1)},
    {.path = "plant.J_1", .type = KeyType::kNumber, .unit = "kg·m²", .symbol = "J_1",
     .doc = "Ball-screw / cam inertia of the stiffness chain", .range = {0, 100, true},
     .in_use = chain_on, VSA_FIELD(plant.J_1)},
    {.path = "plant.C_1", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "C_1",
     .doc = "Ball-screw / cam damping of the stiffness chain", .range = {0, 1e3},
     .in_use = chain_on, VSA_FIELD(plant.C_1)},

    // friction (Eq. 3)
    {.path = "friction.enabled", .type = KeyType::kBoolean,
     .doc = "LuGre friction T_f1 on the load (Eq. 3)", .in_use = always,
     VSA_FIELD(friction.enabled)},
    {.path = "friction.delta0", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "δ0",
     .doc = "LuGre bristle stiffness (Eq. 3)", .range = {0, 1e7, true}, .in_use = friction_on,
     VSA_FIELD(friction.delta0)},
    {.path = "friction.delta1", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "δ1",
     .doc = "LuGre bristle damping (Eq. 3)", .range = {0, 1e4}, .in_use = friction_on,
     VSA_FIELD(friction.delta1)},
    {.path = "friction.delta2", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "δ2",
     .doc = "LuGre viscous coefficient (Eq. 3)", .range = {0, 1e3}, .in_use = friction_on,
     VSA_FIELD(friction.delta2)},
    {.path = "friction.T_c", .type = KeyType::kNumber, .unit = "N·m", .symbol = "T_c1",
     .doc = "Coulomb torque (Eq. 3)", .range = {0, 1e3, true}, .in_use = friction_on,
     VSA_FIELD(friction.T_c)},
    {.path = "friction.T_s", .type = KeyType::kNumber, .unit = "N·m", .symbol = "T_s1",
     .doc = "Static torque (Eq. 3); T_s ≥ T_c", .range = {0, 1e3, true}, .in_use = friction_on,
     VSA_FIELD(friction.T_s)},
    {.path = "friction.v_s", .type = KeyType::kNumber, .unit = "rad/s", .symbol = "θ̇_s",
     .doc = "Stribeck velocity (Eq. 3)", .range = {0, 1e3, true}, .in_use = friction_on,
     VSA_FIELD(friction.v_s)},

    {.path = "gravity.enabled", .type = KeyType::kBoolean, .doc = "m·g·L1·sin θ on the load",
     .in_use = always, VSA_FIELD(gravity)},

    // stiffness (Eq. 1, Eq. 2)
    {.path = "stiffness.mode", .type = KeyType::kChoice, .doc = "how K of Eq. 1 varies",
     .choices = kStiffnessModes, .in_use = always, VSA_STIFFNESS(mode)},
    {.path = "stiffness.K0", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "K0",
     .doc = "Stiffness of the mechanism, T_vs = ∫K dθ (Eq. 1); the sine's mean",
     .range = {0, 1e6}, .slider = {0.0, 500.0, false, 1}, .in_use = K0_used, VSA_STIFFNESS(K0)},
    {.path = "stiffness.amplitude", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "A_K",
     .doc = "Amplitude of the stiffness sine K0 + A·sin(2πft + φ); |A| ≤ K0",
     .range = {-1e6, 1e6}, .slider = {0.0, 250.0, false, 1}, .in_use = sine_used,
     VSA_STIFFNESS(amplitude)},
    {.path = "stiffness.frequency_hz", .type = KeyType::kNumber, .unit = "Hz", .symbol = "f_K",
     .doc = "Frequency of the stiffness sine", .range = {0, 1e4},
     .slider = {0.01, 20.0, true, 3}, .in_use = sine_used, VSA_STIFFNESS(frequency_hz)},
    {.path = "stiffness.phase_rad", .type = KeyType::kNumber, .unit = "rad", .symbol = "φ_K",
     .doc = "Phase of the stiffness sine", .range = {-1e3, 1e3}, .in_use = sine_used,
     VSA_STIFFNESS(phase_rad)},
    {.path = "stiffness.drive", .type = KeyType::kChoice,
     .doc = "angle driving `mechanism` or an angle `table`: θ (load) or θ_1 (chain)",
     .choices = kDrives, .in_use = always, VSA_STIFFNESS(drive)},
    {.path = "stiffness.geometry.E", .type = KeyType::kNumber, .unit = "Pa", .symbol = "E",
     .doc = "Young's modulus of the beam (Eq. 2)", .range = {0, 1e13, true},
     .in_use = mechanism_used, VSA_STIFFNESS(geometry.E)},
    {.path = "stiffness.geometry.width", .type = KeyType::kNumber, .unit = "m", .symbol = "b",
     .doc = "Beam width, I = b·t³/12 (Eq. 2)", .range = {0, 1, true}, .in_use = mechanism_used,
     VSA_STIFFNESS(geometry.width)},
    {.path = "stiffness.geometry.thickness", .type = KeyType::kNumber, .unit = "m", .symbol = "t",
     .doc = "Beam thickness (Eq. 2)", .range = {0, 1, true}, .in_use = mechanism_used,
     VSA_STIFFNESS(geometry.thick)},
    {.path = "stiffness.geometry.l", .type = KeyType::kNumber, .unit = "m", .symbol = "l",
     .doc = "Free length of the beam (Eq. 2)", .range = {0, 1, true}, .in_use = mechanism_used,
     VSA_STIFFNESS(geometry.l)},
    {.path = "stiffness.geometry.e", .type = KeyType::kNumber, .unit = "m", .symbol = "e",
     .doc = "Eccentric distance of the cam (Eq. 2)", .range = {0, 1, true},
     .in_use = mechanism_used, VSA_STIFFNESS(geometry.e)},
    {.path = "stiffness.geometry.r_t", .type = KeyType::kNumber, .unit = "m", .symbol = "r_t",
     .doc = "Roller radius (Eq. 2)", .range = {0, 1, true}, .in_use = mechanism_used,
     VSA_STIFFNESS(geometry.r_t)},
    {.path = "stiffness.geometry.r", .type = KeyType::kNumber, .unit = "m", .symbol = "r",
     .doc = "Roller centre to cam axis (Eq. 2); r > r_t", .range = {0, 1, true},
     .in_use = mechanism_used, VSA_STIFFNESS(geometry.r)},
    {.path = "stiffness.geometry.h", .type = KeyType::kNumber, .unit = "m", .symbol = "h",
     .doc = "Maximum travel of the push rod (Eq. 2)", .range = {0, 1, true},
     .in_use = mechanism_used, VSA_STIFFNESS(geometry.h)},
    {.path = "stiffness.geometry.theta0", .type = KeyType::kNumber, .unit = "rad", .symbol = "θ0",
     .doc = "Cam angle at the maximum extending stroke (Eq. 2)", .range = {0, kTwoPi, true},
     .in_use = mechanism_used, VSA_STIFFNESS(geometry.theta0)},
    {.path = "stiffness.table.over", .type = KeyType::kChoice, .doc = "what a table's x is",
     .choices = kTableOver, .in_use = always, VSA_STIFFNESS(table.over_time)},
    {.path = "stiffness.table.points", .type = KeyType::kPoints, .unit = "s or rad, N·m/rad",
     .doc = "[x, K] pairs, required with `table`: ≥ 2 points, x strictly increasing",
     .range = {0, 1e6}, .in_use = table_used},

    {.path = "stiffness_chain.enabled", .type = KeyType::kBoolean,
     .doc = "integrate the stiffness-motor chain; needed by `drive: chain`", .in_use = always,
     VSA_FIELD(chain.enabled)},
    {.path = "stiffness_chain.T_r", .type = KeyType::kNumber, .unit = "N·m", .symbol = "T_r",
     .doc = "Load torque on the ball screw of the stiffness chain", .range = {-1e3, 1e3},
     .in_use = chain_on, VSA_FIELD(chain.T_r)},

    VSA_SIGNAL_KEYS("input", input, "open-loop T_pm (ignored in closed loop)"),
    VSA_SIGNAL_KEYS("stiffness_input", stiffness_input, "T_sm, the stiffness-motor torque"),
    VSA_SIGNAL_KEYS("disturbance", disturbance, "T_dd on the load (opposes positive θ̇)"),

    // controller (Eq. 9–29; PD for comparison)
    {.path = "controller.type", .type = KeyType::kChoice,
     .doc = "control law of the position motor; `none` = open loop (Section 3)",
     .choices = kControllerTypes, .in_use = always, VSA_FIELD(controller.type)},
    {.path = "controller.kp1", .type = KeyType::kNumber, .unit = "1/s", .symbol = "k_p1",
     .doc = "Slope of the sliding surface s1 = ė1 + k_p1·e1 (Eq. 21)", .range = {0, 1e6, true},
     .slider = {1.0, 1e4, true, 1}, .in_use = smc_used, VSA_FIELD(controller.kp1)},
    {.path = "controller.kp2", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "k_p2",
     .doc = "Reaching gain on s1 in the desired torque T_a* (Eq. 24)", .range = {0, 1e6, true},
     .slider = {0.1, 1e3, true, 2}, .in_use = smc_used, VSA_FIELD(controller.kp2)},
    {.path = "controller.eta1", .type = KeyType::kNumber, .unit = "N·m", .symbol = "η1",
     .doc = "Switching gain η1·sgn(s1) (Eq. 24): larger is more robust, more chattering",
     .range = {0, 1e3}, .slider = {1e-3, 10.0, true, 4}, .in_use = smc_used,
     VSA_FIELD(controller.eta1)},
    {.path = "controller.X", .type = KeyType::kNumber, .symbol = "X",
     .doc = "Observer gain X (Eq. 10, 11); must satisfy the LMI of Eq. 18 for ξ and Ω",
     .range = {0, 1e6, true}, .slider = {0.01, 100.0, true, 3}, .in_use = observer_used,
     VSA_FIELD(controller.X)},
    {.path = "controller.xi", .type = KeyType::kNumber, .unit = "kg·m²/s", .symbol = "ξ",
     .doc = "Bound ξ ≥ ‖J̇‖ in Eq. 18", .range = {0, 1e6}, .slider = {1e-3, 10.0, true, 4},
     .in_use = observer_used, VSA_FIELD(controller.xi)},
    {.path = "controller.Omega", .type = KeyType::kNumber, .symbol = "Ω",
     .doc = "Ω of the LMI X + Xᵀ − XᵀJ̇X ≥ Ω (Eq. 18)", .range = {0, 1e6, true},
     .slider = {1e-3, 10.0, true, 4}, .in_use = observer_used, VSA_FIELD(controller.Omega)},
    {.path = "controller.switching", .type = KeyType::kChoice,
     .doc = "switching function of the sliding-mode term", .choices = kSwitching,
     .in_use = always, VSA_FIELD(controller.switching)},
    {.path = "controller.boundary_layer", .type = KeyType::kNumber, .unit = "rad/s",
     .symbol = "φ", .doc = "Boundary layer of sat(s1/φ) or tanh(s1/φ)", .range = {0, 1e3, true},
     .slider = {1e-4, 10.0, true, 4}, .in_use = layer_used, VSA_FIELD(controller.boundary_layer)},
    {.path = "controller.Kp", .type = KeyType::kNumber, .unit = "N·m/rad", .symbol = "K_p",
     .doc = "PD proportional gain", .range = {0, 1e7, true}, .slider = {1.0, 1e4, true, 1},
     .in_use = pd_used, VSA_FIELD(controller.Kp)},
    {.path = "controller.Kd", .type = KeyType::kNumber, .unit = "N·m·s/rad", .symbol = "K_d",
     .doc = "PD derivative gain", .range = {0, 1e5}, .slider = {0.01, 100.0, true, 3},
     .in_use = pd_used, VSA_FIELD(controller.Kd)},
    {.path = "controller.torque_limit_Nm", .type = KeyType::kNumber, .unit = "N·m",
     .symbol = "T_max", .doc = "|T_pm| limit, 0 = none; a reference that needs more is refused",
     .range = {0, 1e4}, .in_use = closed_loop, VSA_FIELD(controller.torque_limit_Nm)},
    {.path = "controller.gravity_compensation", .type = KeyType::kBoolean,
     .doc = "the controller's nominal model includes m·g·L1 (G2 in Eq. 24)", .in_use = always,
     VSA_FIELD(gravity_compensation)},
    {.path = "controller.model_J_ratio", .type = KeyType::kNumber, .symbol = "J_model/J",
     .doc = "the controller's nominal J ÷ plant.J, in L1 (Eq. 10) and T_a* (Eq. 24); 1 = exact",
     .range = {0.1, 10.0}, .slider = {0.25, 4.0, true, 3}, .in_use = closed_loop,
     VSA_FIELD(model_J_ratio)},

    // reference θd (Section 4)
    {.path = "reference.type", .type = KeyType::kChoice, .doc = "desired load angle θd(t)",
     .choices = kReferenceTypes, .in_use = always, VSA_FIELD(reference.type)},
    {.path = "reference.amplitude", .type = KeyType::kNumber, .unit = "rad", .symbol = "A_d",
     .doc = "Amplitude of θd (step size for a step)", .range = {-100, 100},
     .slider = {-1.5, 1.5, false, 4}, .in_use = closed_loop, VSA_FIELD(reference.amplitude)},
    {.path = "reference.offset", .type = KeyType::kNumber, .unit = "rad", .symbol = "θd0",
     .doc = "Offset of θd (initial value of a step)", .range = {-100, 100},
     .slider = {-1.5, 1.5, false, 4}, .in_use = closed_loop, VSA_FIELD(reference.offset)},
    {.path = "reference.frequency_hz", .type = KeyType::kNumber, .unit = "Hz", .symbol = "f_d",
     .doc = "Frequency of the sine reference", .range = {0, 100},
     .slider = {0.01, 20.0, true, 3}, .in_use = closed_loop, VSA_FIELD(reference.frequency_hz)},
    {.path = "reference.phase_rad", .type = KeyType::kNumber, .unit = "rad", .symbol = "φ_d",
     .doc = "Phase of the sine reference", .range = {-1e3, 1e3}, .in_use = closed_loop,
     VSA_FIELD(reference.phase_rad)},
    {.path = "reference.t0", .type = KeyType::kNumber, .unit = "s", .symbol = "t0",
     .doc = "Time of the step", .range = {-1e5, 1e5}, .slider = {0.0, 10.0, false, 3},
     .in_use = closed_loop, VSA_FIELD(reference.t0)},

    // loop: realism of the sampled control loop
    {.path = "loop.sample_period", .type = KeyType::kNumber, .unit = "s", .symbol = "T_ctl",
     .doc = "controller period with zero-order hold; 0 = every step", .range = {0, 1},
     .in_use = always, VSA_FIELD(loop.sample_period)},
    {.path = "loop.encoder_bits", .type = KeyType::kInteger,
     .doc = "2^bits counts per revolution; 0 = ideal", .range = {0, 40}, .in_use = always,
     VSA_FIELD(loop.encoder_bits)},
    {.path = "loop.noise_rad", .type = KeyType::kNumber, .unit = "rad",
     .doc = "standard deviation of the angle noise", .range = {0, 1}, .in_use = always,
     VSA_FIELD(loop.noise_rad)},
    {.path = "loop.noise_rad_s", .type = KeyType::kNumber, .unit = "rad/s",
     .doc = "standard deviation of the velocity noise (velocity_source ideal)", .range = {0, 100},
     .in_use = always, VSA_FIELD(loop.noise_rad_s)},
    {.path = "loop.seed", .type = KeyType::kInteger, .doc = "noise seed: runs are reproducible",
     .range = {0, 2147483647}, .in_use = always, VSA_FIELD(loop.seed)},
    {.path = "loop.delay_periods", .type = KeyType::kInteger,
     .doc = "control periods from sampling to the command at the motor (a host loop's delay)",
     .range = {0, kMaxDelayPeriods}, .in_use = closed_loop, VSA_FIELD(loop.delay_periods),
     .restarts_run = true},
    {.path = "loop.velocity_source", .type = KeyType::kChoice,
     .doc = "the controller's θ̇, θ̇_pm: the plant's, or the rig's estimator over the encoder counts "
            "(needs loop.sample_period > 0)",
     .choices = kVelocitySources, .in_use = closed_loop, VSA_FIELD(loop.velocity_source),
     .restarts_run = true},
    {.path = "loop.velocity_cutoff_Hz", .type = KeyType::kNumber, .unit = "Hz", .symbol = "f_c",
     .doc = "low-pass cutoff of the encoder velocity estimator; the default is the rig's",
     .range = {0, 1e6, true}, .in_use = estimator_used, VSA_FIELD(loop.velocity_cutoff_Hz),
     .restarts_run = true},

    // sim: the integrator
    {.path = "sim.integrator", .type = KeyType::kChoice,
     .doc = "fixed-step RK4 (the paper) or error-controlled DOPRI5", .choices = kIntegrators,
     .in_use = always, VSA_FIELD(sim.integrator), .restarts_run = true},
    {.path = "sim.dt", .type = KeyType::kNumber, .unit = "s", .symbol = "h",
     .doc = "Integration step (initial step for DOPRI5)", .range = {0, 1e-2, true},
     .slider = {1e-7, 1e-3, true, 8}, .in_use = always, VSA_FIELD(sim.dt), .restarts_run = true},
    {.path = "sim.duration", .type = KeyType::kNumber, .unit = "s", .symbol = "t_end",
     .doc = "Length of the run", .range = {0, 1e5, true}, .slider = {0.01, 60.0, true, 3},
     .in_use = always, VSA_FIELD(sim.duration), .restarts_run = true},
    {.path = "sim.output_dt", .type = KeyType::kNumber, .unit = "s", .symbol = "Δt_out",
     .doc = "Spacing of the output samples; ≥ sim.dt, a multiple of it for rk4",
     .range = {0, 1e5, true}, .slider = {1e-5, 0.1, true, 6}, .in_use = always,
     VSA_FIELD(sim.output_dt), .restarts_run = true},
    {.path = "sim.rtol", .type = KeyType::kNumber, .doc = "DOPRI5 relative tolerance",
     .range = {1e-13, 0.5}, .in_use = dopri5_used, VSA_FIELD(sim.rtol), .restarts_run = true},
    {.path = "sim.atol", .type = KeyType::kNumber, .doc = "DOPRI5 absolute tolerance",
     .range = {1e-20, 1}, .in_use = dopri5_used, VSA_FIELD(sim.atol), .restarts_run = true},
    {.path = "sim.max_dt", .type = KeyType::kNumber, .unit = "s", .symbol = "h_max",
     .doc = "DOPRI5 largest step", .range = {0, 1, true}, .in_use = dopri5_used,
     VSA_FIELD(sim.max_dt), .restarts_run = true},

    // initial state
    VSA_INITIAL_KEY("theta", kTheta, "rad", "load angle θ"),
    VSA_INITIAL_KEY("omega", kOmega, "rad/s", "load velocity θ̇"),
    VSA_INITIAL_KEY("theta_pm", kThetaPm, "rad", "position-motor angle θ_pm"),
    VSA_INITIAL_KEY("omega_pm", kOmegaPm, "rad/s", "position-motor velocity θ̇_pm"),
    VSA_INITIAL_KEY("z", kZ, "rad", "LuGre bristle state z (Eq. 3)"),
    VSA_INITIAL_KEY("theta_sm", kThetaSm, "rad", "stiffness-motor angle θ_sm"),
    VSA_INITIAL_KEY("omega_sm", kOmegaSm, "rad/s", "stiffness-motor velocity θ̇_sm"),
    VSA_INITIAL_KEY("theta_1", kTheta1, "rad", "stiffness-chain angle θ_1"),
    VSA_INITIAL_KEY("omega_1", kOmega1, "rad/s", "stiffness-chain velocity θ̇_1"),
};

#undef VSA_FIELD
#undef VSA_STIFFNESS
#undef VSA_SIGNAL_KEYS
#undef VSA_INITIAL_KEY

// clang-format on

}  // namespace

std::span<const ScenarioKey> scenario_keys() {
  return kKeys;
}

std::string range_text(const ValueRange& r) {
  std::string text = r.lo_open ? "(" : "[";
  text += detail::number_text(r.lo);
  text += ", ";
  text += detail::number_text(r.hi);
  text += ']';
  return text;
}

const ScenarioKey* find_scenario_key(std::string_view path) {
  for (const ScenarioKey& k : kKeys) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

const ScenarioKey& scenario_key(std::string_view path) {
  if (const ScenarioKey* k = find_scenario_key(path)) return *k;
  throw std::logic_error("no scenario key " + std::string(path));
}

std::string key_type_text(const ScenarioKey& k) {
  switch (k.type) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kBoolean:
      return "bool";
    case KeyType::kString:
      return "string";
    case KeyType::kPoints:
      return "[[x, K], …]";
    case KeyType::kChoice: {
      std::string text;
      for (std::string_view c : k.choices) text += (text.empty() ? "" : " | ") + std::string(c);
      return text;
    }
  }
  return "";
}

std::string key_range_text(const ScenarioKey& k) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      return range_text(k.range);
    case KeyType::kPoints:
      return "x " + range_text(kTablePointXRange) + ", K " + range_text(k.range);
    default:
      return "";
  }
}

std::string key_value_text(const ScenarioKey& k, const Scenario& s) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
      return detail::number_text(k.get(s));
    case KeyType::kBoolean:
      return k.get(s) != 0.0 ? "true" : "false";
    case KeyType::kChoice:
      return std::string(k.choices[static_cast<std::size_t>(k.get(s))]);
    case KeyType::kString:
      return "\"" + s.*(k.text) + "\"";
    case KeyType::kPoints:
      return "";
  }
  return "";
}

}  // namespace vsa
