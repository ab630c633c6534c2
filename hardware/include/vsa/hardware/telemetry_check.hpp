#pragma once
// What the host believes of a telemetry frame. Pure code (numbers in, a verdict out), used by the
// bench loop on every frame before the control law sees it. docs/protocol.md, "What the host
// checks", lists every bound and its reason.
#include <cstdint>
#include <optional>
#include <string>

#include "vsa/core/controller.hpp"

namespace vsa::hw {

struct BenchLimits;

// The bounds one frame's values must lie within, derived once from the host's effective limits and
// the controller's nominal model (K_a, C_pm, J_pm): a drive whose torque is clamped to T_lim cannot
// twist the transmission further than a few times T_lim / K_a.
struct TelemetryBounds {
  double angle_rad = 0.0;             // |θ|, the host's angle limit
  double velocity_rad_s = 0.0;        // |θ̇|, the host's velocity limit
  double twist_rad = 0.0;             // |θ_pm − θ|
  double motor_velocity_rad_s = 0.0;  // |θ̇_pm|
  double angle_step_tol_rad = 0.0;    // encoder counts and noise allowed on top of |θ̇|·dt
};

// twist = 3 (T_lim + C_pm·|θ̇|max) / K_a + 4 counts: the factor 3 covers the transmission's
// lightly damped overshoot (ζ ≈ 0.18 with Table 1's values: a torque step overshoots by 1.56×)
// with margin. Motor velocity = |θ̇|max + twist·√(K_a/J_pm) (the twist can change no faster than
// at its own resonance). Step tolerance = 4 encoder counts + 1 mrad of noise.
TelemetryBounds telemetry_bounds(const BenchLimits& limits, const ControllerModel& model,
                                 unsigned encoder_bits);

struct TelemetryValues {
  double theta = 0.0, omega = 0.0, theta_pm = 0.0, omega_pm = 0.0;  // rad, rad/s
};

enum class TelemetryFault : std::uint8_t {
  kAngle,        // |θ| above the angle limit
  kVelocity,     // |θ̇| above the velocity limit
  kImplausible,  // a value no drive within the host's limits can produce
};

struct TelemetryViolation {
  TelemetryFault fault = TelemetryFault::kImplausible;
  std::string text;  // what, the value and the bound
};

// Checks one frame: each value's range, the twist between the motor and the load, and, given the
// previous believed frame `prev` and the rig time dt_s since it, that neither angle moved further
// than its velocity bound allows. Returns nothing when the frame is believable.
std::optional<TelemetryViolation> check_telemetry(const TelemetryValues& now,
                                                  const TelemetryValues* prev, double dt_s,
                                                  const TelemetryBounds& bounds);

// The rig's clock against the host's. Rig time must advance with every frame, by no more than the
// host's watchdog period W in one frame; it must not run ahead of the host's clock by more than W
// (beyond a drift of kDriftAllowance), and a frame that arrives more than W later than the
// freshest frames did is stale: a backlog the host must not control on.
class RigClock {
 public:
  // Crystal drift allowed between the two clocks: 1000 ppm, ten times a common oscillator's.
  static constexpr double kDriftAllowance = 1e-3;

  enum class Verdict : std::uint8_t {
    kOk,
    kNotAdvancing,  // a new frame with the same or an earlier rig time
    kJumped,        // rig time advanced by more than W in one frame
    kAhead,         // rig time ran ahead of the host's clock by more than W
    kStale,         // the frame arrived more than W late (the host fell behind)
  };
  struct Result {
    Verdict verdict = Verdict::kOk;
    double rig_time_s = 0.0;  // unwrapped rig time of this frame
    // The same in whole µs: a difference of two is exact (the time since the arm does not round
    // differently with how long the rig ran before).
    std::int64_t rig_time_us = 0;
    double dt_s = 0.0;   // rig time since the previous accepted frame (0 on the first)
    double age_s = 0.0;  // how much later than the freshest frames this one arrived
    std::string text;    // why, with the numbers (not kOk)
  };

  explicit RigClock(double max_age_s) : max_age_s_(max_age_s) {}
  // host_s: host time at reception; rig_us: the frame's stamp (wraps at 2^32 µs).
  Result accept(double host_s, std::uint32_t rig_us);
  // Forgets the baseline: the next frame starts a new one (after a clock fault).
  void rebase() { have_ = false; }

 private:
  // r's rig time (both units) from rig_us_.
  void stamp(Result& r) const;

  double max_age_s_;
  bool have_ = false;
  std::uint32_t last_us_ = 0;
  std::int64_t rig_us_ = 0;    // unwrapped rig time of the last frame that advanced it, µs
  double first_rig_s_ = 0.0;   // rig time at the baseline's start
  double first_offset_ = 0.0;  // host − rig at the baseline's start
  double min_offset_ = 0.0;  // least host − rig seen (the link's latency), creeping by the drift
};

}  // namespace vsa::hw
