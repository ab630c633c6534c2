#include "vsa/widgets/bench/bench_text.hpp"

#include <QCoreApplication>

namespace vsa::widgets {

namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("vsa::widgets::BenchPanel", text);
}
}  // namespace

QString bench_state_text(hw::BenchState state) {
  switch (state) {
    case hw::BenchState::kStopped:
      return tr("Not connected");
    case hw::BenchState::kConnecting:
      return tr("Connecting (handshake)…");
    case hw::BenchState::kDisarmed:
      return tr("Connected, disarmed (zero torque)");
    case hw::BenchState::kArmed:
      return tr("ARMED: the controller drives the rig");
    case hw::BenchState::kEStopped:
      return tr("E-STOPPED: zero torque, latched");
    case hw::BenchState::kError:
      return tr("Link failed: disarmed");
  }
  return {};
}

QString bench_reason_text(hw::DisarmReason reason) {
  switch (reason) {
    case hw::DisarmReason::kNone:
      return {};
    case hw::DisarmReason::kUser:
      return tr("disarmed by the user");
    case hw::DisarmReason::kWatchdog:
      return tr("no valid telemetry from the rig in time (host watchdog)");
    case hw::DisarmReason::kEStop:
      return tr("emergency stop");
    case hw::DisarmReason::kAngleLimit:
      return tr("load angle |θ| beyond the angle limit");
    case hw::DisarmReason::kVelocityLimit:
      return tr("load velocity |dθ/dt| beyond the velocity limit");
    case hw::DisarmReason::kRigFault:
      return tr("the rig reported a fault or dropped its enable");
    case hw::DisarmReason::kController:
      return tr("the controller failed (non-finite command or exception)");
    case hw::DisarmReason::kLinkError:
      return tr("the link failed (port closed or unplugged)");
    case hw::DisarmReason::kStopped:
      return tr("disconnected");
    case hw::DisarmReason::kTelemetry:
      return tr("the rig sent values no drive within the host's limits can produce");
    case hw::DisarmReason::kRigClock:
      return tr("the rig's clock did not advance, jumped or ran ahead of the host's");
    case hw::DisarmReason::kStale:
      return tr("telemetry arrived too late (a backlog: the host fell behind)");
    case hw::DisarmReason::kSharedLink:
      return tr("another host is commanding this rig (one host per rig)");
    case hw::DisarmReason::kSaturation:
      return tr("the command sat at the torque limit (gains unstable at the bench rate?)");
  }
  return {};
}

bool bench_reason_is_alarm(hw::DisarmReason reason) {
  switch (reason) {
    case hw::DisarmReason::kNone:
    case hw::DisarmReason::kUser:
    case hw::DisarmReason::kStopped:
      return false;
    default:
      return true;
  }
}

QString bench_rig_text(const hw::BenchStatus& st) {
  if (!st.handshake) return tr("no handshake yet");
  const proto::RigInfo& r = st.rig;
  QString s = tr("protocol %1 · %2 Hz · encoder %3 · rig watchdog %4 ms")
                  .arg(r.version)
                  .arg(r.telemetry_rate_hz)
                  .arg(r.encoder_bits == 0 ? tr("ideal") : tr("%1 bit").arg(r.encoder_bits))
                  .arg(r.watchdog_ms);
  if (r.torque_limit_cNm != 0) s += tr(" · drive limit %1 N·m").arg(r.torque_limit_cNm / 100.0);
  return s;
}

QString bench_link_text(const hw::BenchStatus& st) {
  const hw::LinkStats& l = st.link;
  return tr("loop %1 Hz · jitter p50/p99/max %2/%3/%4 µs · CRC errors %5 · dropped %6 · "
            "out of order %7 · missed cycles %8")
             .arg(l.loop_rate_hz, 0, 'f', 0)
             .arg(l.jitter.p50, 0, 'f', 0)
             .arg(l.jitter.p99, 0, 'f', 0)
             .arg(l.jitter.max, 0, 'f', 0)
             .arg(l.crc_errors)
             .arg(l.dropped)
             .arg(l.out_of_order)
             .arg(l.missed_cycles) +
         tr(" · refused %1").arg(l.refused);
}

QString on_rig_state_text(hw::OnRigState state) {
  switch (state) {
    case hw::OnRigState::kStopped:
      return tr("Not connected");
    case hw::OnRigState::kConnecting:
      return tr("Connecting (handshake, protocol 2)…");
    case hw::OnRigState::kUploading:
      return tr("Uploading the controller to the rig…");
    case hw::OnRigState::kReady:
      return tr("On-rig loop ready, disarmed (zero torque)");
    case hw::OnRigState::kArmed:
      return tr("ARMED: the rig's own controller drives the motor");
    case hw::OnRigState::kFailed:
      return tr("On-rig loop failed: disarmed");
  }
  return {};
}

QString on_rig_rig_text(const hw::OnRigStatus& st, const hw::OnRigSettings& settings) {
  return tr("protocol %1 · loop %2 Hz on the rig · heartbeat every %3 ms · torque limit %4 N·m")
      .arg(st.rig.version)
      .arg(settings.control_rate_hz)
      .arg(st.heartbeat_period_s * 1e3, 0, 'f', 0)
      .arg(st.limits.torque_Nm, 0, 'g', 4);
}

QString on_rig_link_text(const hw::OnRigStatus& st) {
  const hw::OnRigStats& s = st.stats;
  const ControllerGains& g = st.gains;
  return tr("frames %1 · samples %2 · gaps %3 · out of order %4\nheartbeats %5 · host stalls %6 · "
            "log/plot dropped %7\ngains in force: k_p1 %8 · k_p2 %9 · η1 %10 · X %11")
      .arg(s.frames)
      .arg(s.samples)
      .arg(s.gaps)
      .arg(s.out_of_order)
      .arg(s.heartbeats)
      .arg(s.host_stalls)
      .arg(s.sink_dropped)
      .arg(g.kp1, 0, 'g', 6)
      .arg(g.kp2, 0, 'g', 6)
      .arg(g.eta1, 0, 'g', 6)
      .arg(g.X, 0, 'g', 6);
}

}  // namespace vsa::widgets
