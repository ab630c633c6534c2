#include "vsa/hardware/on_rig.hpp"

#include <sstream>
#include <stdexcept>

#include "vsa/core/controller.hpp"
#include "vsa/rig/wire_control.hpp"

namespace vsa::hw {

OnRigUploads on_rig_uploads(const Scenario& s, const OnRigSettings& settings) {
  if (s.controller.type == ControllerType::kNone) {
    throw std::invalid_argument("controller.type = none: the on-rig loop needs a control law");
  }
  validate_gains(s.controller);  // the host's own check first, with its message
  if (settings.control_rate_hz == 0 || settings.control_rate_hz > 20000 ||
      1'000'000u % settings.control_rate_hz != 0) {
    throw std::invalid_argument("control rate " + std::to_string(settings.control_rate_hz) +
                                " Hz: must be 1…20000 Hz with a whole number of µs per period");
  }
  if (settings.decimation == 0 || settings.decimation > 255) {
    throw std::invalid_argument("decimation must be 1…255");
  }
  if (settings.heartbeat_ms == 0 || settings.heartbeat_ms > 65535) {
    throw std::invalid_argument("heartbeat timeout must be 1…65535 ms");
  }
  OnRigUploads u;
  u.mode.seq = 1;
  u.mode.mode = static_cast<std::uint8_t>(proto::ControlMode::kOnRig);
  u.mode.control_rate_hz = static_cast<std::uint16_t>(settings.control_rate_hz);
  u.mode.decimation = static_cast<std::uint8_t>(settings.decimation);
  u.mode.heartbeat_ms = static_cast<std::uint16_t>(settings.heartbeat_ms);
  u.gains = rig::gains_to_wire(s.controller, 2);
  if (!rig::reference_to_wire(s.reference, 3, u.reference)) {
    throw std::invalid_argument("reference.type = none: the on-rig loop needs a reference");
  }
  const StiffnessSettings k = s.stiffness.settings();
  control::StiffnessParams p;
  p.mode = k.mode;
  p.K0 = k.K0;
  p.amplitude = k.amplitude;
  p.frequency_hz = k.frequency_hz;
  p.phase_rad = k.phase_rad;
  if (!rig::stiffness_to_wire(p, 4, u.stiffness)) {
    throw std::invalid_argument(
        "stiffness.mode: only a constant or sine stiffness travels to the rig (protocol v2)");
  }
  return u;
}

std::string ack_text(const proto::Ack& a) {
  std::ostringstream out;
  switch (static_cast<proto::AckResult>(a.result)) {
    case proto::AckResult::kAccepted:
      out << "accepted at rig time " << a.rig_time_us * proto::kTimeScale << " s";
      break;
    case proto::AckResult::kGainsRejected: {
      using control::GainError;
      const auto field = static_cast<control::GainField>(a.field);
      out << "rejected by the rig: controller." << control::gain_name(field);
      switch (static_cast<GainError>(a.code)) {
        case GainError::kNotPositive:
          out << " must be a finite number > 0";
          break;
        case GainError::kNegative:
          out << " must be a finite number >= 0";
          break;
        case GainError::kLmiNoSolution:
          out << ": the LMI of Eq. 18 has no solution (needs xi*Omega <= 1)";
          break;
        case GainError::kLmiInfeasible:
          out << " outside the LMI band of Eq. 18";
          break;
        case GainError::kNoLaw:
          out << ": no control law";
          break;
        case GainError::kOk:
          break;
      }
      break;
    }
    case proto::AckResult::kNotNow:
      out << "refused by the rig: not while the drive is enabled";
      break;
    case proto::AckResult::kUnsupported:
      out << "refused by the rig: unsupported (a control rate it cannot run, or not in on-rig "
             "mode)";
      break;
  }
  return out.str();
}

void unpack(const proto::Samples& s, std::uint32_t sample_period_us,
            OnRigSample out[proto::kSamplesPerFrame]) {
  const bool armed = (s.status & proto::kStatusLoopArmed) != 0;
  for (std::size_t k = 0; k < proto::kSamplesPerFrame; ++k) {
    const proto::Sample& x = s.s[k];
    OnRigSample& o = out[k];
    const std::uint32_t dt_us = static_cast<std::uint32_t>(k) * sample_period_us;
    o.rig_time_us = s.rig_time_us + dt_us;
    // Loop time is rig time since the loop's first step, mod 2^32: in the frame that arms, a
    // sample before that step has a "negative" one and was not armed.
    const std::uint32_t loop_us = s.loop_time_us + dt_us;
    o.armed = armed && loop_us < 0x80000000u;
    o.t = o.armed ? loop_us * proto::kTimeScale : 0.0;
    o.theta = x.theta * proto::kAngleScale;
    o.theta_pm = o.theta + x.twist * proto::kAngleScale;
    o.omega = x.omega * proto::kVelocityScale;
    o.T_pm = x.torque_pm * proto::kTorqueScale;
    o.e1 = x.e1 * proto::kErrorScale;
    o.s1 = x.s1 * proto::kSlidingScale;
    o.T_d_hat = x.T_d_hat * proto::kFineTorqueScale;
    o.saturated = (s.status & (k == 0 ? proto::kStatusSaturated0 : proto::kStatusSaturated1)) != 0;
  }
}

}  // namespace vsa::hw
