#pragma once
// The host's side of the on-rig loop (protocol version 2): the uploads a scenario becomes, the
// text of a rig's answer, and the Samples in SI units. Pure code; the session that sends them
// is the caller's.
#include <cstdint>
#include <string>

#include "vsa/core/scenario.hpp"
#include "vsa/hardware/protocol.hpp"

namespace vsa::hw {

struct OnRigSettings {
  unsigned control_rate_hz = 10000;  // 1…20000, whole µs per period
  unsigned decimation = 2;           // one sample every N control periods (protocol.md budget)
  // The rig's heartbeat watchdog: a host silent this long leaves the rig at zero torque. 1 s
  // rides out a host stalled for half a second (a loaded desktop) without disturbing the loop on
  // the rig; a dead host is noticed by the rig within this time (protocol.md, the host's session).
  unsigned heartbeat_ms = 1000;
};

// What the host sends before it arms, in this order (the seq numbers 1…4).
struct OnRigUploads {
  proto::Mode mode{};
  proto::Gains gains{};
  proto::Reference reference{};
  proto::Stiffness stiffness{};
};

// Validates as the host does (the scenario's gains with vsa::validate_gains; settings in range)
// and throws std::invalid_argument naming what cannot travel: no control law, no reference, a
// stiffness that is neither constant nor a sine.
OnRigUploads on_rig_uploads(const Scenario& s, const OnRigSettings& settings);

// "accepted at rig time 1.234567 s", or why not: "rejected by the rig: controller.X outside
// the LMI band of Eq. 18".
std::string ack_text(const proto::Ack& a);

// One on-rig sample in SI units (docs/protocol.md, Samples).
struct OnRigSample {
  std::uint32_t rig_time_us = 0;
  double t = 0.0;                                        // s since the loop armed; 0 disarmed
  double theta = 0.0, theta_pm = 0.0, omega = 0.0;       // rad, rad, rad/s
  double T_pm = 0.0, e1 = 0.0, s1 = 0.0, T_d_hat = 0.0;  // N·m, rad, rad/s, N·m
  bool armed = false, saturated = false;
};
// The two samples of a frame; sample_period_us is decimation / control rate in µs.
void unpack(const proto::Samples& s, std::uint32_t sample_period_us,
            OnRigSample out[proto::kSamplesPerFrame]);

}  // namespace vsa::hw
