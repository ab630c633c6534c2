// Version 2 of the rig protocol (on-rig control): the new messages' round trips over serial and
// CAN, the version byte of each type, negotiation, and every rejection of a v2 body counted.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "frames.hpp"
#include "vsa/hardware/crc.hpp"
#include "vsa/hardware/protocol.hpp"

namespace proto = vsa::proto;
using proto::Message;
using proto::MsgType;

namespace {

std::vector<Message> every_v2_message() {
  std::vector<Message> v;
  proto::Mode mo;
  mo.seq = 3;
  mo.mode = static_cast<std::uint8_t>(proto::ControlMode::kOnRig);
  mo.decimation = 2;
  mo.control_rate_hz = 20000;
  mo.heartbeat_ms = 65535;
  v.push_back(proto::make_message(mo));
  proto::Gains g;
  g.seq = 0xFFFF;
  g.type = proto::kWireSmc;
  g.switching = proto::kWireTanh;
  g.kp1 = 1500000;
  g.kp2 = 50000000;
  g.eta1 = -100000;  // the codec passes it on: the rig's validation refuses it with a reason
  g.X = 3900000;
  g.xi = 500000;
  g.Omega = 100000;
  g.boundary_layer = 0;
  g.Kp = 400000;
  g.Kd = 2147483647;
  g.torque_limit = -2147483647 - 1;
  v.push_back(proto::make_message(g));
  proto::Reference r;
  r.seq = 9;
  r.kind = proto::kRefStep;
  r.amplitude = -383972;
  r.offset = 383972;
  r.frequency = 1000000;
  r.phase = -1570796;
  r.t0_us = 0xFFFFFFFFu;
  v.push_back(proto::make_message(r));
  proto::Stiffness k;
  k.seq = 10;
  k.mode = proto::kStiffSine;
  k.K0 = 100000;
  k.amplitude = 100000;  // a trough at exactly zero is allowed
  k.frequency = 500000;
  k.phase = -1;
  v.push_back(proto::make_message(k));
  proto::Ack a;
  a.seq = 0xFFFF;
  a.what = static_cast<std::uint8_t>(MsgType::kGains);
  a.result = static_cast<std::uint8_t>(proto::AckResult::kGainsRejected);
  a.code = proto::kMaxGainErrorCode;
  a.field = proto::kMaxGainFieldCode;
  a.rig_time_us = 0x80000000u;
  v.push_back(proto::make_message(a));
  proto::Samples s;
  s.seq = 65535;
  s.status = proto::kSamplesStatusMask;
  s.faults = proto::kFaultMask;
  s.rig_time_us = 123;
  s.loop_time_us = 0;  // zero bytes exercise COBS
  s.s[0] = {-2000000000, -32768, 1, -1, -3, 2147483647, 32767};
  s.s[1] = {5, 32767, -2147483647 - 1, 32767, -2147483647 - 1, 0, -32768};
  v.push_back(proto::make_message(s));
  return v;
}

using vsa::test::Collector;
using vsa::test::frame;
using vsa::test::same;

// The body of m with one byte changed, framed with a valid CRC (to reach the value checks).
std::vector<std::uint8_t> frame_with(const Message& m, std::size_t offset, std::uint8_t value) {
  std::vector<std::uint8_t> raw(2 + proto::kMaxBodySize);
  raw[0] = proto::frame_version(static_cast<std::uint8_t>(m.type));
  raw[1] = static_cast<std::uint8_t>(m.type);
  raw.resize(2 + proto::encode_body(m, raw.data() + 2));
  raw[2 + offset] = value;
  const std::uint16_t crc = vsa::hw::BoostCrc16::compute(raw.data(), raw.size());
  raw.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  raw.push_back(static_cast<std::uint8_t>(crc >> 8));
  std::vector<std::uint8_t> out(raw.size() + 2);
  out.resize(proto::cobs_encode(raw.data(), raw.size(), out.data(), out.size()));
  out.push_back(0);
  return out;
}

}  // namespace

TEST(ProtocolV2, EveryV2MessageRoundTripsThroughTheStreamDecoder) {
  Collector c;
  for (const Message& m : every_v2_message()) c.feed(frame(m));
  const auto want = every_v2_message();
  ASSERT_EQ(c.got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(same(c.got[i], want[i])) << i;
  EXPECT_EQ(c.dec.counters().rejected(), 0u);
  EXPECT_EQ(c.got[5].samples.s[1].e1, -2147483647 - 1);
}

TEST(ProtocolV2, EveryV2MessageRoundTripsThroughCanFramesWithinEightSegments) {
  proto::CanReassembler re;
  std::vector<Message> got;
  std::uint8_t tag = 0;
  for (const Message& m : every_v2_message()) {
    proto::CanFrame frames[proto::kMaxCanSegments];
    const std::size_t n = proto::can_encode(m, tag++, frames);
    EXPECT_LE(n, 8u);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_LT(frames[i].id, 0x100 + 8 * (proto::kMaxMsgType + 1));
      re.feed(frames[i], [&](const Message& x) { got.push_back(x); });
    }
  }
  const auto want = every_v2_message();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(same(got[i], want[i])) << i;
  EXPECT_EQ(re.counters().rejected(), 0u);
  // The largest body, two samples, fills the eight segments exactly.
  proto::CanFrame frames[proto::kMaxCanSegments];
  EXPECT_EQ(proto::can_encode(want[5], 0, frames), 8u);
  EXPECT_EQ(frames[7].dlc, 8);
}

TEST(ProtocolV2, EachTypeTravelsInItsOwnVersionsFrameAndOnlyThere) {
  for (std::uint8_t t = 1; t <= proto::kMaxMsgTypeV1; ++t) EXPECT_EQ(proto::frame_version(t), 1);
  for (std::uint8_t t = 7; t <= proto::kMaxMsgType; ++t) EXPECT_EQ(proto::frame_version(t), 2);
  EXPECT_EQ(proto::frame_version(0), 0);
  EXPECT_EQ(proto::frame_version(13), 0);
  // A v1 message in a v2 frame and a v2 message in a v1 frame: both are version errors.
  Collector c;
  std::uint8_t buf[proto::kMaxWireFrame];
  const Message hb = proto::make_message(proto::Heartbeat{});
  c.feed({buf, buf + proto::encode_frame<vsa::hw::BoostCrc16>(hb, buf, sizeof buf, 2)});
  const Message ack = every_v2_message()[4];
  c.feed({buf, buf + proto::encode_frame<vsa::hw::BoostCrc16>(ack, buf, sizeof buf, 1)});
  c.feed({buf, buf + proto::encode_frame<vsa::hw::BoostCrc16>(ack, buf, sizeof buf, 3)});
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().version, 3u);
  // The default version byte is the type's: the same messages decode.
  c.feed(frame(hb));
  c.feed(frame(ack));
  EXPECT_EQ(c.got.size(), 2u);
}

TEST(ProtocolV2, HelloAndRigInfoCarryVersionOneOrTwoAndTheRigAnswersTheNewestBothSpeak) {
  Collector c;
  for (std::uint8_t v : {1, 2, 3, 0}) {
    proto::Hello h;
    h.version = v;
    c.feed(frame(proto::make_message(h)));
    proto::RigInfo r;
    r.version = v;
    r.watchdog_ms = 20;
    c.feed(frame(proto::make_message(r)));
  }
  ASSERT_EQ(c.got.size(), 4u);
  EXPECT_EQ(c.got[2].hello.version, 2);
  EXPECT_EQ(c.got[3].rig_info.version, 2);
  EXPECT_EQ(c.dec.counters().version, 4u);    // versions 3 and 0, Hello and RigInfo
  EXPECT_EQ(proto::negotiate_version(1), 1);  // a v1 host gets v1: host-loop mode as before
  EXPECT_EQ(proto::negotiate_version(2), 2);
  EXPECT_EQ(proto::negotiate_version(7), 2);  // a newer host gets what this rig speaks
}

TEST(ProtocolV2, EveryBadV2ValueIsRejectedAndCountedAsValue) {
  const auto m = every_v2_message();
  struct Case {
    std::size_t msg, offset;
    std::uint8_t value;
  };
  const Case cases[] = {
      {0, 2, 2},      // mode 2
      {0, 3, 0},      // decimation 0
      {0, 4, 0x21},   // control rate 0x4E21 = 20001 Hz
      {0, 6, 0},      // heartbeat 0 ms (both bytes: the high byte is 0xFF → 0xFF00, so set low)
      {1, 2, 0},      // controller type 0
      {1, 2, 4},      // controller type 4
      {1, 3, 3},      // switching function 3
      {2, 2, 0},      // reference kind 0
      {2, 2, 4},      // reference kind 4
      {2, 3, 1},      // reserved byte
      {2, 15, 0x80},  // negative frequency
      {3, 2, 3},      // stiffness mode 3
      {3, 3, 1},      // reserved byte
      {3, 7, 0x80},   // negative K0
      {3, 11, 0x01},  // amplitude above K0 (the sine's trough below zero)
      {3, 15, 0x80},  // negative frequency
      {4, 2, 6},      // acknowledges a v1 type
      {4, 2, 11},     // acknowledges an Ack
      {4, 3, 4},      // result 4
      {4, 4, 0},      // a gain rejection without a code
      {4, 4, 6},      // gain error code 6
      {4, 5, 12},     // gain field 12
      {5, 2, 0x80},   // reserved status bit
      {5, 3, 0x20},   // reserved fault bit
  };
  Collector c;
  for (const Case& k : cases) {
    Message x = m[k.msg];
    if (k.msg == 0 && k.offset == 6) x.mode.heartbeat_ms = 1;  // → 0 with the low byte cleared
    c.feed(frame_with(x, k.offset, k.value));
  }
  // An Ack that accepts may not carry a code; one rejecting gains must answer a Gains message.
  proto::Ack ok;
  ok.what = static_cast<std::uint8_t>(MsgType::kMode);
  ok.code = 1;
  c.feed(frame(proto::make_message(ok)));
  proto::Ack wrong = m[4].ack;
  wrong.what = static_cast<std::uint8_t>(MsgType::kReference);
  c.feed(frame(proto::make_message(wrong)));
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().value, std::size(cases) + 2);
  EXPECT_EQ(c.dec.counters().rejected(), c.dec.counters().value);
}

TEST(ProtocolV2, WrongLengthsOfV2BodiesAreRejected) {
  Collector c;
  for (const Message& m : every_v2_message()) {
    std::vector<std::uint8_t> raw(2 + proto::kMaxBodySize + 1);
    raw[0] = 2;
    raw[1] = static_cast<std::uint8_t>(m.type);
    const std::size_t n = proto::encode_body(m, raw.data() + 2);
    for (std::size_t len : {n - 1, n + 1}) {
      if (len > proto::kMaxBodySize) continue;  // one beyond the largest body: oversize below
      std::vector<std::uint8_t> r(raw.begin(), raw.begin() + 2 + len);
      const std::uint16_t crc = vsa::hw::BoostCrc16::compute(r.data(), r.size());
      r.push_back(static_cast<std::uint8_t>(crc & 0xFF));
      r.push_back(static_cast<std::uint8_t>(crc >> 8));
      std::vector<std::uint8_t> out(r.size() + 2);
      out.resize(proto::cobs_encode(r.data(), r.size(), out.data(), out.size()));
      out.push_back(0);
      c.feed(out);
    }
  }
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().length, 11u);  // 6 short, 5 long (Samples is the largest body)
}
