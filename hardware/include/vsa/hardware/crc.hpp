#pragma once
// Host-side CRC for the serial framing: Boost.CRC with the parameters of protocol.hpp
// (CRC-16/CCITT-FALSE). Use as the Crc policy: encode_frame<BoostCrc16>, StreamDecoder<BoostCrc16>.
#include <boost/crc.hpp>
#include <cstddef>
#include <cstdint>

namespace vsa::hw {

using Crc16Ccitt = boost::crc_optimal<16, 0x1021, 0xFFFF, 0, false, false>;

struct BoostCrc16 {
  static std::uint16_t compute(const std::uint8_t* data, std::size_t n) {
    Crc16Ccitt crc;
    crc.process_bytes(data, n);
    return static_cast<std::uint16_t>(crc.checksum());
  }
};

}  // namespace vsa::hw
