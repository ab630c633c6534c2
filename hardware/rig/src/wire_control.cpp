#include "vsa/rig/wire_control.hpp"

namespace vsa::rig {

namespace {
std::int32_t milli(double v) {
  return proto::to_fixed32(v, proto::kGainMilli);
}
std::int32_t micro(double v) {
  return proto::to_fixed32(v, proto::kGainMicro);
}
}  // namespace

proto::Gains gains_to_wire(const ControllerGains& g, std::uint16_t seq) {
  proto::Gains w;
  w.seq = seq;
  switch (g.type) {
    case ControllerType::kPd:
      w.type = proto::kWirePd;
      break;
    case ControllerType::kSmc:
      w.type = proto::kWireSmc;
      break;
    case ControllerType::kNone:  // no law to upload: the host refuses before it encodes
    case ControllerType::kDobSmc:
      w.type = proto::kWireDobSmc;
      break;
  }
  w.switching = g.switching == SwitchingFunction::kSat    ? proto::kWireSat
                : g.switching == SwitchingFunction::kTanh ? proto::kWireTanh
                                                          : proto::kWireSign;
  w.kp1 = milli(g.kp1);
  w.kp2 = micro(g.kp2);
  w.eta1 = micro(g.eta1);
  w.X = micro(g.X);
  w.xi = micro(g.xi);
  w.Omega = micro(g.Omega);
  w.boundary_layer = micro(g.boundary_layer);
  w.Kp = milli(g.Kp);
  w.Kd = micro(g.Kd);
  w.torque_limit = milli(g.torque_limit_Nm);
  return w;
}

ControllerGains gains_from_wire(const proto::Gains& w) {
  ControllerGains g;
  g.type = w.type == proto::kWirePd    ? ControllerType::kPd
           : w.type == proto::kWireSmc ? ControllerType::kSmc
                                       : ControllerType::kDobSmc;
  g.switching = w.switching == proto::kWireSat    ? SwitchingFunction::kSat
                : w.switching == proto::kWireTanh ? SwitchingFunction::kTanh
                                                  : SwitchingFunction::kSign;
  g.kp1 = w.kp1 * proto::kGainMilli;
  g.kp2 = w.kp2 * proto::kGainMicro;
  g.eta1 = w.eta1 * proto::kGainMicro;
  g.X = w.X * proto::kGainMicro;
  g.xi = w.xi * proto::kGainMicro;
  g.Omega = w.Omega * proto::kGainMicro;
  g.boundary_layer = w.boundary_layer * proto::kGainMicro;
  g.Kp = w.Kp * proto::kGainMilli;
  g.Kd = w.Kd * proto::kGainMicro;
  g.torque_limit_Nm = w.torque_limit * proto::kGainMilli;
  return g;
}

bool reference_to_wire(const control::Reference& r, std::uint16_t seq, proto::Reference& out) {
  using T = control::Reference::Type;
  if (r.type == T::kNone) return false;
  out = {};
  out.seq = seq;
  out.kind = r.type == T::kConstant ? proto::kRefConstant
             : r.type == T::kStep   ? proto::kRefStep
                                    : proto::kRefSine;
  out.amplitude = proto::to_fixed32(r.amplitude, proto::kAngleScale);
  out.offset = proto::to_fixed32(r.offset, proto::kAngleScale);
  out.frequency = proto::to_fixed32(r.frequency_hz, proto::kFrequencyScale);
  out.phase = proto::to_fixed32(r.phase_rad, proto::kAngleScale);
  const double t0_us = r.t0 / proto::kTimeScale;
  out.t0_us = t0_us <= 0.0            ? 0u
              : t0_us >= 4294967295.0 ? 4294967295u
                                      : static_cast<std::uint32_t>(t0_us + 0.5);
  return true;
}

control::Reference reference_from_wire(const proto::Reference& w) {
  using T = control::Reference::Type;
  control::Reference r;
  r.type = w.kind == proto::kRefConstant ? T::kConstant
           : w.kind == proto::kRefStep   ? T::kStep
                                         : T::kSine;
  r.amplitude = w.amplitude * proto::kAngleScale;
  r.offset = w.offset * proto::kAngleScale;
  r.frequency_hz = w.frequency * proto::kFrequencyScale;
  r.phase_rad = w.phase * proto::kAngleScale;
  r.t0 = w.t0_us * proto::kTimeScale;
  return r;
}

bool stiffness_to_wire(const control::StiffnessParams& p, std::uint16_t seq,
                       proto::Stiffness& out) {
  const bool sine = p.mode == control::StiffnessMode::kSine;
  if (!sine && p.mode != control::StiffnessMode::kConstant) return false;
  out = {};
  out.seq = seq;
  out.mode = sine ? proto::kStiffSine : proto::kStiffConstant;
  out.K0 = proto::to_fixed32(p.K0, proto::kStiffnessScale);
  if (sine) {
    out.amplitude = proto::to_fixed32(p.amplitude, proto::kStiffnessScale);
    out.frequency = proto::to_fixed32(p.frequency_hz, proto::kFrequencyScale);
    out.phase = proto::to_fixed32(p.phase_rad, proto::kAngleScale);
  }
  return true;
}

control::StiffnessProfile stiffness_from_wire(const proto::Stiffness& w) {
  const double K0 = w.K0 * proto::kStiffnessScale;
  if (w.mode != proto::kStiffSine) return control::StiffnessProfile::constant(K0);
  return control::StiffnessProfile::sine(K0, w.amplitude * proto::kStiffnessScale,
                                         w.frequency * proto::kFrequencyScale,
                                         w.phase * proto::kAngleScale);
}

}  // namespace vsa::rig
