#pragma once
// Framing helpers of the protocol tests: a message's wire frame, a decoder that collects what it
// reads, and a field-wise comparison of two messages.
#include <cstdint>
#include <cstring>
#include <vector>

#include "vsa/hardware/crc.hpp"
#include "vsa/hardware/protocol.hpp"

namespace vsa::test {

// Field-wise comparison of the member that `type` names.
inline bool same(const proto::Message& a, const proto::Message& b) {
  if (a.type != b.type) return false;
  std::uint8_t ba[proto::kMaxBodySize], bb[proto::kMaxBodySize];
  const std::size_t na = proto::encode_body(a, ba), nb = proto::encode_body(b, bb);
  return na == nb && std::memcmp(ba, bb, na) == 0;
}

struct Collector {
  std::vector<proto::Message> got;
  proto::StreamDecoder<hw::BoostCrc16> dec;
  void feed(const std::vector<std::uint8_t>& bytes) {
    dec.feed(bytes.data(), bytes.size(), [this](const proto::Message& m) { got.push_back(m); });
  }
};

inline std::vector<std::uint8_t> frame(const proto::Message& m) {
  std::vector<std::uint8_t> out(proto::kMaxWireFrame);
  out.resize(proto::encode_frame<hw::BoostCrc16>(m, out.data(), out.size()));
  return out;
}

}  // namespace vsa::test
