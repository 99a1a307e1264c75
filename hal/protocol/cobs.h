#pragma once
// Consistent Overhead Byte Stuffing (Cheshire & Baker, 1999): removes every 0x00
// from a frame so that 0x00 can delimit frames on the wire. A receiver that
// loses sync (garbage, a dropped byte) is back in step at the next 0x00.
// Overhead: one byte per 254 bytes of input, plus one.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace cranelab::protocol {

/// Upper bound of the encoded size of n input bytes (the delimiter not included).
constexpr std::size_t cobsMaxEncodedSize(std::size_t n) {
  return n + n / 254 + 1;
}

/// Encodes `in` into `out`, which must hold cobsMaxEncodedSize(in.size()) bytes.
/// Writes no delimiter. Returns the number of bytes written, or nullopt when
/// `out` is too small.
std::optional<std::size_t> cobsEncode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out);

/// Decodes one encoded frame (without its delimiter) into `out`. Returns the
/// decoded size, or nullopt when the input is malformed (empty, a 0x00 inside,
/// a code byte pointing past the end) or `out` is too small.
std::optional<std::size_t> cobsDecode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out);

}  // namespace cranelab::protocol
