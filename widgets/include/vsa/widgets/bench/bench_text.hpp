#pragma once
// What Bench mode says about the link: the state, why the rig was disarmed (in words), the
// handshake and the link statistics, as the panel's labels show them.
#include <QString>

#include "vsa/hardware/bench.hpp"
#include "vsa/hardware/on_rig_session.hpp"

namespace vsa::widgets {

QString bench_state_text(hw::BenchState state);
// A sentence for the user, e.g. "no telemetry from the rig (host watchdog)"; empty for kNone.
QString bench_reason_text(hw::DisarmReason reason);
// True for the disarm reasons the user did not ask for (they raise the banner).
bool bench_reason_is_alarm(hw::DisarmReason reason);
// "protocol 1 · 1000 Hz · encoder 16 bit · rig watchdog 200 ms · torque limit 100 N·m".
QString bench_rig_text(const hw::BenchStatus& st);
// "1000 Hz · jitter p50/p99/max 12/80/300 µs · CRC errors 0 · dropped 0 · out of order 0".
QString bench_link_text(const hw::BenchStatus& st);
// The controller on the rig: "On-rig loop ARMED: the rig's controller drives the motor".
QString on_rig_state_text(hw::OnRigState state);
// "protocol 2 · loop 10000 Hz on the rig · heartbeat every 10 ms · torque limit 100 N·m".
QString on_rig_rig_text(const hw::OnRigStatus& st, const hw::OnRigSettings& settings);
// "frames 1234 · samples 2468 · gaps 0 · out of order 0\nheartbeats 40 · host stalls 0 · log/plot
// dropped 0\ngains in force: k_p1 1500 · k_p2 50 · η1 0.1 · X 3.9".
QString on_rig_link_text(const hw::OnRigStatus& st);

}  // namespace vsa::widgets
