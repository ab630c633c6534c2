// The rig core driven directly (issue 12): a fake port whose clock the test owns, bytes in and
// out through the real serial framing. No threads, no real time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vsa/control/velocity_estimator.hpp"
#include "vsa/hardware/on_rig.hpp"
#include "vsa/hardware/protocol.hpp"
#include "vsa/rig/rig_core.hpp"
#include "vsa/rig/serial_link.hpp"
#include "vsa/rig/wire_control.hpp"

namespace proto = vsa::proto;
using vsa::control::VelocityEstimator;
using vsa::rig::RigConfig;
using vsa::rig::RigCore;
using vsa::rig::SerialLink;

namespace {

constexpr double kPi = 3.14159265358979323846;

class FakePort final : public vsa::rig::SerialRigPort {
 public:
  vsa::rig::EncoderSample read_encoders() override {
    ++encoder_reads;
    return encoders;
  }
  void apply_torque(double T_pm_Nm, double T_sm_Nm) override {
    T_pm = T_pm_Nm;
    T_sm = T_sm_Nm;
  }
  std::uint32_t now_us() override { return now; }
  bool write_bytes(const std::uint8_t* data, std::size_t n) override {
    if (tx_full) return false;
    decoder.feed(data, n, [this](const proto::Message& m) { out.push_back(m); });
    return true;
  }
  std::size_t read_bytes(std::uint8_t* buf, std::size_t cap) override {
    std::size_t n = 0;
    while (n < cap && rx_pos < rx.size()) buf[n++] = rx[rx_pos++];
    return n;
  }

  std::uint32_t now = 0;
  vsa::rig::EncoderSample encoders{};
  int encoder_reads = 0;
  double T_pm = 0.0, T_sm = 0.0;
  bool tx_full = false;
  std::vector<proto::Message> out;  // what the host received, decoded
  std::vector<std::uint8_t> rx;     // what the host sent, framed
  std::size_t rx_pos = 0;
  proto::StreamDecoder<> decoder;
};

// A rig on the fake port, and the host's side of the link.
struct Rig {
  explicit Rig(RigConfig c = {}) : core(port, c), link(core, port) { link.poll(); }

  void host_sends(const proto::Message& m) {
    std::uint8_t frame[proto::kMaxWireFrame];
    const std::size_t n = proto::encode_frame(m, frame, sizeof frame);
    port.rx.insert(port.rx.end(), frame, frame + n);
  }
  void hello(std::uint16_t rate_hz = 1000) {
    proto::Hello h;
    h.telemetry_rate_hz = rate_hz;
    host_sends(proto::make_message(h));
    link.poll();
  }
  void command(double T_pm_Nm, bool enable = true, std::uint16_t seq = 7) {
    proto::Command c;
    c.seq = seq;
    c.flags = enable ? proto::kCmdEnable : 0;
    c.torque_pm = proto::to_fixed16(T_pm_Nm, proto::kTorqueScale);
    host_sends(proto::make_message(c));
    link.poll();
  }
  // Runs the main loop for `us` µs, polling every `step_us`.
  void run(std::uint32_t us, std::uint32_t step_us = 10) {
    for (std::uint32_t t = 0; t < us; t += step_us) {
      port.now += step_us;
      link.poll();
    }
  }
  std::vector<proto::Telemetry> telemetry() const {
    std::vector<proto::Telemetry> v;
    for (const auto& m : port.out)
      if (m.type == proto::MsgType::kTelemetry) v.push_back(m.telemetry);
    return v;
  }
  std::vector<proto::Fault> faults() const {
    std::vector<proto::Fault> v;
    for (const auto& m : port.out)
      if (m.type == proto::MsgType::kFault) v.push_back(m.fault);
    return v;
  }

  FakePort port;
  RigCore core;
  SerialLink link;
};

RigConfig limits_config() {
  RigConfig c;
  c.watchdog_us = 20000;
  c.torque_limit_Nm = 2.0;
  c.angle_limit_rad = 0.5;
  c.velocity_limit_rad_s = 3.0;
  return c;
}

// counts of an angle at the core's resolution
std::int64_t counts(const RigCore& core, double rad) {
  return std::llround(rad / core.rad_per_count());
}

}  // namespace

TEST(RigCore, SendsNothingBeforeAHelloThenRigInfoAndTelemetryAtTheNegotiatedRate) {
  RigConfig c = limits_config();
  c.encoder_bits = 17;
  Rig r(c);
  r.run(20000);
  EXPECT_TRUE(r.port.out.empty()) << "a rig streams only after a Hello";
  r.hello(2000);
  ASSERT_EQ(r.port.out.size(), 1u);
  ASSERT_EQ(r.port.out[0].type, proto::MsgType::kRigInfo);
  const proto::RigInfo& info = r.port.out[0].rig_info;
  EXPECT_EQ(info.telemetry_rate_hz, 2000);
  EXPECT_EQ(info.encoder_bits, 17);
  EXPECT_EQ(info.watchdog_ms, 20);
  EXPECT_EQ(info.torque_limit_cNm, 200);
  EXPECT_EQ(info.angle_limit_mrad, 500);
  EXPECT_EQ(info.velocity_limit_cradps, 300);
  r.run(100000);  // 100 ms at 2 kHz
  const auto tm = r.telemetry();
  ASSERT_EQ(tm.size(), 200u);
  for (std::size_t i = 1; i < tm.size(); ++i) {
    EXPECT_EQ(tm[i].rig_time_us - tm[i - 1].rig_time_us, 500u);
    EXPECT_EQ(static_cast<std::uint16_t>(tm[i].seq - tm[i - 1].seq), 1u);
  }
  EXPECT_EQ(r.core.missed_deadlines(), 0u);
}

TEST(RigCore, StreamsFromPowerUpWhenConfiguredTo) {
  RigConfig c;
  c.stream_before_hello = true;
  Rig r(c);
  r.run(10000);
  EXPECT_EQ(r.telemetry().size(), 10u);
  EXPECT_FALSE(r.core.connected());
}

TEST(RigCore, AppliesACommandAtOnceAndEchoesItsSequence) {
  Rig r(limits_config());
  r.hello();
  r.command(1.5, true, 42);
  EXPECT_TRUE(r.core.enabled());
  EXPECT_DOUBLE_EQ(r.port.T_pm, 1.5);
  r.run(1000);
  const auto tm = r.telemetry();
  ASSERT_FALSE(tm.empty());
  EXPECT_EQ(tm.back().cmd_seq, 42);
  EXPECT_EQ(tm.back().torque_pm, proto::to_fixed16(1.5, proto::kTorqueScale));
  EXPECT_EQ(tm.back().status, proto::kStatusEnabled);
}

TEST(RigCore, ClampsTheTorqueToTheDriveLimitAndSaysSo) {
  Rig r(limits_config());
  r.hello();
  r.command(-5.0);
  EXPECT_DOUBLE_EQ(r.port.T_pm, -2.0);
  r.run(1000);
  EXPECT_EQ(r.telemetry().back().status, proto::kStatusEnabled | proto::kStatusTorqueLimited);
  r.command(1.0);
  EXPECT_DOUBLE_EQ(r.port.T_pm, 1.0);
}

TEST(RigCore, WatchdogTripsExactlyWhenTheNewestCommandIsWatchdogOld) {
  Rig r(limits_config());
  r.hello();
  r.run(1234, 1);
  r.command(1.0);  // at 1234 µs
  r.run(20000 - 1, 1);
  EXPECT_TRUE(r.core.enabled()) << "still within 20 ms of the command";
  EXPECT_DOUBLE_EQ(r.port.T_pm, 1.0);
  r.run(1, 1);  // 20 ms after it
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.port.T_pm, 0.0);
  EXPECT_EQ(r.core.watchdog_trips(), 1u);
  const auto f = r.faults();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, static_cast<std::uint8_t>(proto::FaultCode::kWatchdog));
  EXPECT_EQ(f[0].rig_time_us, 1234u + 20000u);
  EXPECT_EQ(f[0].detail, 7);  // the last command's seq
  r.run(1000);
  EXPECT_EQ(r.telemetry().back().status, proto::kStatusWatchdog);
  EXPECT_EQ(r.telemetry().back().faults, proto::kFaultWatchdog);
}

TEST(RigCore, EachCommandReArmsTheWatchdogAndADisabledRigNeverTrips) {
  Rig r(limits_config());
  r.hello();
  for (int i = 0; i < 100; ++i) {  // a command every 19 ms for 1.9 s
    r.command(1.0);
    r.run(19000);
  }
  EXPECT_TRUE(r.core.enabled());
  EXPECT_EQ(r.core.watchdog_trips(), 0u);
  r.command(0.0, false);
  r.run(1'000'000);
  EXPECT_EQ(r.core.watchdog_trips(), 0u);
  EXPECT_TRUE(r.faults().empty());
}

TEST(RigCore, FaultsLatchUntilTheHostDisables) {
  Rig r(limits_config());
  r.hello();
  r.command(1.0);
  r.run(25000);  // watchdog trips
  ASSERT_EQ(r.core.faults(), proto::kFaultWatchdog);
  r.command(1.0);  // enable again: refused, the fault is latched
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.port.T_pm, 0.0);
  r.command(0.0, false);  // a disable clears it
  EXPECT_EQ(r.core.faults(), 0);
  r.command(1.0);
  EXPECT_TRUE(r.core.enabled());
  EXPECT_DOUBLE_EQ(r.port.T_pm, 1.0);
}

TEST(RigCore, DisableGivesZeroTorqueAtOnce) {
  Rig r(limits_config());
  r.hello();
  r.command(1.5);
  ASSERT_DOUBLE_EQ(r.port.T_pm, 1.5);
  r.command(1.5, false);
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.port.T_pm, 0.0);
  EXPECT_EQ(r.port.T_sm, 0.0);
  r.run(1000);
  EXPECT_EQ(r.telemetry().back().status, 0);
  EXPECT_EQ(r.telemetry().back().torque_pm, 0);
}

TEST(RigCore, AngleBeyondItsLimitLatchesTheAngleFaultOnlyWhileEnabled) {
  Rig r(limits_config());
  r.hello();
  r.port.encoders.theta_counts = counts(r.core, 0.6);
  r.run(5000);
  EXPECT_TRUE(r.faults().empty()) << "a disabled rig beyond a limit is not a fault";
  r.command(1.0);
  r.run(1000);
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.port.T_pm, 0.0);
  EXPECT_EQ(r.core.faults(), proto::kFaultAngleLimit);
  const auto f = r.faults();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, static_cast<std::uint8_t>(proto::FaultCode::kAngleLimit));
  EXPECT_EQ(f[0].detail, 600);  // mrad
  r.port.encoders.theta_counts = 0;
  r.command(1.0);
  EXPECT_FALSE(r.core.enabled()) << "latched, though the angle is back";
}

TEST(RigCore, EstimatedVelocityBeyondItsLimitLatchesTheVelocityFault) {
  Rig r(limits_config());
  r.hello();
  r.command(1.0);
  // θ ramps at 4 rad/s (above the 3 rad/s limit); the estimate gets there within a few τ.
  for (int k = 0; k < 20 && r.core.enabled(); ++k) {
    r.port.encoders.theta_counts = counts(r.core, 4.0 * (r.port.now + 1000) * 1e-6);
    r.run(1000);
    r.command(1.0);
  }
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.core.faults(), proto::kFaultVelocityLimit);
  ASSERT_EQ(r.faults().size(), 1u);
  EXPECT_GT(r.faults()[0].detail, 300);  // 0.01 rad/s
}

TEST(RigCore, AMeasuredVelocityIsReportedAndCheckedInsteadOfTheEstimate) {
  Rig r(limits_config());
  r.hello();
  r.port.encoders.has_velocity = true;
  r.port.encoders.omega_rad_s = 1.25;
  r.port.encoders.omega_pm_rad_s = -0.5;
  r.run(1000);
  EXPECT_EQ(r.telemetry().back().omega, proto::to_fixed32(1.25, proto::kVelocityScale));
  EXPECT_EQ(r.telemetry().back().omega_pm, proto::to_fixed32(-0.5, proto::kVelocityScale));
  r.command(1.0);
  r.port.encoders.omega_rad_s = 3.5;
  r.run(1000);
  EXPECT_EQ(r.core.faults(), proto::kFaultVelocityLimit);
}

TEST(RigCore, AnEncoderErrorIsAFaultEvenWhenDisabled) {
  Rig r(limits_config());
  r.hello();
  r.port.encoders.ok = false;
  r.run(1000);
  EXPECT_EQ(r.core.faults(), proto::kFaultEncoder);
  ASSERT_EQ(r.faults().size(), 1u);
  EXPECT_EQ(r.faults()[0].code, static_cast<std::uint8_t>(proto::FaultCode::kEncoder));
}

TEST(RigCore, ReportsAnglesAtTheEncoderResolution) {
  RigConfig c;
  c.encoder_bits = 10;
  Rig r(c);
  r.hello();
  r.port.encoders.theta_counts = 3;
  r.port.encoders.theta_pm_counts = -512;
  r.run(1000);
  EXPECT_EQ(r.telemetry().back().theta, proto::to_fixed32(3 * 2 * kPi / 1024, proto::kAngleScale));
  EXPECT_EQ(r.telemetry().back().theta_pm, proto::to_fixed32(-kPi, proto::kAngleScale));
}

TEST(RigCore, AClockThatJumpsForwardTripsTheWatchdogAndTheScheduleGoesOn) {
  Rig r(limits_config());
  r.hello();
  r.command(1.0);
  r.run(5000);
  const std::size_t before = r.telemetry().size();
  r.port.now += 1'000'000;  // one second in one step (a halted core, a debugger)
  r.link.poll();
  EXPECT_FALSE(r.core.enabled()) << "a command 1 s old holds no longer";
  EXPECT_EQ(r.core.watchdog_trips(), 1u);
  EXPECT_EQ(r.telemetry().size(), before) << "no burst of stale frames";
  EXPECT_GE(r.core.missed_deadlines(), 999u);
  r.run(10000);
  const auto tm = r.telemetry();
  EXPECT_GE(tm.size(), before + 10);
  EXPECT_LE(tm.size(), before + 11);
  // (The first frame after the jump goes out at the poll that found its deadline due.)
  for (std::size_t i = before + 1; i < tm.size(); ++i) {
    EXPECT_EQ((tm[i].rig_time_us - tm[0].rig_time_us) % 1000u, 0u) << "back on the 1 kHz grid";
  }
}

TEST(RigCore, AClockThatJumpsBackTripsTheWatchdogAndTelemetryDoesNotStop) {
  Rig r(limits_config());
  r.hello();
  r.run(500'000);
  r.command(1.0);
  r.run(5000);
  const std::size_t before = r.telemetry().size();
  r.port.now -= 400'000;
  r.link.poll();
  EXPECT_FALSE(r.core.enabled()) << "the command's age is unknown: zero torque";
  r.run(10000);
  EXPECT_GE(r.telemetry().size(), before + 9) << "the grid restarted at the new time";
}

TEST(RigCore, TheClockWrapsAt32BitsWithoutAGlitch) {
  Rig r(limits_config());
  r.port.now = 0xFFFFFFFFu - 50'000u;
  r.link.poll();
  r.hello();
  r.command(1.0);
  for (int i = 0; i < 10; ++i) {  // across the wrap, commanding every 10 ms
    r.run(10000);
    r.command(1.0);
  }
  EXPECT_TRUE(r.core.enabled());
  EXPECT_EQ(r.core.watchdog_trips(), 0u);
  const auto tm = r.telemetry();
  ASSERT_GE(tm.size(), 99u);
  for (std::size_t i = 1; i < tm.size(); ++i)
    EXPECT_EQ(tm[i].rig_time_us - tm[i - 1].rig_time_us, 1000u);
}

TEST(RigCore, AFullTransmitBufferDropsWholeFramesAndCountsThem) {
  Rig r;
  r.hello();
  r.port.tx_full = true;
  r.run(5000);
  EXPECT_EQ(r.port.frames_dropped(), 5u);
  r.port.tx_full = false;
  r.run(1000);
  ASSERT_EQ(r.telemetry().size(), 1u);
  EXPECT_EQ(r.telemetry()[0].seq, 5) << "the dropped frames' sequence numbers show the gap";
  EXPECT_EQ(r.link.rx_counters().ok, 1u);  // the Hello
}

TEST(VelocityEstimator, TracksASineWithTheDocumentedLag) {
  // 2 Hz, 1 rad sine sampled at 1 kHz by a 17-bit encoder; f_c = 100 Hz.
  const double q = 2 * kPi / std::ldexp(1.0, 17);
  VelocityEstimator est(q, 100.0);
  const double w = 2 * kPi * 2.0, tau = 1.0 / (2 * kPi * 100.0), dt = 1e-3;
  const double lag = dt / 2 + tau;  // s
  double max_err = 0.0, max_err_lagged = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * dt;
    const double v =
        est.update(std::llround(std::sin(w * t) / q), static_cast<std::uint32_t>(k * 1000));
    if (t < 0.1) continue;  // the start-up transient
    max_err = std::max(max_err, std::abs(v - w * std::cos(w * t)));
    max_err_lagged = std::max(max_err_lagged, std::abs(v - w * std::cos(w * (t - lag))));
  }
  // The lag is what the error is: compensating it leaves quantisation noise and the filter's
  // small amplitude loss (|H| = 0.9998 at 2 Hz).
  EXPECT_GT(max_err, 0.10);
  EXPECT_LT(max_err_lagged, 0.02);
}

TEST(VelocityEstimator, SettlesOnAQuantisedStepAndItsNoiseIsAsDocumented) {
  const double q = 2 * kPi / std::ldexp(1.0, 17);
  VelocityEstimator est(q, 100.0);
  // A step of the velocity 0 → 2 rad/s; θ quantised; the estimate reaches 63 % after ≈ τ.
  double theta = 0.0;
  int k63 = -1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> phase(0.0, q);
  const double offset = phase(rng);
  std::vector<double> settled;
  for (int k = 0; k < 3000; ++k) {
    if (k > 1000) theta += 2.0 * 1e-3;
    const double v =
        est.update(std::llround((theta + offset) / q), static_cast<std::uint32_t>(k * 1000));
    if (k > 1000 && k63 < 0 && v > 0.63 * 2.0) k63 = k - 1000;
    if (k > 1500) settled.push_back(v);
  }
  // τ = 1.59 ms plus the half sample of the difference: 63 % within 2–3 samples.
  EXPECT_GE(k63, 1);
  EXPECT_LE(k63, 3);
  double mean = 0.0, var = 0.0;
  for (double v : settled) mean += v;
  mean /= static_cast<double>(settled.size());
  for (double v : settled) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(settled.size()));
  EXPECT_NEAR(mean, 2.0, 1e-3) << "a ramp is tracked without steady-state error";
  // Quantisation: the white-noise bound √2·q/(√12·Δt)·√(α/(2−α)) is 9.6 mrad/s; the errors of
  // successive differences are correlated, so it is less (6.4 mrad/s in docs/porting.md).
  EXPECT_LT(sd, 0.02);
  EXPECT_GT(sd, 0.002);
}

// ---- The on-rig loop (protocol version 2) ----------------------------------------------------

namespace {

// A rig after a version-2 handshake, switched to the on-rig loop.
struct OnRig : Rig {
  explicit OnRig(RigConfig c = limits_config(), std::uint16_t rate_hz = 10000,
                 std::uint8_t decimation = 1, std::uint16_t heartbeat_ms = 50)
      : Rig(c) {
    proto::Hello h;
    h.version = proto::kProtocolVersion2;
    host_sends(proto::make_message(h));
    link.poll();
    proto::Mode m;
    m.seq = 1;
    m.mode = static_cast<std::uint8_t>(proto::ControlMode::kOnRig);
    m.control_rate_hz = rate_hz;
    m.decimation = decimation;
    m.heartbeat_ms = heartbeat_ms;
    host_sends(proto::make_message(m));
    link.poll();
  }
  void gains(const vsa::ControllerGains& g, std::uint16_t seq) {
    host_sends(proto::make_message(vsa::rig::gains_to_wire(g, seq)));
    link.poll();
  }
  void heartbeat(std::uint16_t seq) {
    proto::Heartbeat hb;
    hb.seq = seq;
    host_sends(proto::make_message(hb));
    link.poll();
  }
  std::vector<proto::Ack> acks() const {
    std::vector<proto::Ack> v;
    for (const auto& m : port.out)
      if (m.type == proto::MsgType::kAck) v.push_back(m.ack);
    return v;
  }
  std::vector<proto::Samples> samples() const {
    std::vector<proto::Samples> v;
    for (const auto& m : port.out)
      if (m.type == proto::MsgType::kSamples) v.push_back(m.samples);
    return v;
  }
};

vsa::ControllerGains paper_gains() {
  return {};  // the defaults are the paper's DOB-SMC gains (kp1 1500, kp2 50, η1 0.1, X 3.9)
}

}  // namespace

TEST(RigCoreOnRig, AVersionTwoHelloGetsVersionTwoAndAVersionOneHelloStaysInTheHostLoop) {
  OnRig r;
  ASSERT_GE(r.port.out.size(), 2u);
  EXPECT_EQ(r.port.out[0].rig_info.version, 2);
  EXPECT_EQ(r.acks().at(0).result, static_cast<std::uint8_t>(proto::AckResult::kAccepted));
  EXPECT_TRUE(r.core.on_rig());
  // A version-1 Hello restarts in the host loop, and version-2 requests are refused.
  r.hello();
  EXPECT_EQ(r.port.out.back().rig_info.version, 1);
  EXPECT_FALSE(r.core.on_rig());
  proto::Mode m;
  m.seq = 5;
  m.mode = static_cast<std::uint8_t>(proto::ControlMode::kOnRig);
  r.host_sends(proto::make_message(m));
  r.link.poll();
  EXPECT_EQ(r.acks().back().seq, 5);
  EXPECT_EQ(r.acks().back().result, static_cast<std::uint8_t>(proto::AckResult::kUnsupported));
  EXPECT_FALSE(r.core.on_rig());
}

TEST(RigCoreOnRig, ControlRatesTheGridCannotHoldAreRefused) {
  RigConfig c = limits_config();
  c.max_control_rate_hz = 10000;
  OnRig too_fast(c, 20000);
  EXPECT_EQ(too_fast.acks().back().result,
            static_cast<std::uint8_t>(proto::AckResult::kUnsupported));
  EXPECT_FALSE(too_fast.core.on_rig());
  OnRig not_whole_us(c, 3000);  // 333.3 µs
  EXPECT_EQ(not_whole_us.acks().back().result,
            static_cast<std::uint8_t>(proto::AckResult::kUnsupported));
  OnRig ok(c, 10000);
  EXPECT_TRUE(ok.core.on_rig());
  EXPECT_EQ(ok.core.control_period_us(), 100u);
}

TEST(RigCoreOnRig, GainsOutsideTheLmiBandAreRejectedWithTheReasonAndThePreviousGainsStay) {
  OnRig r;
  r.gains(paper_gains(), 10);
  r.run(200);  // two control periods: the upload takes effect at the first boundary
  ASSERT_EQ(r.acks().size(), 2u);
  EXPECT_EQ(r.acks()[1].seq, 10);
  EXPECT_EQ(r.acks()[1].result, static_cast<std::uint8_t>(proto::AckResult::kAccepted));
  EXPECT_DOUBLE_EQ(r.core.controller().gains().X, 3.9);
  // X = 3.96 is above the band's upper end (1 + √(1 − ξΩ))/ξ = 3.949 for ξ = 0.5, Ω = 0.1.
  vsa::ControllerGains bad = paper_gains();
  bad.X = 3.96;
  r.gains(bad, 11);
  const proto::Ack a = r.acks().back();
  EXPECT_EQ(a.seq, 11);
  EXPECT_EQ(a.result, static_cast<std::uint8_t>(proto::AckResult::kGainsRejected));
  EXPECT_EQ(a.code, static_cast<std::uint8_t>(vsa::control::GainError::kLmiInfeasible));
  EXPECT_EQ(a.field, static_cast<std::uint8_t>(vsa::control::GainField::kX));
  r.run(1000);
  EXPECT_DOUBLE_EQ(r.core.controller().gains().X, 3.9) << "the previous gains stay";
  EXPECT_EQ(r.acks().size(), 3u) << "a refused upload is answered once, and never applied";
  // A negative gain the host did not check: refused by the rig the same way.
  bad = paper_gains();
  bad.kp2 = -1.0;
  r.gains(bad, 12);
  EXPECT_EQ(r.acks().back().code, static_cast<std::uint8_t>(vsa::control::GainError::kNotPositive));
  EXPECT_EQ(r.acks().back().field, static_cast<std::uint8_t>(vsa::control::GainField::kKp2));
}

TEST(RigCoreOnRig, ArmingIsRefusedUntilGainsAreAcceptedAndTheLoopThenDrives) {
  OnRig r;
  r.run(1000);
  r.command(0.0);
  EXPECT_FALSE(r.core.enabled()) << "no law on the rig yet";
  r.gains(paper_gains(), 2);
  r.run(100);
  r.command(0.0);
  EXPECT_TRUE(r.core.enabled());
  // θ = 0 against the sine's θd = 0 at t = 0 and its θ̇d = 0: the controller commands a torque
  // as the reference rises; the drive clamp (2 N·m) is applied.
  r.heartbeat(1);
  r.run(5000);
  EXPECT_NE(r.port.T_pm, 0.0);
  EXPECT_LE(std::abs(r.port.T_pm), 2.0);
  EXPECT_GT(r.core.control_steps(), 50u);
}

// Loop time 0 (θd's t = 0) is the first control step after the arming Command, as t = 0 is the
// simulation's first control instant, whichever sample of a frame that step falls on: a frame
// that arms after its sample 0 gives that sample a loop time before 0, which the host reads as
// not armed (hw::unpack).
TEST(RigCoreOnRig, TheFirstControlStepAfterArmingIsLoopTimeZeroInWhicheverSampleOfAFrame) {
  for (std::uint32_t offset_us : {0u, 100u}) {
    OnRig r;
    r.gains(paper_gains(), 2);
    r.run(1000 + offset_us);
    r.command(0.0);
    r.heartbeat(1);
    r.run(2000);
    std::vector<vsa::hw::OnRigSample> armed;
    for (const auto& f : r.samples()) {
      vsa::hw::OnRigSample s[proto::kSamplesPerFrame];
      vsa::hw::unpack(f, 100, s);
      for (const auto& x : s)
        if (x.armed) armed.push_back(x);
    }
    ASSERT_GT(armed.size(), 10u);
    EXPECT_EQ(armed.front().t, 0.0) << "offset " << offset_us;
    for (std::size_t i = 1; i < armed.size(); ++i) {
      EXPECT_NEAR(armed[i].t - armed[i - 1].t, 100e-6, 1e-12) << "offset " << offset_us;
    }
  }
}

TEST(RigCoreOnRig, TheHeartbeatWatchdogTripsExactlyWhenTheNewestHeartbeatIsTimeoutOld) {
  OnRig r(limits_config(), 10000, 1, 50);
  r.gains(paper_gains(), 2);
  r.run(100);
  r.command(0.0);
  ASSERT_TRUE(r.core.enabled());
  r.run(777, 1);
  r.heartbeat(99);  // fed at this instant
  const std::uint32_t fed = r.port.now;
  r.run(50000 - 1, 1);
  EXPECT_TRUE(r.core.enabled()) << "still within 50 ms of the heartbeat";
  r.run(1, 1);
  EXPECT_FALSE(r.core.enabled());
  EXPECT_EQ(r.port.T_pm, 0.0);
  const auto f = r.faults();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].code, static_cast<std::uint8_t>(proto::FaultCode::kWatchdog));
  EXPECT_EQ(f[0].rig_time_us, fed + 50000u);
  EXPECT_EQ(f[0].detail, 99);  // the last heartbeat's seq
  // Latched: an enable is refused until the host disables.
  r.command(0.0);
  EXPECT_FALSE(r.core.enabled());
  r.run(10000);
  EXPECT_EQ(r.port.T_pm, 0.0) << "zero torque while the fault is latched";
  EXPECT_EQ(r.samples().back().faults, proto::kFaultWatchdog);
  r.command(0.0, false);
  r.command(0.0);
  EXPECT_TRUE(r.core.enabled());
}

TEST(RigCoreOnRig, AReferenceUploadSwitchesAtTheNextControlPeriodBoundary) {
  OnRig r;
  vsa::ControllerGains pd;
  pd.type = vsa::ControllerType::kPd;
  r.gains(pd, 2);
  proto::Reference zero;
  zero.seq = 3;
  zero.kind = proto::kRefConstant;
  r.host_sends(proto::make_message(zero));
  r.run(1000);
  r.command(0.0);
  r.heartbeat(1);
  r.run(1000);
  // θd = 0.1 rad arrives 37 µs into a control period: the samples before the next boundary still
  // see θd = 0, the one at that boundary sees it, and the Ack names that boundary.
  r.run(37, 1);
  proto::Reference step;
  step.seq = 4;
  step.kind = proto::kRefConstant;
  step.amplitude = 100000;
  r.host_sends(proto::make_message(step));
  r.link.poll();
  EXPECT_EQ(r.acks().back().seq, 3) << "no Ack before the boundary";
  r.run(1000, 1);
  const proto::Ack a = r.acks().back();
  ASSERT_EQ(a.seq, 4);
  EXPECT_EQ(a.result, static_cast<std::uint8_t>(proto::AckResult::kAccepted));
  const auto s = r.samples();
  bool seen = false;
  for (const proto::Samples& b : s) {
    for (std::size_t k = 0; k < proto::kSamplesPerFrame; ++k) {
      const std::uint32_t t = b.rig_time_us + static_cast<std::uint32_t>(k) * 100u;
      if (b.loop_time_us == 0) continue;  // before arming
      const bool after = static_cast<std::int32_t>(t - a.rig_time_us) >= 0;
      EXPECT_EQ(b.s[k].e1, after ? -100000000 : 0) << t;  // e1 = θ − θd in nrad, θ = 0
      seen = seen || t == a.rig_time_us;
    }
  }
  EXPECT_TRUE(seen) << "the switch instant is a control instant";
}

TEST(RigCoreOnRig, SamplesComeDecimatedCompleteAndInOrder) {
  OnRig r(limits_config(), 10000, 5);
  r.gains(paper_gains(), 2);
  r.run(100);
  r.command(0.0);
  for (int i = 0; i < 10; ++i) {  // 100 ms, a heartbeat every 10 ms
    r.heartbeat(static_cast<std::uint16_t>(i));
    r.run(10000);
  }
  const auto s = r.samples();
  ASSERT_GE(s.size(), 99u);  // 1000 control periods / 5 / 2 samples per frame
  EXPECT_LE(s.size(), 101u);
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_EQ(static_cast<std::uint16_t>(s[i].seq - s[i - 1].seq), 1u);
    EXPECT_EQ(s[i].rig_time_us - s[i - 1].rig_time_us, 2u * 5u * 100u);  // two samples of 500 µs
    if (s[i - 1].loop_time_us != 0) {
      EXPECT_EQ(s[i].loop_time_us - s[i - 1].loop_time_us, 1000u);
    }
  }
  EXPECT_NE(s.back().status & proto::kStatusLoopArmed, 0);
  EXPECT_EQ(r.telemetry().size(), 0u) << "on-rig mode sends Samples instead of Telemetry";
  EXPECT_EQ(r.core.missed_deadlines(), 0u);
}

TEST(RigCoreOnRig, AMissedControlDeadlineDropsTheHalfFilledFrameAndItsSequenceNumber) {
  OnRig r;
  r.run(1150, 1);  // eleven control periods: the sixth frame holds one sample
  const auto before = r.samples();
  r.port.now += 1000;  // the main loop stalled for ten periods
  r.link.poll();
  r.run(400, 1);
  const auto after = r.samples();
  ASSERT_GT(after.size(), before.size());
  EXPECT_EQ(static_cast<std::uint16_t>(after[before.size()].seq - before.back().seq), 2u);
  EXPECT_GT(r.core.missed_deadlines(), 0u);
  for (std::size_t i = before.size(); i < after.size(); ++i) {
    EXPECT_EQ(after[i].rig_time_us % 100u, before.back().rig_time_us % 100u) << "on the grid";
  }
}
