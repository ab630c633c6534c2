// The on-rig loop end to end (protocol version 2, issue 12): the virtual rig on a pty runs the
// paper's controller at 10 kHz of its own plant time; a minimal host here uploads the scenario,
// arms, sends heartbeats and collects the Samples. Times are the rig's; waits are on messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "link_peer.hpp"
#include "max_abs_e1.hpp"
#include "vsa/core/simulation.hpp"
#include "vsa/hardware/on_rig.hpp"
#include "vsa/hardware/transport.hpp"
#include "vsa/hardware/virtual_rig.hpp"
#include "vsa/rig/wire_control.hpp"

namespace proto = vsa::proto;
using namespace std::chrono_literals;

namespace {

vsa::Scenario fig7_at_10kHz_with_encoder_velocity() {
  const std::string file = std::string(VSA_RESOURCE_DIR) + "/studies/fig7_tracking_constant_k.json";
  return vsa::load_study(
             file, {"loop.sample_period=1e-4", "loop.velocity_source=encoder", "sim.duration=1.2"})
      .variants.at(0)
      .scenario;
}

std::size_t count(const std::vector<proto::Message>& v, proto::MsgType t) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [t](const proto::Message& m) { return m.type == t; }));
}

std::vector<vsa::hw::OnRigSample> samples_of(const std::vector<proto::Message>& v,
                                             std::uint32_t period_us) {
  std::vector<vsa::hw::OnRigSample> out;
  for (const auto& m : v) {
    if (m.type != proto::MsgType::kSamples) continue;
    vsa::hw::OnRigSample s[proto::kSamplesPerFrame];
    vsa::hw::unpack(m.samples, period_us, s);
    out.insert(out.end(), s, s + proto::kSamplesPerFrame);
  }
  return out;
}

// The newest sample, unpacking only the newest Samples frame: wait predicates run at every
// message received (2 500 frames a second) under the lock the reader needs, and unpacking every
// frame each time was quadratic and, under a sanitizer, slower than the rig (the test never
// ended). False if no frame came yet.
bool newest_sample(const std::vector<proto::Message>& v, std::uint32_t period_us,
                   vsa::hw::OnRigSample& out) {
  const auto last = std::find_if(v.rbegin(), v.rend(), [](const proto::Message& m) {
    return m.type == proto::MsgType::kSamples;
  });
  if (last == v.rend()) return false;
  vsa::hw::OnRigSample s[proto::kSamplesPerFrame];
  vsa::hw::unpack(last->samples, period_us, s);
  out = s[proto::kSamplesPerFrame - 1];
  return true;
}

// Hello v2, the scenario's uploads (all acknowledged as accepted), then the arming Command.
void connect_upload_arm(LinkPeer& host, const vsa::hw::OnRigUploads& u) {
  proto::Hello h;
  h.version = proto::kProtocolVersion2;
  host.send(proto::make_message(h));
  ASSERT_TRUE(host.wait([](const auto& v) { return count(v, proto::MsgType::kRigInfo) > 0; }));
  for (const auto& m : host.messages()) {
    if (m.type == proto::MsgType::kRigInfo) {
      ASSERT_EQ(m.rig_info.version, 2);
    }
  }
  host.send(proto::make_message(u.mode));
  host.send(proto::make_message(u.gains));
  host.send(proto::make_message(u.reference));
  host.send(proto::make_message(u.stiffness));
  ASSERT_TRUE(host.wait([](const auto& v) { return count(v, proto::MsgType::kAck) >= 4; }));
  for (const auto& m : host.messages()) {
    if (m.type == proto::MsgType::kAck) {
      EXPECT_EQ(m.ack.result, 0) << vsa::hw::ack_text(m.ack);
    }
  }
  proto::Command arm;
  arm.flags = proto::kCmdEnable;
  host.send(proto::make_message(arm));
}

// Heartbeats every 10 ms of wall time until the newest sample's loop time reaches t_end.
void run_until(LinkPeer& host, double t_end, std::uint32_t period_us, std::uint16_t& hb_seq) {
  for (int i = 0; i < 2000; ++i) {
    proto::Heartbeat hb;
    hb.seq = hb_seq++;
    host.send(proto::make_message(hb));
    const bool done = host.wait(
        [&](const auto& v) {
          vsa::hw::OnRigSample newest;
          return newest_sample(v, period_us, newest) && newest.t >= t_end;
        },
        10ms);
    if (done) return;
  }
  FAIL() << "the rig's loop time never reached " << t_end << " s";
}

using vsa::test::max_abs_e1;

}  // namespace

TEST(OnRig, TheFigure7LoopAt10kHzOnTheRigTracksAsTheSimulationAndItsSamplesHaveNoGap) {
  const vsa::Scenario sc = fig7_at_10kHz_with_encoder_velocity();
  vsa::hw::RigOptions o;
  o.velocity = vsa::hw::RigVelocity::kEstimated;  // θ̇ from counts, as loop.velocity_source
  o.velocity_cutoff_Hz = sc.loop.velocity_cutoff_Hz;
  o.torque_limit_Nm = 0.0;  // the simulation has no drive limit either
  vsa::hw::VirtualRigOnPty rig(sc, o);
  LinkPeer host(rig.port());
  vsa::hw::OnRigSettings settings;  // 10 kHz, decimation 2: 5 kHz of samples
  const auto u = vsa::hw::on_rig_uploads(sc, settings);
  connect_upload_arm(host, u);
  std::uint16_t hb = 0;
  const std::uint32_t period_us = 200;
  run_until(host, 1.0, period_us, hb);
  rig.stop();
  const auto v = host.messages();
  const auto s = samples_of(v, period_us);
  // No gap: every frame's seq follows the previous one and the samples are 200 µs apart.
  std::uint16_t last_seq = 0;
  bool first = true;
  for (const auto& m : v) {
    if (m.type != proto::MsgType::kSamples) continue;
    if (!first) {
      EXPECT_EQ(static_cast<std::uint16_t>(m.samples.seq - last_seq), 1u);
    }
    last_seq = m.samples.seq;
    first = false;
  }
  for (std::size_t i = 1; i < s.size(); ++i) {
    ASSERT_EQ(s[i].rig_time_us - s[i - 1].rig_time_us, period_us) << i;
  }
  double rig_max = 0.0;
  for (const auto& x : s)
    if (x.armed && x.t > 0.5 && x.t <= 1.0) rig_max = std::max(rig_max, std::abs(x.e1));
  const double sim_max = max_abs_e1(vsa::run(sc), 0.5, 1.0);
  ASSERT_GT(sim_max, 0.0);
  EXPECT_NEAR(rig_max, sim_max, 0.1 * sim_max) << "rig " << rig_max << " rad, sim " << sim_max;
  RecordProperty("rig_max_e1_rad", std::to_string(rig_max));
  RecordProperty("sim_max_e1_rad", std::to_string(sim_max));
}

TEST(OnRig, TheHostFallingSilentDisarmsTheRigWithinItsHeartbeatTimeoutAtZeroTorque) {
  const vsa::Scenario sc = fig7_at_10kHz_with_encoder_velocity();
  vsa::hw::RigOptions o;
  o.torque_limit_Nm = 0.0;
  vsa::hw::VirtualRigOnPty rig(sc, o);
  LinkPeer host(rig.port());
  vsa::hw::OnRigSettings settings;
  settings.heartbeat_ms = 50;
  const auto u = vsa::hw::on_rig_uploads(sc, settings);
  connect_upload_arm(host, u);
  std::uint16_t hb = 0;
  run_until(host, 0.2, 200, hb);
  // One last heartbeat, then silence: the rig hears it after the newest sample the host has.
  const auto before = samples_of(host.messages(), 200);
  const std::uint32_t last_heard_after = before.back().rig_time_us;
  ASSERT_TRUE(before.back().armed);
  proto::Heartbeat last;
  last.seq = hb++;
  host.send(proto::make_message(last));
  ASSERT_TRUE(host.wait([](const auto& v) { return count(v, proto::MsgType::kFault) > 0; }));
  const auto v = host.messages();
  const auto f = std::find_if(v.begin(), v.end(),
                              [](const auto& m) { return m.type == proto::MsgType::kFault; });
  EXPECT_EQ(f->fault.code, static_cast<std::uint8_t>(proto::FaultCode::kWatchdog));
  EXPECT_EQ(f->fault.detail, static_cast<std::int16_t>(hb - 1)) << "the last heartbeat's seq";
  // The rig heard the last heartbeat no earlier than that sample; it trips 50 ms after.
  EXPECT_GE(f->fault.rig_time_us - last_heard_after, 50000u);
  ASSERT_TRUE(host.wait([&](const auto& m) {
    vsa::hw::OnRigSample newest;
    return newest_sample(m, 200, newest) && newest.rig_time_us > f->fault.rig_time_us + 10000;
  }));
  for (const auto& x : samples_of(host.messages(), 200)) {
    // A frame's status bits cover both its samples: look from the frame after the trip on.
    if (x.rig_time_us <= f->fault.rig_time_us + 200) continue;
    EXPECT_FALSE(x.armed);
    EXPECT_EQ(x.T_pm, 0.0);
  }
  const auto st = rig.rig().status();
  EXPECT_EQ(st.T_pm, 0.0);
  EXPECT_FALSE(st.enabled);
  EXPECT_EQ(st.watchdog_trips, 1u);
  EXPECT_NEAR(st.last_trip_time, f->fault.rig_time_us * 1e-6, 1e-4) << "the status knows when";
}

TEST(OnRig, AGainUploadOutsideTheLmiBandIsRejectedAndTheHostCanSayWhy) {
  const vsa::Scenario sc = fig7_at_10kHz_with_encoder_velocity();
  vsa::hw::VirtualRigOnPty rig(sc, {});
  LinkPeer host(rig.port());
  connect_upload_arm(host, vsa::hw::on_rig_uploads(sc, {}));
  vsa::ControllerGains bad = sc.controller;
  bad.X = 3.96;  // above (1 + √(1 − ξΩ))/ξ = 3.949: the host's check is bypassed on purpose
  host.send(proto::make_message(vsa::rig::gains_to_wire(bad, 77)));
  ASSERT_TRUE(host.wait([](const auto& v) {
    return std::any_of(v.begin(), v.end(), [](const proto::Message& m) {
      return m.type == proto::MsgType::kAck && m.ack.seq == 77;
    });
  }));
  for (const auto& m : host.messages()) {
    if (m.type != proto::MsgType::kAck || m.ack.seq != 77) continue;
    EXPECT_EQ(vsa::hw::ack_text(m.ack),
              "rejected by the rig: controller.X outside the LMI band of Eq. 18");
  }
}
