#include "vsa/hardware/telemetry_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vsa/hardware/bench.hpp"

namespace vsa::hw {

namespace {

template <class... Args>
std::string fmt(const char* format, Args... args) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace

TelemetryBounds telemetry_bounds(const BenchLimits& limits, const ControllerModel& model,
                                 unsigned encoder_bits) {
  constexpr double kTwoPi = 6.283185307179586;
  const double count =
      encoder_bits > 0 ? kTwoPi / std::ldexp(1.0, static_cast<int>(encoder_bits)) : 0.0;
  TelemetryBounds b;
  b.angle_rad = limits.angle_rad;
  b.velocity_rad_s = limits.velocity_rad_s;
  b.twist_rad =
      3.0 * (limits.torque_Nm + model.C_pm * limits.velocity_rad_s) / model.K_a + 4.0 * count;
  b.motor_velocity_rad_s = limits.velocity_rad_s + b.twist_rad * std::sqrt(model.K_a / model.J_pm);
  b.angle_step_tol_rad = 4.0 * count + 1e-3;
  return b;
}

std::optional<TelemetryViolation> check_telemetry(const TelemetryValues& now,
                                                  const TelemetryValues* prev, double dt_s,
                                                  const TelemetryBounds& b) {
  // Written as !(x <= bound) so that a NaN fails too (the wire carries integers, but the values
  // pass through scaling and the checks must not depend on that).
  if (!(std::abs(now.theta) <= b.angle_rad)) {
    return TelemetryViolation{
        TelemetryFault::kAngle,
        fmt("|theta| = %.6g rad above the limit %.6g rad", std::abs(now.theta), b.angle_rad)};
  }
  if (!(std::abs(now.omega) <= b.velocity_rad_s)) {
    return TelemetryViolation{TelemetryFault::kVelocity,
                              fmt("|omega| = %.6g rad/s above the limit %.6g rad/s",
                                  std::abs(now.omega), b.velocity_rad_s)};
  }
  const double twist = std::abs(now.theta_pm - now.theta);
  if (!(twist <= b.twist_rad)) {
    return TelemetryViolation{TelemetryFault::kImplausible,
                              fmt("twist |theta_pm - theta| = %.6g rad, more than the drive's "
                                  "torque limit can produce through K_a (bound %.6g rad)",
                                  twist, b.twist_rad)};
  }
  if (!(std::abs(now.omega_pm) <= b.motor_velocity_rad_s)) {
    return TelemetryViolation{TelemetryFault::kImplausible,
                              fmt("|omega_pm| = %.6g rad/s above the bound "
                                  "%.6g rad/s",
                                  std::abs(now.omega_pm), b.motor_velocity_rad_s)};
  }
  if (prev != nullptr) {
    // Neither angle may move further since the previous believed frame than its velocity bound
    // allows over the rig time between them.
    const auto moved_too_far = [&](const char* name, double now_rad, double prev_rad,
                                   double velocity_bound) -> std::optional<TelemetryViolation> {
      const double step = std::abs(now_rad - prev_rad);
      const double allowed = velocity_bound * dt_s + b.angle_step_tol_rad;
      if (step <= allowed) return std::nullopt;
      return TelemetryViolation{
          TelemetryFault::kImplausible,
          fmt("%s moved %.6g rad in one frame, more than its velocity bound allows (%.6g rad)",
              name, step, allowed)};
    };
    if (auto v = moved_too_far("theta", now.theta, prev->theta, b.velocity_rad_s)) return v;
    if (auto v = moved_too_far("theta_pm", now.theta_pm, prev->theta_pm, b.motor_velocity_rad_s)) {
      return v;
    }
  }
  return std::nullopt;
}

void RigClock::stamp(Result& r) const {
  r.rig_time_us = rig_us_;
  r.rig_time_s = static_cast<double>(rig_us_) * 1e-6;  // from the count, not a running sum of dt
}

RigClock::Result RigClock::accept(double host_s, std::uint32_t rig_us) {
  Result r;
  if (!have_) {
    have_ = true;
    last_us_ = rig_us;
    rig_us_ = rig_us;
    stamp(r);
    first_rig_s_ = r.rig_time_s;
    first_offset_ = min_offset_ = host_s - r.rig_time_s;
    return r;
  }
  // The stamp wraps at 2^32 µs (71 min): the step is the signed difference.
  const auto step_us = static_cast<std::int32_t>(rig_us - last_us_);
  if (step_us <= 0) {
    r.verdict = Verdict::kNotAdvancing;
    stamp(r);
    r.text = step_us == 0
                 ? std::string("did not advance: a new frame with the same stamp (frozen clock)")
                 : fmt("stepped back: a new frame stamped %.6g ms before the "
                       "previous one",
                       -step_us * 1e-3);
    return r;
  }
  const double dt = step_us * 1e-6;
  if (dt > max_age_s_) {
    r.verdict = Verdict::kJumped;
    stamp(r);
    r.text =
        fmt("jumped forward by %.6g ms in one frame (more than the host watchdog, "
            "%.6g ms)",
            dt * 1e3, max_age_s_ * 1e3);
    return r;
  }
  last_us_ = rig_us;
  rig_us_ += step_us;
  stamp(r);
  r.dt_s = dt;
  const double offset = host_s - r.rig_time_s;
  const double elapsed = r.rig_time_s - first_rig_s_;
  const double ahead = first_offset_ - offset - kDriftAllowance * elapsed;
  if (ahead > max_age_s_) {
    r.verdict = Verdict::kAhead;
    r.text =
        fmt("ran %.6g ms ahead of the host's clock (bound %.6g ms)", ahead * 1e3, max_age_s_ * 1e3);
    return r;
  }
  min_offset_ = std::min(min_offset_ + kDriftAllowance * dt, offset);
  r.age_s = offset - min_offset_;
  if (r.age_s > max_age_s_) {
    r.verdict = Verdict::kStale;
    r.text = fmt("a frame %.6g ms old (bound %.6g ms)", r.age_s * 1e3, max_age_s_ * 1e3);
  }
  return r;
}

}  // namespace vsa::hw
