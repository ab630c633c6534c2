// Codec, COBS framing, CRC and CAN mapping of the rig protocol.
#include "vsa/hardware/protocol.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "frames.hpp"
#include "vsa/hardware/crc.hpp"

namespace proto = vsa::proto;
using proto::Message;
using proto::MsgType;

namespace {

std::vector<Message> every_message() {
  std::vector<Message> v;
  proto::Command c;
  c.seq = 0xBEEF;
  c.flags = proto::kCmdEnable | proto::kCmdStiffnessValid;
  c.torque_pm = -12345;
  c.torque_sm = 321;
  v.push_back(proto::make_message(c));
  proto::Telemetry t;
  t.seq = 65535;
  t.cmd_seq = 7;
  t.rig_time_us = 0xFFFFFFF0u;
  t.theta = -2000000000;
  t.omega = 123456789;
  t.theta_pm = 0;  // zero bytes exercise COBS
  t.omega_pm = -1;
  t.torque_pm = -32768;
  t.status = proto::kStatusEnabled | proto::kStatusTorqueLimited;
  t.faults = proto::kFaultAngleLimit;
  v.push_back(proto::make_message(t));
  proto::Fault f;
  f.code = static_cast<std::uint8_t>(proto::FaultCode::kWatchdog);
  f.faults = proto::kFaultWatchdog;
  f.rig_time_us = 42;
  f.detail = -7;
  v.push_back(proto::make_message(f));
  proto::Hello h;
  h.telemetry_rate_hz = 2000;
  v.push_back(proto::make_message(h));
  proto::RigInfo r;
  r.telemetry_rate_hz = 1000;
  r.encoder_bits = 17;
  r.torque_limit_cNm = 5000;
  r.watchdog_ms = 20;
  r.angle_limit_mrad = 3142;
  r.velocity_limit_cradps = 5000;
  v.push_back(proto::make_message(r));
  proto::Heartbeat hb;
  hb.seq = 0x0100;
  v.push_back(proto::make_message(hb));
  return v;
}

using vsa::test::Collector;
using vsa::test::frame;
using vsa::test::same;

// A frame with a valid CRC over arbitrary raw content (to reach the checks behind the CRC).
std::vector<std::uint8_t> frame_raw(std::vector<std::uint8_t> raw) {
  const std::uint16_t crc = vsa::hw::BoostCrc16::compute(raw.data(), raw.size());
  raw.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  raw.push_back(static_cast<std::uint8_t>(crc >> 8));
  std::vector<std::uint8_t> out(raw.size() + raw.size() / 254 + 2);
  const std::size_t n = proto::cobs_encode(raw.data(), raw.size(), out.data(), out.size());
  out.resize(n);
  out.push_back(0);
  return out;
}

}  // namespace

TEST(ProtocolCrc, BitwiseMatchesBoostCrcAndTheCheckValue) {
  const char* check = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(check);
  EXPECT_EQ(proto::Crc16Bitwise::compute(p, 9), 0x29B1);
  EXPECT_EQ(vsa::hw::BoostCrc16::compute(p, 9), 0x29B1);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<std::uint8_t> d(rng() % 64);
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(proto::Crc16Bitwise::compute(d.data(), d.size()),
              vsa::hw::BoostCrc16::compute(d.data(), d.size()));
  }
}

TEST(ProtocolCobs, RoundTripsRandomBuffersAndRemovesZeros) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> in(rng() % 600);
    for (auto& b : in) b = (rng() % 4 == 0) ? 0 : static_cast<std::uint8_t>(rng());
    std::vector<std::uint8_t> enc(in.size() + in.size() / 254 + 1);
    const std::size_t n = proto::cobs_encode(in.data(), in.size(), enc.data(), enc.size());
    ASSERT_GT(n, 0u);
    for (std::size_t i = 0; i < n; ++i) ASSERT_NE(enc[i], 0);
    std::vector<std::uint8_t> dec(in.size() + 1);
    const long m = proto::cobs_decode(enc.data(), n, dec.data(), dec.size());
    ASSERT_EQ(m, static_cast<long>(in.size()));
    dec.resize(in.size());
    ASSERT_EQ(dec, in);
  }
}

TEST(ProtocolCobs, RejectsBrokenFrames) {
  std::uint8_t out[16];
  const std::uint8_t runs_past_end[] = {0x05, 1, 2};
  EXPECT_LT(proto::cobs_decode(runs_past_end, 3, out, sizeof out), 0);
  const std::uint8_t zero_inside[] = {0x03, 1, 0};
  EXPECT_LT(proto::cobs_decode(zero_inside, 3, out, sizeof out), 0);
  const std::uint8_t fits[] = {0x03, 1, 2};
  EXPECT_LT(proto::cobs_decode(fits, 3, out, 1), 0);  // output too small
}

TEST(ProtocolFrame, EveryMessageRoundTripsThroughTheStreamDecoder) {
  Collector c;
  for (const Message& m : every_message()) c.feed(frame(m));
  const auto want = every_message();
  ASSERT_EQ(c.got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(same(c.got[i], want[i])) << i;
  EXPECT_EQ(c.dec.counters().ok, want.size());
  EXPECT_EQ(c.dec.counters().rejected(), 0u);
}

TEST(ProtocolFrame, FirmwareCrcAndBoostCrcProduceTheSameWire) {
  for (const Message& m : every_message()) {
    std::uint8_t a[proto::kMaxWireFrame], b[proto::kMaxWireFrame];
    const std::size_t na = proto::encode_frame<proto::Crc16Bitwise>(m, a, sizeof a);
    const std::size_t nb = proto::encode_frame<vsa::hw::BoostCrc16>(m, b, sizeof b);
    ASSERT_EQ(na, nb);
    EXPECT_EQ(std::memcmp(a, b, na), 0);
    EXPECT_LE(na, proto::kMaxWireFrame);
  }
}

TEST(ProtocolFrame, ByteAtATimeDeliveryDecodesTheSame) {
  Collector c;
  for (const Message& m : every_message()) {
    for (std::uint8_t b : frame(m)) c.feed({b});
  }
  EXPECT_EQ(c.got.size(), every_message().size());
}

TEST(ProtocolFrame, EveryFlippedBitIsRejectedAndCounted) {
  // A single bit error anywhere in a frame must never yield a message (CRC-16 catches all).
  const Message m = every_message()[1];
  const auto good = frame(m);
  std::size_t rejected = 0;
  for (std::size_t i = 0; i + 1 < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[i] = static_cast<std::uint8_t>(bad[i] ^ (1u << bit));
      Collector c;
      c.feed(bad);
      c.feed({0});  // a corrupted byte may have become a delimiter; flush the rest
      EXPECT_TRUE(c.got.empty()) << "byte " << i << " bit " << bit;
      EXPECT_GE(c.dec.counters().rejected(), 1u);
      rejected += c.dec.counters().rejected();
    }
  }
  EXPECT_GE(rejected, (good.size() - 1) * 8);
}

TEST(ProtocolFrame, BadCrcIsCountedAsCrc) {
  auto raw = std::vector<std::uint8_t>{proto::kProtocolVersion, 6, 0x34, 0x12};
  auto f = frame_raw(raw);
  Collector ok;
  ok.feed(f);
  ASSERT_EQ(ok.got.size(), 1u);
  // Change the body but keep the CRC of the original.
  std::vector<std::uint8_t> tampered = {proto::kProtocolVersion, 6, 0x35, 0x12};
  const std::uint16_t crc = vsa::hw::BoostCrc16::compute(raw.data(), raw.size());
  tampered.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  tampered.push_back(static_cast<std::uint8_t>(crc >> 8));
  std::vector<std::uint8_t> enc(16);
  enc.resize(proto::cobs_encode(tampered.data(), tampered.size(), enc.data(), enc.size()));
  enc.push_back(0);
  Collector c;
  c.feed(enc);
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().crc, 1u);
}

TEST(ProtocolFrame, TruncatedFramesAreRejected) {
  Collector c;
  const auto good = frame(every_message()[1]);
  for (std::size_t cut = 1; cut + 1 < good.size(); ++cut) {
    std::vector<std::uint8_t> part(good.begin(), good.begin() + static_cast<long>(cut));
    part.push_back(0);
    c.feed(part);
  }
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().rejected(), good.size() - 2);
  EXPECT_GT(c.dec.counters().too_short + c.dec.counters().cobs, 0u);
  // A 3-byte frame with valid COBS is too short for version + type + CRC.
  Collector s;
  s.feed({0x04, 1, 2, 3, 0});
  EXPECT_EQ(s.dec.counters().too_short, 1u);
}

TEST(ProtocolFrame, OversizeFramesAreCountedOnceAndTheNextFrameDecodes) {
  Collector c;
  std::vector<std::uint8_t> junk(500, 0x55);
  c.feed(junk);
  c.feed({0});
  c.feed(frame(every_message()[0]));
  EXPECT_EQ(c.dec.counters().oversize, 1u);
  ASSERT_EQ(c.got.size(), 1u);
  EXPECT_EQ(c.got[0].type, MsgType::kCommand);
}

TEST(ProtocolFrame, WrongVersionIsRejected) {
  Collector c;
  std::uint8_t buf[proto::kMaxWireFrame];
  const std::size_t n =
      proto::encode_frame<vsa::hw::BoostCrc16>(every_message()[0], buf, sizeof buf, 2);
  c.feed(std::vector<std::uint8_t>(buf, buf + n));
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().version, 1u);
  // The handshake messages also carry the version in their body.
  c.feed(frame_raw({proto::kProtocolVersion, 4, 9, 0xE8, 0x03, 0}));
  EXPECT_EQ(c.dec.counters().version, 2u);
}

TEST(ProtocolFrame, UnknownTypeWrongLengthAndBadValuesAreRejected) {
  Collector c;
  c.feed(frame_raw({proto::kProtocolVersion, 0, 1, 2}));                    // type 0
  c.feed(frame_raw({proto::kProtocolVersion, 99, 1, 2}));                   // type 99
  c.feed(frame_raw({proto::kProtocolVersion, 6, 1, 2, 3}));                 // heartbeat + 1
  c.feed(frame_raw({proto::kProtocolVersion, 1, 1, 0, 0x80, 0, 0, 0, 0}));  // reserved flag
  c.feed(frame_raw({proto::kProtocolVersion, 3, 0, 0, 0, 0, 0, 0, 0, 0}));  // fault code 0
  c.feed(frame_raw({proto::kProtocolVersion, 4, 1, 0, 0, 0}));              // rate 0 Hz
  c.feed(frame_raw({proto::kProtocolVersion, 5, 1, 0xE8, 0x03, 3, 0, 0, 20, 0, 0, 0, 0, 0}));
  EXPECT_TRUE(c.got.empty());
  EXPECT_EQ(c.dec.counters().unknown_type, 2u);
  EXPECT_EQ(c.dec.counters().length, 1u);
  EXPECT_EQ(c.dec.counters().value, 4u);  // the RigInfo with 3 encoder bits is the 4th
  EXPECT_EQ(c.dec.counters().ok, 0u);
}

TEST(ProtocolFrame, GarbageBetweenFramesIsCountedAndFramesSurvive) {
  std::mt19937 rng(3);
  Collector c;
  std::size_t sent = 0;
  for (int i = 0; i < 200; ++i) {
    c.feed(frame(every_message()[static_cast<std::size_t>(i) % 6]));
    ++sent;
    std::vector<std::uint8_t> junk(1 + rng() % 20);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng() | 1);  // no zero inside
    junk.push_back(0);
    c.feed(junk);
  }
  EXPECT_EQ(c.got.size(), sent);
  EXPECT_EQ(c.dec.counters().rejected(), 200u);
}

TEST(ProtocolFixed, ConversionsSaturateInsteadOfWrapping) {
  EXPECT_EQ(proto::to_fixed16(200.0, proto::kTorqueScale), 32767);
  EXPECT_EQ(proto::to_fixed16(-200.0, proto::kTorqueScale), -32768);
  EXPECT_EQ(proto::to_fixed16(1.2345, proto::kTorqueScale), 309);
  EXPECT_EQ(proto::to_fixed16(-1.2345, proto::kTorqueScale), -309);
  EXPECT_EQ(proto::to_fixed32(1e9, proto::kAngleScale), 2147483647);
  EXPECT_EQ(proto::to_fixed32(std::nan(""), proto::kAngleScale), 0);
  EXPECT_EQ(proto::to_fixed32(0.5, proto::kAngleScale), 500000);
}

TEST(ProtocolCan, EveryMessageRoundTripsThroughCanFrames) {
  proto::CanReassembler re;
  std::vector<Message> got;
  std::uint8_t tag = 0;
  for (const Message& m : every_message()) {
    proto::CanFrame frames[proto::kMaxCanSegments];
    const std::size_t n = proto::can_encode(m, tag++, frames);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_LE(frames[i].dlc, 8);
      EXPECT_LT(frames[i].id, 0x800);
      re.feed(frames[i], [&](const Message& x) { got.push_back(x); });
    }
  }
  const auto want = every_message();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_TRUE(same(got[i], want[i])) << i;
  EXPECT_EQ(re.counters().rejected(), 0u);
}

TEST(ProtocolCan, TelemetryTakesFourFramesAndCommandOne) {
  proto::CanFrame frames[proto::kMaxCanSegments];
  EXPECT_EQ(proto::can_encode(every_message()[1], 0, frames), 4u);
  EXPECT_EQ(frames[0].id, 0x100 + 8 * 2);
  EXPECT_EQ(frames[3].id, 0x100 + 8 * 2 + 3);
  EXPECT_EQ(proto::can_encode(every_message()[0], 0, frames), 1u);
  EXPECT_EQ(frames[0].id, 0x108);
  EXPECT_EQ(frames[0].dlc, 8);
}

TEST(ProtocolCan, LostOrMixedSegmentsAreRejectedAndCounted) {
  proto::CanReassembler re;
  std::size_t got = 0;
  auto on = [&](const Message&) { ++got; };
  proto::CanFrame a[proto::kMaxCanSegments], b[proto::kMaxCanSegments];
  proto::can_encode(every_message()[1], 1, a);
  proto::can_encode(every_message()[1], 2, b);
  // Segment 1 lost.
  re.feed(a[0], on);
  re.feed(a[2], on);
  re.feed(a[3], on);
  EXPECT_EQ(got, 0u);
  EXPECT_GE(re.counters().sequence, 1u);
  // Segments of two messages interleaved.
  re.feed(a[0], on);
  re.feed(a[1], on);
  re.feed(b[2], on);
  re.feed(b[3], on);
  EXPECT_EQ(got, 0u);
  // Wrong DLC.
  proto::CanFrame shortf = a[0];
  shortf.dlc = 5;
  re.feed(shortf, on);
  EXPECT_EQ(re.counters().length, 1u);
  // Foreign ids are ignored, and a complete message still decodes afterwards.
  proto::CanFrame other;
  other.id = 0x7FF;
  re.feed(other, on);
  EXPECT_EQ(re.foreign(), 1u);
  for (int i = 0; i < 4; ++i) re.feed(b[i], on);
  EXPECT_EQ(got, 1u);
}

TEST(ProtocolCan, BadValuesInCanPayloadAreRejected) {
  proto::CanReassembler re;
  std::size_t got = 0;
  proto::CanFrame f;
  f.id = 0x108;  // command
  f.dlc = 8;
  f.data[3] = 0xF0;  // reserved flag bits
  re.feed(f, [&](const Message&) { ++got; });
  EXPECT_EQ(got, 0u);
  EXPECT_EQ(re.counters().value, 1u);
}
