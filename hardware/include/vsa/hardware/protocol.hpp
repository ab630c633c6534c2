#pragma once
// VSA rig wire protocol, versions 1 and 2 (docs/protocol.md is the byte-level reference).
//
// This header is self-contained so that rig firmware can include it: it needs only <cstddef> and
// <cstdint>, allocates nothing, throws nothing and has no static state. Everything received is
// validated (lengths, versions, reserved bits, ranges) before it is handed out; every rejection is
// counted in DecodeCounters.
//
// Layers:
//   message bodies (fixed size, little endian, fixed-point SI units)
//   serial: [version][type][body][CRC-16 LE] → COBS → 0x00 delimiter; the version byte is the
//           version that introduced the type (1 for types 1–6, 2 for types 7–12), so a version-1
//           peer still decodes every version-1 message a version-2 peer sends
//   CAN:    11-bit id = base + 8·type + segment, data = [tag][≤7 body bytes]
#include <cstddef>
#include <cstdint>

namespace vsa::proto {

// Version 1: the host runs the control loop (types 1–6). Version 2 adds the on-rig loop (types
// 7–12). Negotiation: the host offers the newest version it speaks in Hello.version, the rig
// answers in RigInfo.version with the newest it speaks that is not newer (negotiate_version()).
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::uint8_t kProtocolVersion2 = 2;
inline constexpr std::uint8_t kMaxProtocolVersion = kProtocolVersion2;

enum class MsgType : std::uint8_t {
  kCommand = 1,    // host → rig, every control period
  kTelemetry = 2,  // rig → host, every telemetry period
  kFault = 3,      // rig → host, when a fault bit rises
  kHello = 4,      // host → rig, start-up handshake request
  kRigInfo = 5,    // rig → host, handshake answer: version, rate, encoder, limits
  kHeartbeat = 6,  // host → rig, link keep-alive; on-rig mode: feeds the heartbeat watchdog
  // Version 2.
  kMode = 7,        // host → rig, host loop or on-rig loop, control rate, decimation, heartbeat
  kGains = 8,       // host → rig, gain upload for the on-rig controller
  kReference = 9,   // host → rig, θd parameters
  kStiffness = 10,  // host → rig, stiffness profile parameters (K for T_vs)
  kAck = 11,        // rig → host, answer to 7–10: accepted (and when), or why not
  kSamples = 12,    // rig → host, on-rig telemetry: two decimated samples per frame
};
inline constexpr std::uint8_t kMaxMsgTypeV1 = 6;
inline constexpr std::uint8_t kMaxMsgType = 12;

// The version whose frames carry this type (the serial frame's version byte); 0: no such type.
inline std::uint8_t frame_version(std::uint8_t type) {
  if (type == 0 || type > kMaxMsgType) return 0;
  return type <= kMaxMsgTypeV1 ? kProtocolVersion : kProtocolVersion2;
}
// The rig's answer to a Hello offering `offered` (≥ 1): the newest version both speak.
inline std::uint8_t negotiate_version(std::uint8_t offered) {
  return offered < kMaxProtocolVersion ? offered : kMaxProtocolVersion;
}

// Command flags.
inline constexpr std::uint8_t kCmdEnable = 0x01;          // drive enabled; clear → zero torque
inline constexpr std::uint8_t kCmdStiffnessValid = 0x02;  // T_sm field is a setpoint
inline constexpr std::uint8_t kCmdFlagsMask = 0x03;

// Telemetry status bits.
inline constexpr std::uint8_t kStatusEnabled = 0x01;          // drive is applying torque
inline constexpr std::uint8_t kStatusWatchdog = 0x02;         // rig command watchdog has tripped
inline constexpr std::uint8_t kStatusTorqueLimited = 0x04;    // setpoint was clamped to the limit
inline constexpr std::uint8_t kStatusStiffnessActive = 0x08;  // stiffness-motor setpoint in use
inline constexpr std::uint8_t kStatusMask = 0x0F;

// Fault bits (telemetry.faults, fault.faults) and fault codes (fault.code).
inline constexpr std::uint8_t kFaultWatchdog = 0x01;
inline constexpr std::uint8_t kFaultAngleLimit = 0x02;
inline constexpr std::uint8_t kFaultVelocityLimit = 0x04;
inline constexpr std::uint8_t kFaultEncoder = 0x08;
inline constexpr std::uint8_t kFaultDrive = 0x10;
inline constexpr std::uint8_t kFaultMask = 0x1F;
enum class FaultCode : std::uint8_t {
  kWatchdog = 1,
  kAngleLimit = 2,
  kVelocityLimit = 3,
  kEncoder = 4,
  kDrive = 5,
};
inline constexpr std::uint8_t kMaxFaultCode = 5;

// Fixed-point scales (value on the wire = round(SI value / scale)).
inline constexpr double kAngleScale = 1e-6;     // rad per count (int32: ±2147 rad)
inline constexpr double kVelocityScale = 1e-6;  // rad/s per count (int32: ±2147 rad/s)
inline constexpr double kTorqueScale = 4e-3;    // N·m per count (int16: ±131 N·m, 4 mN·m steps)
inline constexpr double kTimeScale = 1e-6;      // s per count (uint32 µs, wraps after 71 min)
// Version 2.
inline constexpr double kErrorScale = 1e-9;       // e1: rad per count (int32 nrad: ±2.1 rad)
inline constexpr double kSlidingScale = 1e-6;     // s1: rad/s per count (int32: ±2147 rad/s)
inline constexpr double kFineTorqueScale = 1e-3;  // T̂d: N·m per count (int16: ±32.7 N·m)
inline constexpr double kGainMilli = 1e-3;        // kp1, Kp, torque limit (int32)
inline constexpr double kGainMicro = 1e-6;        // kp2, η1, X, ξ, Ω, φ, Kd (int32)
inline constexpr double kFrequencyScale = 1e-6;   // Hz per count (int32 µHz)
inline constexpr double kStiffnessScale = 1e-3;   // N·m/rad per count (int32: ±2.1e6 N·m/rad)

struct Command {               // 7 bytes
  std::uint16_t seq = 0;       // increments by one per command
  std::uint8_t flags = 0;      // kCmd*
  std::int16_t torque_pm = 0;  // position-motor torque setpoint, 4 mN·m units
  std::int16_t torque_sm = 0;  // stiffness-motor torque setpoint, 4 mN·m units
};
struct Telemetry {                // 28 bytes
  std::uint16_t seq = 0;          // increments by one per telemetry frame
  std::uint16_t cmd_seq = 0;      // seq of the last command the rig applied (for round-trip time)
  std::uint32_t rig_time_us = 0;  // rig clock, µs
  std::int32_t theta = 0;         // load angle, µrad
  std::int32_t omega = 0;         // load velocity, µrad/s
  std::int32_t theta_pm = 0;      // position-motor angle, µrad
  std::int32_t omega_pm = 0;      // position-motor velocity, µrad/s
  std::int16_t torque_pm = 0;     // measured (applied) motor torque, 4 mN·m units
  std::uint8_t status = 0;        // kStatus*
  std::uint8_t faults = 0;        // kFault*
};
struct Fault {              // 8 bytes
  std::uint8_t code = 0;    // FaultCode
  std::uint8_t faults = 0;  // all active kFault* bits
  std::uint32_t rig_time_us = 0;
  std::int16_t detail = 0;  // code-specific (e.g. the last command seq for kWatchdog)
};
struct Hello {  // 4 bytes
  std::uint8_t version = kProtocolVersion;
  std::uint16_t telemetry_rate_hz = 1000;  // requested, 1…20000
  std::uint8_t flags = 0;                  // reserved, 0
};
struct RigInfo {  // 12 bytes
  std::uint8_t version = kProtocolVersion;
  std::uint16_t telemetry_rate_hz = 1000;  // actual rate, 1…20000
  std::uint8_t encoder_bits = 0;           // counts per revolution = 2^bits; 0 = ideal, else 8…31
  std::uint16_t torque_limit_cNm = 0;      // |T_pm| the drive will apply, 0.01 N·m; 0 = none
  std::uint16_t watchdog_ms = 0;           // rig command watchdog; 1…65535
  std::uint16_t angle_limit_mrad = 0;      // |θ| beyond which the rig faults; 0 = none
  std::uint16_t velocity_limit_cradps = 0;  // |θ̇| limit in 0.01 rad/s; 0 = none
};
struct Heartbeat {  // 2 bytes
  std::uint16_t seq = 0;
};

// ---- Version 2 ------------------------------------------------------------------------------
enum class ControlMode : std::uint8_t { kHostLoop = 0, kOnRig = 1 };
struct Mode {                             // 8 bytes
  std::uint16_t seq = 0;                  // echoed in the Ack
  std::uint8_t mode = 0;                  // ControlMode
  std::uint8_t decimation = 1;            // on-rig: one sample every N control periods, 1…255
  std::uint16_t control_rate_hz = 10000;  // on-rig control rate, 1…20000
  std::uint16_t heartbeat_ms = 50;  // on-rig: host silent this long → zero torque, 1…65535
};
// Controller types and switching functions on the wire (vsa::ControllerType / SwitchingFunction).
inline constexpr std::uint8_t kWirePd = 1, kWireSmc = 2, kWireDobSmc = 3;
inline constexpr std::uint8_t kWireSign = 0, kWireSat = 1, kWireTanh = 2;
struct Gains {                      // 44 bytes; values not range-checked here: the rig validates
  std::uint16_t seq = 0;            // echoed in the Ack
  std::uint8_t type = kWireDobSmc;  // kWirePd, kWireSmc, kWireDobSmc
  std::uint8_t switching = 0;       // kWireSign, kWireSat, kWireTanh
  std::int32_t kp1 = 0;             // 1/s, kGainMilli
  std::int32_t kp2 = 0;             // N·m·s/rad, kGainMicro
  std::int32_t eta1 = 0;            // N·m, kGainMicro
  std::int32_t X = 0;               // kGainMicro
  std::int32_t xi = 0;              // kGainMicro
  std::int32_t Omega = 0;           // kGainMicro
  std::int32_t boundary_layer = 0;  // rad/s, kGainMicro
  std::int32_t Kp = 0;              // N·m/rad, kGainMilli
  std::int32_t Kd = 0;              // N·m·s/rad, kGainMicro
  std::int32_t torque_limit = 0;    // N·m, kGainMilli; 0 = none
};
inline constexpr std::uint8_t kRefConstant = 1, kRefStep = 2, kRefSine = 3;
struct Reference {  // 24 bytes; θd as vsa::control::Reference
  std::uint16_t seq = 0;
  std::uint8_t kind = kRefSine;  // kRefConstant, kRefStep, kRefSine
  std::uint8_t reserved = 0;     // 0
  std::int32_t amplitude = 0;    // µrad
  std::int32_t offset = 0;       // µrad
  std::int32_t frequency = 0;    // µHz
  std::int32_t phase = 0;        // µrad
  std::uint32_t t0_us = 0;       // step time, µs of loop time
};
inline constexpr std::uint8_t kStiffConstant = 1, kStiffSine = 2;
struct Stiffness {  // 20 bytes; K0 + A·sin(2πft + φ) for T_vs (Eq. 24)
  std::uint16_t seq = 0;
  std::uint8_t mode = kStiffConstant;  // kStiffConstant, kStiffSine
  std::uint8_t reserved = 0;           // 0
  std::int32_t K0 = 0;                 // mN·m/rad
  std::int32_t amplitude = 0;          // mN·m/rad
  std::int32_t frequency = 0;          // µHz
  std::int32_t phase = 0;              // µrad
};
enum class AckResult : std::uint8_t {
  kAccepted = 0,
  kGainsRejected = 1,  // code = vsa::control::GainError, field = vsa::control::GainField
  kNotNow = 2,         // a mode change while the drive is enabled
  kUnsupported = 3,    // a control rate the rig cannot run; on-rig messages in host-loop mode
};
inline constexpr std::uint8_t kMaxAckResult = 3;
inline constexpr std::uint8_t kMaxGainErrorCode = 5;   // control::GainError::kNoLaw
inline constexpr std::uint8_t kMaxGainFieldCode = 11;  // control::GainField::kTorqueLimit
struct Ack {                                           // 10 bytes
  std::uint16_t seq = 0;                               // the request's seq
  std::uint8_t what = 0;                               // the request's type, 7…10
  std::uint8_t result = 0;                             // AckResult
  std::uint8_t code = 0;                               // kGainsRejected: the error code, else 0
  std::uint8_t field = 0;                              // kGainsRejected: the field, else 0
  std::uint32_t rig_time_us = 0;  // accepted: the control-period boundary it took effect at
};
// Samples status bits: the Telemetry's kStatus* plus these.
inline constexpr std::uint8_t kStatusLoopArmed = 0x10;   // the on-rig controller drives
inline constexpr std::uint8_t kStatusSaturated0 = 0x20;  // sample 0: command at the torque limit
inline constexpr std::uint8_t kStatusSaturated1 = 0x40;  // sample 1: command at the torque limit
inline constexpr std::uint8_t kSamplesStatusMask = 0x7F;
struct Sample {                // 22 bytes
  std::int32_t theta = 0;      // θ, µrad
  std::int16_t twist = 0;      // θ_pm − θ, µrad (saturates at ±32.7 mrad)
  std::int32_t omega = 0;      // θ̇ as the controller used it, µrad/s
  std::int16_t torque_pm = 0;  // applied T_pm, 4 mN·m
  std::int32_t e1 = 0;         // e1 = θ − θd, nrad (Eq. 20)
  std::int32_t s1 = 0;         // s1, µrad/s (Eq. 21)
  std::int16_t T_d_hat = 0;    // T̂d, mN·m (Eq. 9)
};
inline constexpr std::size_t kSamplesPerFrame = 2;
struct Samples {                   // 12 + 2·22 = 56 bytes
  std::uint16_t seq = 0;           // +1 per frame
  std::uint8_t status = 0;         // kStatus*, kStatusLoopArmed, kStatusSaturated0/1
  std::uint8_t faults = 0;         // kFault*
  std::uint32_t rig_time_us = 0;   // sample 0; sample 1 is one decimated period later
  std::uint32_t loop_time_us = 0;  // sample 0's time since the loop armed (θd's t); 0 disarmed
  Sample s[kSamplesPerFrame] = {};
};

inline constexpr std::size_t kCommandSize = 7;
inline constexpr std::size_t kTelemetrySize = 28;
inline constexpr std::size_t kFaultSize = 8;
inline constexpr std::size_t kHelloSize = 4;
inline constexpr std::size_t kRigInfoSize = 12;
inline constexpr std::size_t kHeartbeatSize = 2;
inline constexpr std::size_t kModeSize = 8;
inline constexpr std::size_t kGainsSize = 44;
inline constexpr std::size_t kReferenceSize = 24;
inline constexpr std::size_t kStiffnessSize = 20;
inline constexpr std::size_t kAckSize = 10;
inline constexpr std::size_t kSampleSize = 22;
inline constexpr std::size_t kSamplesSize = 12 + kSamplesPerFrame * kSampleSize;
inline constexpr std::size_t kMaxBodySize = 56;  // = 8 CAN segments of 7 bytes

// One decoded message. A tagged struct instead of a union or std::variant keeps it trivially
// copyable and usable without exceptions; only the member named by `type` is meaningful.
struct Message {
  MsgType type = MsgType::kHeartbeat;
  Command command{};
  Telemetry telemetry{};
  Fault fault{};
  Hello hello{};
  RigInfo rig_info{};
  Heartbeat heartbeat{};
  Mode mode{};
  Gains gains{};
  Reference reference{};
  Stiffness stiffness{};
  Ack ack{};
  Samples samples{};
};

inline Message make_message(const Command& c) {
  Message m;
  m.type = MsgType::kCommand;
  m.command = c;
  return m;
}
inline Message make_message(const Telemetry& t) {
  Message m;
  m.type = MsgType::kTelemetry;
  m.telemetry = t;
  return m;
}
inline Message make_message(const Fault& f) {
  Message m;
  m.type = MsgType::kFault;
  m.fault = f;
  return m;
}
inline Message make_message(const Hello& h) {
  Message m;
  m.type = MsgType::kHello;
  m.hello = h;
  return m;
}
inline Message make_message(const RigInfo& r) {
  Message m;
  m.type = MsgType::kRigInfo;
  m.rig_info = r;
  return m;
}
inline Message make_message(const Heartbeat& h) {
  Message m;
  m.type = MsgType::kHeartbeat;
  m.heartbeat = h;
  return m;
}
inline Message make_message(const Mode& x) {
  Message m;
  m.type = MsgType::kMode;
  m.mode = x;
  return m;
}
inline Message make_message(const Gains& x) {
  Message m;
  m.type = MsgType::kGains;
  m.gains = x;
  return m;
}
inline Message make_message(const Reference& x) {
  Message m;
  m.type = MsgType::kReference;
  m.reference = x;
  return m;
}
inline Message make_message(const Stiffness& x) {
  Message m;
  m.type = MsgType::kStiffness;
  m.stiffness = x;
  return m;
}
inline Message make_message(const Ack& x) {
  Message m;
  m.type = MsgType::kAck;
  m.ack = x;
  return m;
}
inline Message make_message(const Samples& x) {
  Message m;
  m.type = MsgType::kSamples;
  m.samples = x;
  return m;
}

// Why a frame was rejected.
enum class DecodeError : std::uint8_t {
  kNone = 0,
  kCobs,         // COBS structure broken (garbage, lost bytes)
  kTooShort,     // fewer bytes than version + type + CRC
  kOversize,     // more bytes than the largest frame before a delimiter
  kCrc,          // CRC mismatch
  kVersion,      // frame byte is not the type's version, or Hello/RigInfo version not 1…2
  kUnknownType,  // type byte names no message
  kLength,       // body size does not match the type (or CAN DLC wrong)
  kValue,        // reserved bits set or a value out of range
  kSequence,     // CAN segments out of order or mixed tags
};

struct DecodeCounters {
  std::uint32_t ok = 0;
  std::uint32_t cobs = 0;
  std::uint32_t too_short = 0;
  std::uint32_t oversize = 0;
  std::uint32_t crc = 0;
  std::uint32_t version = 0;
  std::uint32_t unknown_type = 0;
  std::uint32_t length = 0;
  std::uint32_t value = 0;
  std::uint32_t sequence = 0;

  std::uint32_t rejected() const {
    return cobs + too_short + oversize + crc + version + unknown_type + length + value + sequence;
  }
  void count(DecodeError e) {
    switch (e) {
      case DecodeError::kNone:
        ++ok;
        break;
      case DecodeError::kCobs:
        ++cobs;
        break;
      case DecodeError::kTooShort:
        ++too_short;
        break;
      case DecodeError::kOversize:
        ++oversize;
        break;
      case DecodeError::kCrc:
        ++crc;
        break;
      case DecodeError::kVersion:
        ++version;
        break;
      case DecodeError::kUnknownType:
        ++unknown_type;
        break;
      case DecodeError::kLength:
        ++length;
        break;
      case DecodeError::kValue:
        ++value;
        break;
      case DecodeError::kSequence:
        ++sequence;
        break;
    }
  }
};

inline const char* to_string(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "ok";
    case DecodeError::kCobs:
      return "cobs";
    case DecodeError::kTooShort:
      return "too short";
    case DecodeError::kOversize:
      return "oversize";
    case DecodeError::kCrc:
      return "crc";
    case DecodeError::kVersion:
      return "version";
    case DecodeError::kUnknownType:
      return "unknown type";
    case DecodeError::kLength:
      return "length";
    case DecodeError::kValue:
      return "value";
    case DecodeError::kSequence:
      return "sequence";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Fixed-point helpers (saturating: an out-of-range value never wraps around).

inline std::int32_t to_fixed32(double v, double scale) {
  const double c = v / scale;
  if (!(c == c)) return 0;  // NaN
  if (c >= 2147483647.0) return 2147483647;
  if (c <= -2147483648.0) return -2147483647 - 1;
  return static_cast<std::int32_t>(c < 0 ? c - 0.5 : c + 0.5);
}
inline std::int16_t to_fixed16(double v, double scale) {
  const double c = v / scale;
  if (!(c == c)) return 0;
  if (c >= 32767.0) return 32767;
  if (c <= -32768.0) return -32768;
  return static_cast<std::int16_t>(c < 0 ? c - 0.5 : c + 0.5);
}

// ---------------------------------------------------------------------------------------------
// CRC-16/CCITT-FALSE: width 16, poly 0x1021, init 0xFFFF, no reflection, xorout 0; check value
// of "123456789" is 0x29B1. Bitwise (no table) for firmware; the host uses Boost.CRC with the
// same parameters (vsa/hardware/crc.hpp) and a test checks that both agree.
struct Crc16Bitwise {
  static std::uint16_t compute(const std::uint8_t* data, std::size_t n) {
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = 0; i < n; ++i) {
      crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(data[i]) << 8));
      for (int b = 0; b < 8; ++b) {
        crc = (crc & 0x8000) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                                  : static_cast<std::uint16_t>(crc << 1);
      }
    }
    return crc;
  }
};

// ---------------------------------------------------------------------------------------------
// Little-endian byte access.

namespace detail {
inline void put_u8(std::uint8_t*& p, std::uint8_t v) {
  *p++ = v;
}
inline void put_u16(std::uint8_t*& p, std::uint16_t v) {
  *p++ = static_cast<std::uint8_t>(v & 0xFF);
  *p++ = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(std::uint8_t*& p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) *p++ = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}
inline void put_i16(std::uint8_t*& p, std::int16_t v) {
  put_u16(p, static_cast<std::uint16_t>(v));
}
inline void put_i32(std::uint8_t*& p, std::int32_t v) {
  put_u32(p, static_cast<std::uint32_t>(v));
}
inline std::uint8_t get_u8(const std::uint8_t*& p) {
  return *p++;
}
inline std::uint16_t get_u16(const std::uint8_t*& p) {
  const std::uint16_t v = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  p += 2;
  return v;
}
inline std::uint32_t get_u32(const std::uint8_t*& p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  p += 4;
  return v;
}
inline std::int16_t get_i16(const std::uint8_t*& p) {
  return static_cast<std::int16_t>(get_u16(p));
}
inline std::int32_t get_i32(const std::uint8_t*& p) {
  return static_cast<std::int32_t>(get_u32(p));
}
}  // namespace detail

// Body size of a message type; 0 for an unknown type.
inline std::size_t body_size(std::uint8_t type) {
  switch (type) {
    case 1:
      return kCommandSize;
    case 2:
      return kTelemetrySize;
    case 3:
      return kFaultSize;
    case 4:
      return kHelloSize;
    case 5:
      return kRigInfoSize;
    case 6:
      return kHeartbeatSize;
    case 7:
      return kModeSize;
    case 8:
      return kGainsSize;
    case 9:
      return kReferenceSize;
    case 10:
      return kStiffnessSize;
    case 11:
      return kAckSize;
    case 12:
      return kSamplesSize;
    default:
      return 0;
  }
}

// Writes the body of m to out (at least kMaxBodySize bytes); returns its size.
inline std::size_t encode_body(const Message& m, std::uint8_t* out) {
  using namespace detail;
  std::uint8_t* p = out;
  switch (m.type) {
    case MsgType::kCommand:
      put_u16(p, m.command.seq);
      put_u8(p, m.command.flags);
      put_i16(p, m.command.torque_pm);
      put_i16(p, m.command.torque_sm);
      break;
    case MsgType::kTelemetry:
      put_u16(p, m.telemetry.seq);
      put_u16(p, m.telemetry.cmd_seq);
      put_u32(p, m.telemetry.rig_time_us);
      put_i32(p, m.telemetry.theta);
      put_i32(p, m.telemetry.omega);
      put_i32(p, m.telemetry.theta_pm);
      put_i32(p, m.telemetry.omega_pm);
      put_i16(p, m.telemetry.torque_pm);
      put_u8(p, m.telemetry.status);
      put_u8(p, m.telemetry.faults);
      break;
    case MsgType::kFault:
      put_u8(p, m.fault.code);
      put_u8(p, m.fault.faults);
      put_u32(p, m.fault.rig_time_us);
      put_i16(p, m.fault.detail);
      break;
    case MsgType::kHello:
      put_u8(p, m.hello.version);
      put_u16(p, m.hello.telemetry_rate_hz);
      put_u8(p, m.hello.flags);
      break;
    case MsgType::kRigInfo:
      put_u8(p, m.rig_info.version);
      put_u16(p, m.rig_info.telemetry_rate_hz);
      put_u8(p, m.rig_info.encoder_bits);
      put_u16(p, m.rig_info.torque_limit_cNm);
      put_u16(p, m.rig_info.watchdog_ms);
      put_u16(p, m.rig_info.angle_limit_mrad);
      put_u16(p, m.rig_info.velocity_limit_cradps);
      break;
    case MsgType::kHeartbeat:
      put_u16(p, m.heartbeat.seq);
      break;
    case MsgType::kMode:
      put_u16(p, m.mode.seq);
      put_u8(p, m.mode.mode);
      put_u8(p, m.mode.decimation);
      put_u16(p, m.mode.control_rate_hz);
      put_u16(p, m.mode.heartbeat_ms);
      break;
    case MsgType::kGains: {
      const Gains& g = m.gains;
      put_u16(p, g.seq);
      put_u8(p, g.type);
      put_u8(p, g.switching);
      const std::int32_t v[] = {g.kp1, g.kp2, g.eta1,        g.X, g.xi, g.Omega, g.boundary_layer,
                                g.Kp,  g.Kd,  g.torque_limit};
      for (std::int32_t x : v) put_i32(p, x);
      break;
    }
    case MsgType::kReference:
      put_u16(p, m.reference.seq);
      put_u8(p, m.reference.kind);
      put_u8(p, m.reference.reserved);
      put_i32(p, m.reference.amplitude);
      put_i32(p, m.reference.offset);
      put_i32(p, m.reference.frequency);
      put_i32(p, m.reference.phase);
      put_u32(p, m.reference.t0_us);
      break;
    case MsgType::kStiffness:
      put_u16(p, m.stiffness.seq);
      put_u8(p, m.stiffness.mode);
      put_u8(p, m.stiffness.reserved);
      put_i32(p, m.stiffness.K0);
      put_i32(p, m.stiffness.amplitude);
      put_i32(p, m.stiffness.frequency);
      put_i32(p, m.stiffness.phase);
      break;
    case MsgType::kAck:
      put_u16(p, m.ack.seq);
      put_u8(p, m.ack.what);
      put_u8(p, m.ack.result);
      put_u8(p, m.ack.code);
      put_u8(p, m.ack.field);
      put_u32(p, m.ack.rig_time_us);
      break;
    case MsgType::kSamples:
      put_u16(p, m.samples.seq);
      put_u8(p, m.samples.status);
      put_u8(p, m.samples.faults);
      put_u32(p, m.samples.rig_time_us);
      put_u32(p, m.samples.loop_time_us);
      for (const Sample& x : m.samples.s) {
        put_i32(p, x.theta);
        put_i16(p, x.twist);
        put_i32(p, x.omega);
        put_i16(p, x.torque_pm);
        put_i32(p, x.e1);
        put_i32(p, x.s1);
        put_i16(p, x.T_d_hat);
      }
      break;
  }
  return static_cast<std::size_t>(p - out);
}

// Parses and validates a body of the given type. `out` is written only on success.
inline DecodeError decode_body(std::uint8_t type, const std::uint8_t* body, std::size_t n,
                               Message& out) {
  using namespace detail;
  if (type == 0 || type > kMaxMsgType) return DecodeError::kUnknownType;
  if (n != body_size(type)) return DecodeError::kLength;
  const std::uint8_t* p = body;
  Message m;
  m.type = static_cast<MsgType>(type);
  switch (m.type) {
    case MsgType::kCommand:
      m.command.seq = get_u16(p);
      m.command.flags = get_u8(p);
      m.command.torque_pm = get_i16(p);
      m.command.torque_sm = get_i16(p);
      if ((m.command.flags & ~kCmdFlagsMask) != 0) return DecodeError::kValue;
      break;
    case MsgType::kTelemetry:
      m.telemetry.seq = get_u16(p);
      m.telemetry.cmd_seq = get_u16(p);
      m.telemetry.rig_time_us = get_u32(p);
      m.telemetry.theta = get_i32(p);
      m.telemetry.omega = get_i32(p);
      m.telemetry.theta_pm = get_i32(p);
      m.telemetry.omega_pm = get_i32(p);
      m.telemetry.torque_pm = get_i16(p);
      m.telemetry.status = get_u8(p);
      m.telemetry.faults = get_u8(p);
      if ((m.telemetry.status & ~kStatusMask) != 0) return DecodeError::kValue;
      if ((m.telemetry.faults & ~kFaultMask) != 0) return DecodeError::kValue;
      break;
    case MsgType::kFault:
      m.fault.code = get_u8(p);
      m.fault.faults = get_u8(p);
      m.fault.rig_time_us = get_u32(p);
      m.fault.detail = get_i16(p);
      if (m.fault.code == 0 || m.fault.code > kMaxFaultCode) return DecodeError::kValue;
      if ((m.fault.faults & ~kFaultMask) != 0) return DecodeError::kValue;
      break;
    case MsgType::kHello:
      m.hello.version = get_u8(p);
      m.hello.telemetry_rate_hz = get_u16(p);
      m.hello.flags = get_u8(p);
      if (m.hello.version == 0 || m.hello.version > kMaxProtocolVersion) {
        return DecodeError::kVersion;
      }
      if (m.hello.telemetry_rate_hz == 0 || m.hello.telemetry_rate_hz > 20000) {
        return DecodeError::kValue;
      }
      if (m.hello.flags != 0) return DecodeError::kValue;
      break;
    case MsgType::kRigInfo:
      m.rig_info.version = get_u8(p);
      m.rig_info.telemetry_rate_hz = get_u16(p);
      m.rig_info.encoder_bits = get_u8(p);
      m.rig_info.torque_limit_cNm = get_u16(p);
      m.rig_info.watchdog_ms = get_u16(p);
      m.rig_info.angle_limit_mrad = get_u16(p);
      m.rig_info.velocity_limit_cradps = get_u16(p);
      if (m.rig_info.version == 0 || m.rig_info.version > kMaxProtocolVersion) {
        return DecodeError::kVersion;
      }
      if (m.rig_info.telemetry_rate_hz == 0 || m.rig_info.telemetry_rate_hz > 20000) {
        return DecodeError::kValue;
      }
      if (m.rig_info.encoder_bits != 0 &&
          (m.rig_info.encoder_bits < 8 || m.rig_info.encoder_bits > 31)) {
        return DecodeError::kValue;
      }
      if (m.rig_info.watchdog_ms == 0) return DecodeError::kValue;
      break;
    case MsgType::kHeartbeat:
      m.heartbeat.seq = get_u16(p);
      break;
    case MsgType::kMode:
      m.mode.seq = get_u16(p);
      m.mode.mode = get_u8(p);
      m.mode.decimation = get_u8(p);
      m.mode.control_rate_hz = get_u16(p);
      m.mode.heartbeat_ms = get_u16(p);
      if (m.mode.mode > static_cast<std::uint8_t>(ControlMode::kOnRig)) return DecodeError::kValue;
      if (m.mode.decimation == 0) return DecodeError::kValue;
      if (m.mode.control_rate_hz == 0 || m.mode.control_rate_hz > 20000) {
        return DecodeError::kValue;
      }
      if (m.mode.heartbeat_ms == 0) return DecodeError::kValue;
      break;
    case MsgType::kGains: {
      Gains& g = m.gains;
      g.seq = get_u16(p);
      g.type = get_u8(p);
      g.switching = get_u8(p);
      std::int32_t* v[] = {&g.kp1, &g.kp2, &g.eta1,        &g.X, &g.xi, &g.Omega, &g.boundary_layer,
                           &g.Kp,  &g.Kd,  &g.torque_limit};
      for (std::int32_t* x : v) *x = get_i32(p);
      if (g.type < kWirePd || g.type > kWireDobSmc) return DecodeError::kValue;
      if (g.switching > kWireTanh) return DecodeError::kValue;
      break;
    }
    case MsgType::kReference:
      m.reference.seq = get_u16(p);
      m.reference.kind = get_u8(p);
      m.reference.reserved = get_u8(p);
      m.reference.amplitude = get_i32(p);
      m.reference.offset = get_i32(p);
      m.reference.frequency = get_i32(p);
      m.reference.phase = get_i32(p);
      m.reference.t0_us = get_u32(p);
      if (m.reference.kind < kRefConstant || m.reference.kind > kRefSine) {
        return DecodeError::kValue;
      }
      if (m.reference.reserved != 0 || m.reference.frequency < 0) return DecodeError::kValue;
      break;
    case MsgType::kStiffness:
      m.stiffness.seq = get_u16(p);
      m.stiffness.mode = get_u8(p);
      m.stiffness.reserved = get_u8(p);
      m.stiffness.K0 = get_i32(p);
      m.stiffness.amplitude = get_i32(p);
      m.stiffness.frequency = get_i32(p);
      m.stiffness.phase = get_i32(p);
      if (m.stiffness.mode < kStiffConstant || m.stiffness.mode > kStiffSine) {
        return DecodeError::kValue;
      }
      // A negative K is no spring; a sine whose trough goes below zero is refused the same way.
      if (m.stiffness.reserved != 0 || m.stiffness.K0 < 0 || m.stiffness.frequency < 0) {
        return DecodeError::kValue;
      }
      if (m.stiffness.mode == kStiffSine &&
          (m.stiffness.amplitude < 0 || m.stiffness.amplitude > m.stiffness.K0)) {
        return DecodeError::kValue;
      }
      break;
    case MsgType::kAck:
      m.ack.seq = get_u16(p);
      m.ack.what = get_u8(p);
      m.ack.result = get_u8(p);
      m.ack.code = get_u8(p);
      m.ack.field = get_u8(p);
      m.ack.rig_time_us = get_u32(p);
      if (m.ack.what < static_cast<std::uint8_t>(MsgType::kMode) ||
          m.ack.what > static_cast<std::uint8_t>(MsgType::kStiffness)) {
        return DecodeError::kValue;
      }
      if (m.ack.result > kMaxAckResult) return DecodeError::kValue;
      if (m.ack.result == static_cast<std::uint8_t>(AckResult::kGainsRejected)) {
        if (m.ack.what != static_cast<std::uint8_t>(MsgType::kGains)) return DecodeError::kValue;
        if (m.ack.code == 0 || m.ack.code > kMaxGainErrorCode) return DecodeError::kValue;
        if (m.ack.field > kMaxGainFieldCode) return DecodeError::kValue;
      } else if (m.ack.code != 0 || m.ack.field != 0) {
        return DecodeError::kValue;
      }
      break;
    case MsgType::kSamples:
      m.samples.seq = get_u16(p);
      m.samples.status = get_u8(p);
      m.samples.faults = get_u8(p);
      m.samples.rig_time_us = get_u32(p);
      m.samples.loop_time_us = get_u32(p);
      for (Sample& x : m.samples.s) {
        x.theta = get_i32(p);
        x.twist = get_i16(p);
        x.omega = get_i32(p);
        x.torque_pm = get_i16(p);
        x.e1 = get_i32(p);
        x.s1 = get_i32(p);
        x.T_d_hat = get_i16(p);
      }
      if ((m.samples.status & ~kSamplesStatusMask) != 0) return DecodeError::kValue;
      if ((m.samples.faults & ~kFaultMask) != 0) return DecodeError::kValue;
      break;
  }
  out = m;
  return DecodeError::kNone;
}

// ---------------------------------------------------------------------------------------------
// COBS (Consistent Overhead Byte Stuffing): removes every 0x00 so that 0x00 can delimit frames.

// Encoded size is at most n + n/254 + 1. Returns the encoded size, 0 if cap is too small.
inline std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                               std::size_t cap) {
  if (cap < n + n / 254 + 1) return 0;
  std::size_t code_pos = 0, o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_pos] = code;
      code_pos = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      if (++code == 0xFF) {
        out[code_pos] = code;
        code_pos = o++;
        code = 1;
      }
    }
  }
  out[code_pos] = code;
  return o;
}

// Decodes one frame (without its delimiter). Returns the decoded size, or -1 on a broken frame
// (a zero byte inside, or a code that runs past the end).
inline long cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap) {
  std::size_t i = 0, o = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0) return -1;
    for (std::uint8_t k = 1; k < code; ++k) {
      if (i >= n || in[i] == 0 || o >= cap) return -1;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < n) {
      if (o >= cap) return -1;
      out[o++] = 0;
    }
  }
  return static_cast<long>(o);
}

// ---------------------------------------------------------------------------------------------
// Serial frames.

inline constexpr std::size_t kMaxRawFrame = 2 + kMaxBodySize + 2;  // ver, type, body, CRC
inline constexpr std::size_t kMaxEncodedFrame = kMaxRawFrame + kMaxRawFrame / 254 + 1;
inline constexpr std::size_t kMaxWireFrame = kMaxEncodedFrame + 1;  // + delimiter

// Encodes m as one delimited frame into out (at least kMaxWireFrame bytes); returns its size.
// The version byte is the type's (frame_version()); tests pass another to check the rejection.
template <class Crc = Crc16Bitwise>
inline std::size_t encode_frame(const Message& m, std::uint8_t* out, std::size_t cap,
                                std::uint8_t version) {
  std::uint8_t raw[kMaxRawFrame];
  raw[0] = version;
  raw[1] = static_cast<std::uint8_t>(m.type);
  const std::size_t body = encode_body(m, raw + 2);
  const std::uint16_t crc = Crc::compute(raw, 2 + body);
  raw[2 + body] = static_cast<std::uint8_t>(crc & 0xFF);
  raw[3 + body] = static_cast<std::uint8_t>(crc >> 8);
  if (cap < 1) return 0;
  const std::size_t n = cobs_encode(raw, 4 + body, out, cap - 1);
  if (n == 0) return 0;
  out[n] = 0;
  return n + 1;
}
template <class Crc = Crc16Bitwise>
inline std::size_t encode_frame(const Message& m, std::uint8_t* out, std::size_t cap) {
  return encode_frame<Crc>(m, out, cap, frame_version(static_cast<std::uint8_t>(m.type)));
}

// Validates one COBS-decoded frame: [version][type][body][CRC LE].
template <class Crc = Crc16Bitwise>
inline DecodeError decode_raw_frame(const std::uint8_t* raw, std::size_t n, Message& out) {
  if (n < 4) return DecodeError::kTooShort;
  const std::uint16_t got = static_cast<std::uint16_t>(raw[n - 2] | (raw[n - 1] << 8));
  if (Crc::compute(raw, n - 2) != got) return DecodeError::kCrc;
  if (raw[0] == 0 || raw[0] > kMaxProtocolVersion) return DecodeError::kVersion;
  // A known type in another version's frame is a peer that mixes up the versions.
  if (frame_version(raw[1]) != 0 && raw[0] != frame_version(raw[1])) return DecodeError::kVersion;
  return decode_body(raw[1], raw + 2, n - 4, out);
}

// Byte-stream decoder: feed it whatever the port delivered, it calls on_message(const Message&)
// for every valid frame. Empty frames (idle delimiters) are ignored and not counted.
template <class Crc = Crc16Bitwise>
class StreamDecoder {
 public:
  template <class F>
  void feed(const std::uint8_t* data, std::size_t n, F&& on_message) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t b = data[i];
      if (b != 0) {
        if (len_ < kMaxEncodedFrame) {
          buf_[len_++] = b;
        } else if (!overflow_) {
          overflow_ = true;
          last_error_ = DecodeError::kOversize;
          counters_.count(DecodeError::kOversize);
        }
        continue;
      }
      if (overflow_) {
        overflow_ = false;
        len_ = 0;
        continue;
      }
      if (len_ == 0) continue;
      std::uint8_t raw[kMaxEncodedFrame];
      const long r = cobs_decode(buf_, len_, raw, sizeof raw);
      len_ = 0;
      DecodeError e = DecodeError::kCobs;
      Message m;
      if (r >= 0) e = decode_raw_frame<Crc>(raw, static_cast<std::size_t>(r), m);
      counters_.count(e);
      if (e == DecodeError::kNone) {
        on_message(static_cast<const Message&>(m));
      } else {
        last_error_ = e;
      }
    }
  }
  const DecodeCounters& counters() const { return counters_; }
  DecodeError last_error() const { return last_error_; }
  void reset() {
    len_ = 0;
    overflow_ = false;
  }

 private:
  std::uint8_t buf_[kMaxEncodedFrame] = {};
  std::size_t len_ = 0;
  bool overflow_ = false;
  DecodeCounters counters_{};
  DecodeError last_error_ = DecodeError::kNone;
};

// ---------------------------------------------------------------------------------------------
// CAN mapping (classic CAN, 11-bit identifiers, 8-byte payloads).
//   id   = base + 8·type + segment   (segment 0…7; base default 0x100 → ids 0x108…0x137)
//   data = [tag][up to 7 body bytes]; the tag is the same in every segment of one message and
//          changes from message to message, so segments of different messages never mix.
// CAN frames carry their own CRC; the protocol version is checked in the handshake (RigInfo).

struct CanFrame {
  std::uint16_t id = 0;  // 11-bit
  std::uint8_t dlc = 0;  // 0…8
  std::uint8_t data[8] = {};
};

inline constexpr std::uint16_t kDefaultCanBase = 0x100;
inline constexpr std::size_t kCanChunk = 7;
inline constexpr std::size_t kMaxCanSegments = (kMaxBodySize + kCanChunk - 1) / kCanChunk;

// Writes the frames of m to out (room for kMaxCanSegments); returns how many.
inline std::size_t can_encode(const Message& m, std::uint8_t tag, CanFrame* out,
                              std::uint16_t base = kDefaultCanBase) {
  std::uint8_t body[kMaxBodySize];
  const std::size_t n = encode_body(m, body);
  std::size_t frames = 0;
  for (std::size_t off = 0; off < n; off += kCanChunk, ++frames) {
    const std::size_t len = n - off < kCanChunk ? n - off : kCanChunk;
    CanFrame& f = out[frames];
    f.id = static_cast<std::uint16_t>(base + 8 * static_cast<unsigned>(m.type) + frames);
    f.dlc = static_cast<std::uint8_t>(1 + len);
    f.data[0] = tag;
    for (std::size_t k = 0; k < len; ++k) f.data[1 + k] = body[off + k];
    for (std::size_t k = 1 + len; k < 8; ++k) f.data[k] = 0;
  }
  return frames;
}

// Collects the segments of each message type; calls on_message for every complete, valid one.
// Frames whose id is outside the protocol's range are ignored (other nodes share the bus) and
// counted in `foreign()`.
class CanReassembler {
 public:
  explicit CanReassembler(std::uint16_t base = kDefaultCanBase) : base_(base) {}

  template <class F>
  void feed(const CanFrame& f, F&& on_message) {
    if (f.id < base_ + 8 || f.id >= base_ + 8 * (kMaxMsgType + 1)) {
      ++foreign_;
      return;
    }
    const std::uint8_t type = static_cast<std::uint8_t>((f.id - base_) / 8);
    const std::size_t seg = static_cast<std::size_t>((f.id - base_) % 8);
    const std::size_t size = body_size(type);
    const std::size_t segments = (size + kCanChunk - 1) / kCanChunk;
    Slot& s = slots_[type];
    const std::size_t expect_len = (seg + 1 == segments) ? size - seg * kCanChunk : kCanChunk;
    if (seg >= segments || f.dlc != 1 + expect_len) {
      counters_.count(DecodeError::kLength);
      s.next = 0;
      return;
    }
    if (seg == 0) {
      if (s.next != 0) counters_.count(DecodeError::kSequence);  // previous one never completed
      s.tag = f.data[0];
      s.next = 0;
    } else if (seg != s.next || f.data[0] != s.tag) {
      counters_.count(DecodeError::kSequence);
      s.next = 0;
      return;
    }
    for (std::size_t k = 0; k < expect_len; ++k) s.body[seg * kCanChunk + k] = f.data[1 + k];
    s.next = seg + 1;
    if (s.next < segments) return;
    s.next = 0;
    Message m;
    const DecodeError e = decode_body(type, s.body, size, m);
    counters_.count(e);
    if (e == DecodeError::kNone) on_message(static_cast<const Message&>(m));
  }
  const DecodeCounters& counters() const { return counters_; }
  std::uint32_t foreign() const { return foreign_; }

 private:
  struct Slot {
    std::uint8_t tag = 0;
    std::size_t next = 0;
    std::uint8_t body[kMaxBodySize] = {};
  };
  std::uint16_t base_;
  Slot slots_[kMaxMsgType + 1] = {};
  DecodeCounters counters_{};
  std::uint32_t foreign_ = 0;
};

}  // namespace vsa::proto
