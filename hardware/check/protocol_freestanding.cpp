// Compiles protocol.hpp the way firmware would: no exceptions, no RTTI, nothing but the header.
#include "vsa/hardware/protocol.hpp"

namespace {
[[maybe_unused]] std::size_t firmware_roundtrip(std::uint8_t* wire, std::size_t cap) {
  vsa::proto::Command c;
  c.seq = 1;
  c.flags = vsa::proto::kCmdEnable;
  const std::size_t n = vsa::proto::encode_frame(vsa::proto::make_message(c), wire, cap);
  vsa::proto::StreamDecoder<> dec;
  std::size_t got = 0;
  dec.feed(wire, n, [&](const vsa::proto::Message&) { ++got; });
  return got;
}
// A version-2 message (the largest body) through the same path.
[[maybe_unused]] std::size_t firmware_samples(std::uint8_t* wire, std::size_t cap) {
  vsa::proto::Samples s;
  s.s[1].e1 = -3000;
  const std::size_t n = vsa::proto::encode_frame(vsa::proto::make_message(s), wire, cap);
  vsa::proto::StreamDecoder<> dec;
  std::size_t got = 0;
  dec.feed(wire, n, [&](const vsa::proto::Message& m) { got += m.samples.s[1].e1 == -3000; });
  return got;
}
}  // namespace
