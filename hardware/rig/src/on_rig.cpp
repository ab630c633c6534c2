// The rig core's on-rig loop (protocol version 2): mode, uploads and their acknowledgements, the
// control period and the decimated Samples. The version-1 rules are in rig_core.cpp.
#include <algorithm>
#include <cmath>

#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/wire_control.hpp"

namespace vsa::rig {

// The Ack carries the control core's codes as they are.
static_assert(proto::kMaxGainErrorCode == static_cast<int>(control::GainError::kNoLaw));
static_assert(proto::kMaxGainFieldCode == static_cast<int>(control::GainField::kTorqueLimit));

void RigCore::ack(proto::MsgType what, std::uint16_t seq, proto::AckResult result,
                  std::uint32_t rig_time_us, std::uint8_t code, std::uint8_t field) {
  proto::Ack a;
  a.seq = seq;
  a.what = static_cast<std::uint8_t>(what);
  a.result = static_cast<std::uint8_t>(result);
  a.code = code;
  a.field = field;
  a.rig_time_us = rig_time_us;
  port_.send(proto::make_message(a));
}

// Uploads need a version-2 session in on-rig mode.
bool RigCore::v2_refused(proto::MsgType what, std::uint16_t seq) {
  if (version_ >= proto::kProtocolVersion2 && on_rig_) return false;
  ack(what, seq, proto::AckResult::kUnsupported, port_.now_us());
  return true;
}

void RigCore::on_mode(const proto::Mode& m) {
  const std::uint32_t now = port_.now_us();
  if (version_ < proto::kProtocolVersion2) {
    ack(proto::MsgType::kMode, m.seq, proto::AckResult::kUnsupported, now);
    return;
  }
  if (enabled_) {  // the drive is running one loop; the host disables before it switches
    ack(proto::MsgType::kMode, m.seq, proto::AckResult::kNotNow, now);
    return;
  }
  const bool on_rig = m.mode == static_cast<std::uint8_t>(proto::ControlMode::kOnRig);
  // The control grid is whole µs of the port's clock: the period must divide 1 s exactly.
  if (on_rig &&
      (m.control_rate_hz > cfg_.max_control_rate_hz || 1'000'000u % m.control_rate_hz != 0)) {
    ack(proto::MsgType::kMode, m.seq, proto::AckResult::kUnsupported, now);
    return;
  }
  on_rig_ = on_rig;
  control_rate_hz_ = m.control_rate_hz;
  decimation_ = m.decimation;
  heartbeat_us_ = static_cast<std::uint32_t>(m.heartbeat_ms) * 1000u;
  scheduled_ = false;  // the next service() starts the grid of this mode
  since_sample_ = 0;
  batch_fill_ = 0;
  last_command_us_ = now;
  ack(proto::MsgType::kMode, m.seq, proto::AckResult::kAccepted, now);
}

void RigCore::on_gains(const proto::Gains& g) {
  if (v2_refused(proto::MsgType::kGains, g.seq)) return;
  ControllerGains gains = gains_from_wire(g);
  // Validated on arrival, by the control core's rules (ranges, the LMI band of Eq. 18): refused
  // gains are answered at once and the gains in force stay.
  const control::GainStatus st = control::validate_gains(gains);
  if (!st.ok()) {
    ack(proto::MsgType::kGains, g.seq, proto::AckResult::kGainsRejected, port_.now_us(),
        static_cast<std::uint8_t>(st.error), static_cast<std::uint8_t>(st.field));
    return;
  }
  next_gains_ = gains;
  gains_seq_ = g.seq;
  pending_gains_ = true;
}

void RigCore::on_reference(const proto::Reference& r) {
  if (v2_refused(proto::MsgType::kReference, r.seq)) return;
  next_reference_ = reference_from_wire(r);
  reference_seq_ = r.seq;
  pending_reference_ = true;
}

void RigCore::on_stiffness(const proto::Stiffness& k) {
  if (v2_refused(proto::MsgType::kStiffness, k.seq)) return;
  next_stiffness_ = stiffness_from_wire(k);
  stiffness_seq_ = k.seq;
  pending_stiffness_ = true;
}

// At a control-period boundary: what arrived since the last one takes effect now, and the host
// is told this instant (it logs the switch in rig time).
void RigCore::apply_pending(std::uint32_t now) {
  if (pending_gains_) {
    pending_gains_ = false;
    const control::GainStatus st = controller_.set_gains(next_gains_);  // validated on arrival
    ack(proto::MsgType::kGains, gains_seq_,
        st.ok() ? proto::AckResult::kAccepted : proto::AckResult::kGainsRejected, now,
        static_cast<std::uint8_t>(st.error), static_cast<std::uint8_t>(st.field));
  }
  if (pending_reference_) {
    pending_reference_ = false;
    reference_ = next_reference_;
    ack(proto::MsgType::kReference, reference_seq_, proto::AckResult::kAccepted, now);
  }
  if (pending_stiffness_) {
    pending_stiffness_ = false;
    control::ControllerModel model = controller_.model();
    model.stiffness = next_stiffness_;
    controller_.set_model(model);
    ack(proto::MsgType::kStiffness, stiffness_seq_, proto::AckResult::kAccepted, now);
  }
}

// A missed control deadline breaks the frame's fixed sample spacing: the half-filled frame is
// dropped with its sequence number, so the host counts it as lost.
void RigCore::drop_partial_samples() {
  if (batch_fill_ != 0) ++tlm_seq_;
  batch_fill_ = 0;
  since_sample_ = 0;
}

void RigCore::control_step() {
  const std::uint32_t now = port_.now_us();
  ++control_steps_;
  apply_pending(now);
  const EncoderSample s = port_.read_encoders();
  if (!s.ok) trip(proto::kFaultEncoder, proto::FaultCode::kEncoder, 0);
  control::Measurement y;
  y.theta = q_ * static_cast<double>(s.theta_counts);
  y.theta_pm = q_ * static_cast<double>(s.theta_pm_counts);
  y.omega = s.has_velocity ? s.omega_rad_s : omega_est_.update(s.theta_counts, now);
  y.omega_pm = s.has_velocity ? s.omega_pm_rad_s : omega_pm_est_.update(s.theta_pm_counts, now);
  if (cfg_.angle_limit_rad > 0 && std::abs(y.theta) > cfg_.angle_limit_rad && enabled_) {
    trip(proto::kFaultAngleLimit, proto::FaultCode::kAngleLimit,
         static_cast<std::int16_t>(std::clamp(y.theta * 1e3, -32768.0, 32767.0)));
  }
  if (cfg_.velocity_limit_rad_s > 0 && std::abs(y.omega) > cfg_.velocity_limit_rad_s && enabled_) {
    trip(proto::kFaultVelocityLimit, proto::FaultCode::kVelocityLimit,
         static_cast<std::int16_t>(std::clamp(y.omega * 1e2, -32768.0, 32767.0)));
  }
  control::Command cmd;
  if (enabled_ && first_step_) {
    first_step_ = false;
    arm_us_ = now;
    // A frame that arms after its sample 0: that sample's loop time is before 0 (mod 2^32, so
    // the host reads sample 1's as this step's, and sample 0 as not armed).
    if (batch_fill_ != 0) batch_.loop_time_us = batch_.rig_time_us - arm_us_;
  }
  const std::uint32_t loop_us = enabled_ ? now - arm_us_ : 0;
  if (enabled_) {
    y.t = loop_us * proto::kTimeScale;
    cmd = controller_.update(y, reference_.sample(y.t), 1.0 / control_rate_hz_);
    double T = cmd.T_pm;
    limited_ = cfg_.torque_limit_Nm > 0 && std::abs(T) > cfg_.torque_limit_Nm;
    if (limited_) T = std::copysign(cfg_.torque_limit_Nm, T);
    T_pm_ = T;
    T_sm_ = cmd.T_sm;
    port_.apply_torque(T_pm_, T_sm_);
  }
  if (++since_sample_ < decimation_ || !connected_) return;
  since_sample_ = 0;
  proto::Sample& x = batch_.s[batch_fill_];
  x.theta = proto::to_fixed32(y.theta, proto::kAngleScale);
  x.twist = proto::to_fixed16(y.theta_pm - y.theta, proto::kAngleScale);
  x.omega = proto::to_fixed32(y.omega, proto::kVelocityScale);
  x.torque_pm = proto::to_fixed16(T_pm_, proto::kTorqueScale);
  x.e1 = proto::to_fixed32(cmd.terms.e1, proto::kErrorScale);
  x.s1 = proto::to_fixed32(cmd.terms.s1, proto::kSlidingScale);
  x.T_d_hat = proto::to_fixed16(cmd.terms.T_d_hat, proto::kFineTorqueScale);
  const std::uint8_t saturated =
      batch_fill_ == 0 ? proto::kStatusSaturated0 : proto::kStatusSaturated1;
  if (batch_fill_ == 0) {
    batch_.rig_time_us = now;
    batch_.loop_time_us = loop_us;
    batch_.status = 0;
  }
  batch_.status = static_cast<std::uint8_t>(batch_.status | status() |
                                            (enabled_ ? proto::kStatusLoopArmed : 0) |
                                            (cmd.saturated ? saturated : 0));
  if (++batch_fill_ < proto::kSamplesPerFrame) return;
  batch_fill_ = 0;
  batch_.seq = tlm_seq_++;
  batch_.faults = faults_;
  port_.send(proto::make_message(batch_));
}

}  // namespace vsa::rig
