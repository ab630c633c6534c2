#include "vsa/rig/rig_core.hpp"

#include <algorithm>
#include <cmath>

namespace vsa::rig {

namespace {
constexpr double kPi = 3.14159265358979323846;

// rad per count: 2π / 2^bits, or the telemetry's own 1 µrad for an ideal encoder.
double resolution(int encoder_bits) {
  if (encoder_bits <= 0) return proto::kAngleScale;
  return 2.0 * kPi / std::ldexp(1.0, std::min(encoder_bits, 31));
}
}  // namespace

RigCore::RigCore(RigPort& port, const RigConfig& config)
    : port_(port),
      cfg_(config),
      q_(resolution(config.encoder_bits)),
      omega_est_(q_, config.velocity_cutoff_Hz),
      omega_pm_est_(q_, config.velocity_cutoff_Hz),
      controller_(config.model) {
  set_rate(config.telemetry_rate_hz);
}

void RigCore::set_rate(unsigned hz) {
  rate_hz_ = std::clamp(hz, 1u, 20000u);
}

proto::RigInfo RigCore::info() const {
  proto::RigInfo r;
  r.version = version_;
  r.telemetry_rate_hz = static_cast<std::uint16_t>(rate_hz_);
  r.encoder_bits = static_cast<std::uint8_t>(std::clamp(cfg_.encoder_bits, 0, 31));
  r.torque_limit_cNm =
      static_cast<std::uint16_t>(std::clamp(cfg_.torque_limit_Nm * 1e2, 0.0, 65535.0));
  r.watchdog_ms = static_cast<std::uint16_t>(
      std::clamp<std::uint32_t>((cfg_.watchdog_us + 500u) / 1000u, 1u, 65535u));
  r.angle_limit_mrad =
      static_cast<std::uint16_t>(std::clamp(cfg_.angle_limit_rad * 1e3, 0.0, 65535.0));
  r.velocity_limit_cradps =
      static_cast<std::uint16_t>(std::clamp(cfg_.velocity_limit_rad_s * 1e2, 0.0, 65535.0));
  return r;
}

void RigCore::handle(const proto::Message& m) {
  switch (m.type) {
    case proto::MsgType::kHello:  // (again: a new Hello restarts the handshake)
      // A new session starts in host-loop mode: an on-rig loop left running is stopped.
      if (on_rig_) {
        zero_torque();
        on_rig_ = false;
        scheduled_ = false;
      }
      version_ = proto::negotiate_version(m.hello.version);
      set_rate(m.hello.telemetry_rate_hz);
      connected_ = true;
      port_.send(proto::make_message(info()));
      break;
    case proto::MsgType::kCommand:
      on_command(m.command);
      break;
    case proto::MsgType::kHeartbeat:
      // Host loop: keeps nothing alive but the link. On-rig: feeds the heartbeat watchdog.
      if (on_rig_) {
        last_command_us_ = port_.now_us();
        last_heartbeat_seq_ = m.heartbeat.seq;
      }
      break;
    case proto::MsgType::kMode:
      on_mode(m.mode);
      break;
    case proto::MsgType::kGains:
      on_gains(m.gains);
      break;
    case proto::MsgType::kReference:
      on_reference(m.reference);
      break;
    case proto::MsgType::kStiffness:
      on_stiffness(m.stiffness);
      break;
    default:
      break;  // rig → host messages are not ours
  }
}

void RigCore::on_command(const proto::Command& c) {
  ++commands_;
  last_command_us_ = port_.now_us();  // any valid command feeds the watchdog, even one refused
  last_cmd_seq_ = c.seq;
  if ((c.flags & proto::kCmdEnable) == 0) {
    // A disable clears latched faults: the host has seen them and made the rig safe.
    zero_torque();
    faults_ = 0;
    return;
  }
  if (faults_ != 0) return;  // latched until the host disables
  if (on_rig_) {
    // Arms the loop (the torque fields are not used); refused while no gains were accepted.
    if (!enabled_ && controller_.type() != ControllerType::kNone) {
      enabled_ = true;
      first_step_ = true;  // loop time 0 is the next control step, as t = 0 in the simulation
      controller_.reset();
    }
    return;
  }
  enabled_ = true;
  double T = c.torque_pm * proto::kTorqueScale;
  limited_ = false;
  if (cfg_.torque_limit_Nm > 0 && std::abs(T) > cfg_.torque_limit_Nm) {
    T = std::copysign(cfg_.torque_limit_Nm, T);
    limited_ = true;
  }
  T_pm_ = T;
  stiffness_active_ = (c.flags & proto::kCmdStiffnessValid) != 0;
  T_sm_ = stiffness_active_ ? c.torque_sm * proto::kTorqueScale : 0.0;
  port_.apply_torque(T_pm_, T_sm_);
}

void RigCore::zero_torque() {
  enabled_ = false;
  T_pm_ = 0.0;
  T_sm_ = 0.0;
  port_.apply_torque(0.0, 0.0);
}

void RigCore::trip(std::uint8_t bit, proto::FaultCode code, std::int16_t detail) {
  const bool was = enabled_;
  zero_torque();
  faults_ = static_cast<std::uint8_t>(faults_ | bit);
  if (bit == proto::kFaultWatchdog && was) ++watchdog_trips_;
  proto::Fault f;
  f.code = static_cast<std::uint8_t>(code);
  f.faults = faults_;
  f.rig_time_us = port_.now_us();
  f.detail = detail;
  if (connected_) port_.send(proto::make_message(f));
}

void RigCore::check_watchdog() {
  // On-rig the host's heartbeat is watched (a Heartbeat or a Command feeds it), else its commands.
  const std::uint32_t age_us = port_.now_us() - last_command_us_;  // unsigned: wraps harmlessly
  const std::uint32_t timeout_us = on_rig_ ? heartbeat_us_ : cfg_.watchdog_us;
  if (enabled_ && age_us >= std::max<std::uint32_t>(timeout_us, 1u)) {
    trip(proto::kFaultWatchdog, proto::FaultCode::kWatchdog,
         static_cast<std::int16_t>(on_rig_ ? last_heartbeat_seq_ : last_cmd_seq_));
  }
}

std::uint8_t RigCore::status() const {
  return static_cast<std::uint8_t>(
      (enabled_ ? proto::kStatusEnabled : 0) |
      ((faults_ & proto::kFaultWatchdog) != 0 ? proto::kStatusWatchdog : 0) |
      (limited_ && enabled_ ? proto::kStatusTorqueLimited : 0) |
      (stiffness_active_ && enabled_ ? proto::kStatusStiffnessActive : 0));
}

void RigCore::finish_period(bool report) {
  const std::uint32_t now = port_.now_us();
  const EncoderSample s = port_.read_encoders();
  if (!s.ok) trip(proto::kFaultEncoder, proto::FaultCode::kEncoder, 0);
  const double theta = q_ * static_cast<double>(s.theta_counts);
  const double theta_pm = q_ * static_cast<double>(s.theta_pm_counts);
  const double omega = s.has_velocity ? s.omega_rad_s : omega_est_.update(s.theta_counts, now);
  const double omega_pm =
      s.has_velocity ? s.omega_pm_rad_s : omega_pm_est_.update(s.theta_pm_counts, now);
  // Limits latch only what the drive was doing: a disabled rig beyond a limit is not a fault.
  if (cfg_.angle_limit_rad > 0 && std::abs(theta) > cfg_.angle_limit_rad && enabled_) {
    trip(proto::kFaultAngleLimit, proto::FaultCode::kAngleLimit,
         static_cast<std::int16_t>(std::clamp(theta * 1e3, -32768.0, 32767.0)));
  }
  if (cfg_.velocity_limit_rad_s > 0 && std::abs(omega) > cfg_.velocity_limit_rad_s && enabled_) {
    trip(proto::kFaultVelocityLimit, proto::FaultCode::kVelocityLimit,
         static_cast<std::int16_t>(std::clamp(omega * 1e2, -32768.0, 32767.0)));
  }
  if (!report || !(connected_ || cfg_.stream_before_hello)) return;
  proto::Telemetry tm;
  tm.seq = tlm_seq_++;
  tm.cmd_seq = last_cmd_seq_;
  tm.rig_time_us = now;
  tm.theta = proto::to_fixed32(theta, proto::kAngleScale);
  tm.omega = proto::to_fixed32(omega, proto::kVelocityScale);
  tm.theta_pm = proto::to_fixed32(theta_pm, proto::kAngleScale);
  tm.omega_pm = proto::to_fixed32(omega_pm, proto::kVelocityScale);
  tm.torque_pm = proto::to_fixed16(T_pm_, proto::kTorqueScale);
  tm.status = status();
  tm.faults = faults_;
  port_.send(proto::make_message(tm));
}

void RigCore::service() {
  check_watchdog();
  const std::uint32_t now = port_.now_us();
  const std::uint32_t period = on_rig_ ? control_period_us() : period_us();
  if (!scheduled_) {  // the first call starts the grid
    scheduled_ = true;
    deadline_us_ = now + period;
    return;
  }
  // Signed distance on the wrapping µs clock.
  const std::int32_t late = static_cast<std::int32_t>(now - deadline_us_);
  if (late < 0) {
    if (late < -static_cast<std::int32_t>(period)) deadline_us_ = now + period;  // clock went back
    return;
  }
  if (static_cast<std::uint32_t>(late) > period / 2) {
    const std::uint32_t missed = (static_cast<std::uint32_t>(late) - period / 2) / period + 1;
    missed_deadlines_ += missed;
    deadline_us_ += missed * period;
    if (on_rig_) drop_partial_samples();
    return;
  }
  if (on_rig_) {
    control_step();
  } else {
    finish_period(true);
  }
  deadline_us_ += period;
}

}  // namespace vsa::rig
