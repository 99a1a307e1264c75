#include "cobs.h"

namespace cranelab::protocol {

std::optional<std::size_t> cobsEncode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out) {
  if (out.size() < cobsMaxEncodedSize(in.size())) return std::nullopt;
  // Each block starts with a code byte: 1 + the number of non-zero bytes that
  // follow it; a code of 0xFF means 254 data bytes and no implied zero.
  std::size_t code_pos = 0;
  std::size_t w = 1;
  std::uint8_t code = 1;
  bool block_open = true;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != 0) {
      out[w++] = in[i];
      if (++code != 0xFF) continue;
    }
    out[code_pos] = code;
    code = 1;
    // A full block at the very end needs no empty block after it.
    block_open = in[i] == 0 || i + 1 < in.size();
    if (block_open) code_pos = w++;
  }
  if (block_open) out[code_pos] = code;
  return w;
}

std::optional<std::size_t> cobsDecode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out) {
  if (in.empty()) return std::nullopt;
  std::size_t r = 0;
  std::size_t w = 0;
  while (r < in.size()) {
    const std::uint8_t code = in[r++];
    if (code == 0 || r + code - 1 > in.size()) return std::nullopt;
    for (std::uint8_t k = 1; k < code; ++k) {
      if (in[r] == 0 || w == out.size()) return std::nullopt;
      out[w++] = in[r++];
    }
    // Every block but a full one implies a zero, except at the end of the frame.
    if (code != 0xFF && r < in.size()) {
      if (w == out.size()) return std::nullopt;
      out[w++] = 0;
    }
  }
  return w;
}

}  // namespace cranelab::protocol
