#pragma once
// Turns a byte stream of arbitrary chunks into frames. Bytes are collected up to
// the next 0x00 delimiter, then un-stuffed and checked; anything that fails (a
// bad CRC, a torn or overlong frame, garbage between frames) is counted and
// dropped, and decoding starts afresh after that delimiter: resynchronisation is
// automatic. Fixed buffers, no allocation: usable on a device as well.
#include <array>
#include <cstdint>
#include <span>

#include "frames.h"

namespace cranelab::protocol {

struct DecoderStats {
  std::uint64_t frames = 0;  ///< valid frames decoded
  /// Rejected frames of every kind below, unknown types included. The protocol's
  /// "corrupted" count (docs/serial-protocol.md 8) is corruptedFrames(), which leaves the
  /// frames of an unknown type (valid CRC) out.
  std::uint64_t rejected = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t framing_errors = 0;    ///< COBS errors, wrong lengths, overlong frames
  std::uint64_t unknown_types = 0;     ///< valid CRC but unknown type (newer peer?)
  std::uint8_t last_unknown_type = 0;  ///< the type byte of the last of those
  std::uint64_t bytes = 0;             ///< every byte consumed
  std::uint64_t frame_bytes = 0;       ///< bytes of valid frames, their delimiter included
  /// Bytes of corrupted frames (corruptedFrames()), their delimiter included (the bytes
  /// of a frame still being collected are counted once its delimiter arrives). Idle
  /// delimiters and frames of an unknown type are not invalid.
  std::uint64_t invalid_bytes = 0;
  /// Bytes of the frames of an unknown type, their delimiter included.
  std::uint64_t unknown_type_bytes = 0;

  /// Corrupted frames in the protocol's sense: a failed COBS decoding, a wrong length
  /// (too short, not the size of its type, overlong) or a CRC mismatch. A frame with a
  /// valid CRC but an unknown type is not corrupted: it is counted in unknown_types.
  std::uint64_t corruptedFrames() const { return crc_errors + framing_errors; }

  /// Bytes that are not part of a valid frame: rejected frames (unknown types included),
  /// idle delimiters and the frame still being collected.
  std::uint64_t bytesOutsideFrames() const { return bytes - frame_bytes; }
};

class StreamDecoder {
 public:
  /// Consumes bytes from the front of `input` until a valid frame is complete
  /// (returns true and sets *out) or `input` is used up (returns false; a partial
  /// frame is kept for the next call). Call in a loop until it returns false.
  bool next(std::span<const std::uint8_t>& input, Frame* out);

  const DecoderStats& stats() const { return stats_; }
  /// Bytes of the frame being collected (no delimiter yet), discarded ones included:
  /// more than kMaxEncodedFrame can no longer be a valid frame.
  std::uint64_t pendingBytes() const { return frame_bytes_; }
  /// Forgets a partial frame, e.g. after the port was reopened.
  void reset();

 private:
  bool finishFrame(Frame* out);
  DecodeError decodeBuffered(Frame* out);
  void reject(DecodeError error);

  std::array<std::uint8_t, kMaxEncodedFrame> buffer_{};
  std::size_t size_ = 0;
  std::uint64_t frame_bytes_ = 0;  ///< bytes of the current frame, discarded ones included
  bool overflow_ = false;          ///< the current frame is too long: skip to the next 0x00
  DecoderStats stats_;
};

}  // namespace cranelab::protocol
