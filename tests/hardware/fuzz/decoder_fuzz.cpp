// libFuzzer target for everything that parses bytes from the wire: the COBS/CRC stream decoder
// (fed in random-sized chunks), the raw-frame validator and the CAN reassembler, for the messages
// of protocol versions 1 and 2.
// Built and run by scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined).
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "vsa/hardware/crc.hpp"
#include "vsa/hardware/protocol.hpp"

namespace proto = vsa::proto;

namespace {
// Everything a decoded message claims must already have been validated: check it again here so
// that a decoder bug that lets a bad value through crashes the fuzzer.
void check(const proto::Message& m) {
  switch (m.type) {
    case proto::MsgType::kCommand:
      if ((m.command.flags & ~proto::kCmdFlagsMask) != 0) __builtin_trap();
      break;
    case proto::MsgType::kTelemetry:
      if ((m.telemetry.status & ~proto::kStatusMask) != 0) __builtin_trap();
      if ((m.telemetry.faults & ~proto::kFaultMask) != 0) __builtin_trap();
      break;
    case proto::MsgType::kFault:
      if (m.fault.code == 0 || m.fault.code > proto::kMaxFaultCode) __builtin_trap();
      break;
    case proto::MsgType::kHello:
      if (m.hello.version == 0 || m.hello.version > proto::kMaxProtocolVersion ||
          m.hello.telemetry_rate_hz == 0) {
        __builtin_trap();
      }
      break;
    case proto::MsgType::kRigInfo:
      if (m.rig_info.version == 0 || m.rig_info.version > proto::kMaxProtocolVersion ||
          m.rig_info.watchdog_ms == 0) {
        __builtin_trap();
      }
      break;
    case proto::MsgType::kHeartbeat:
      break;
    case proto::MsgType::kMode:
      if (m.mode.mode > 1 || m.mode.decimation == 0 || m.mode.control_rate_hz == 0 ||
          m.mode.control_rate_hz > 20000 || m.mode.heartbeat_ms == 0) {
        __builtin_trap();
      }
      break;
    case proto::MsgType::kGains:
      if (m.gains.type < proto::kWirePd || m.gains.type > proto::kWireDobSmc) __builtin_trap();
      if (m.gains.switching > proto::kWireTanh) __builtin_trap();
      break;
    case proto::MsgType::kReference:
      if (m.reference.kind < proto::kRefConstant || m.reference.kind > proto::kRefSine ||
          m.reference.reserved != 0 || m.reference.frequency < 0) {
        __builtin_trap();
      }
      break;
    case proto::MsgType::kStiffness:
      if (m.stiffness.K0 < 0 || m.stiffness.frequency < 0 || m.stiffness.reserved != 0) {
        __builtin_trap();
      }
      if (m.stiffness.mode == proto::kStiffSine &&
          (m.stiffness.amplitude < 0 || m.stiffness.amplitude > m.stiffness.K0)) {
        __builtin_trap();
      }
      break;
    case proto::MsgType::kAck:
      if (m.ack.what < 7 || m.ack.what > 10 || m.ack.result > proto::kMaxAckResult) {
        __builtin_trap();
      }
      if (m.ack.result != 1 && (m.ack.code != 0 || m.ack.field != 0)) __builtin_trap();
      break;
    case proto::MsgType::kSamples:
      if ((m.samples.status & ~proto::kSamplesStatusMask) != 0) __builtin_trap();
      if ((m.samples.faults & ~proto::kFaultMask) != 0) __builtin_trap();
      break;
    default:
      __builtin_trap();
  }
  // A valid message re-encodes to a frame the decoder accepts again.
  std::uint8_t wire[proto::kMaxWireFrame];
  const std::size_t n = proto::encode_frame<vsa::hw::BoostCrc16>(m, wire, sizeof wire);
  proto::StreamDecoder<proto::Crc16Bitwise> again;
  int got = 0;
  again.feed(wire, n, [&](const proto::Message&) { ++got; });
  if (got != 1) __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Stream decoder, chunked by the first byte.
  proto::StreamDecoder<vsa::hw::BoostCrc16> dec;
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t off = 0; off < size; off += chunk) {
    const std::size_t n = size - off < chunk ? size - off : chunk;
    dec.feed(data + off, n, check);
  }
  const auto& c = dec.counters();
  (void)c.rejected();
  // The raw validator directly (no COBS).
  proto::Message m;
  if (proto::decode_raw_frame<vsa::hw::BoostCrc16>(data, size, m) == proto::DecodeError::kNone) {
    check(m);
  }
  // CAN: 11-byte records id(2) dlc(1) data(8).
  proto::CanReassembler re;
  for (std::size_t off = 0; off + 11 <= size; off += 11) {
    proto::CanFrame f;
    f.id = static_cast<std::uint16_t>((data[off] | (data[off + 1] << 8)) & 0x7FF);
    f.dlc = static_cast<std::uint8_t>(data[off + 2] % 9);
    std::memcpy(f.data, data + off + 3, 8);
    re.feed(f, check);
  }
  return 0;
}
