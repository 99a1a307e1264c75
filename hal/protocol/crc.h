#pragma once
// Frame check sequence of the serial protocol (docs/serial-protocol.md, "CRC").
//
// CRC-32/ISO-HDLC (the CRC of Ethernet, zlib and PNG):
//   width 32, poly 0x04C11DB7, init 0xFFFFFFFF, refin true, refout true,
//   xorout 0xFFFFFFFF, check("123456789") = 0xCBF43926.
// 32 bits rather than 16 because the link carries ~40 kB/s: a CRC-16 would let
// one random corruption in 65536 through, i.e. one bad frame every few minutes on
// a noisy cable; CRC-32 makes that one in four billion.
#include <cstdint>
#include <span>

namespace cranelab::protocol {

/// CRC of "123456789" (ASCII), the catalogue check value of CRC-32/ISO-HDLC.
inline constexpr std::uint32_t kCrc32Check = 0xCBF43926u;

/// CRC-32/ISO-HDLC of the bytes.
std::uint32_t crc32(std::span<const std::uint8_t> data);

}  // namespace cranelab::protocol
