// libFuzzer target: the serial protocol's receiving side (hal/protocol/stream_decoder,
// with COBS, CRC and the frame layouts behind it). The input is a byte stream as it
// could arrive on the wire. Besides "no crash, no sanitizer report" it checks:
//  1. the stream decodes to the same frames and the same statistics whether it is
//     fed in one piece, byte by byte, or in chunks of sizes derived from its bytes;
//  2. the statistics never decrease, every rejected frame is counted under exactly
//     one reason, `frames` counts the frames returned, and next() consumes all input
//     when it returns false;
//  3. a segment-by-segment reference (split at 0x00, COBS-decode, decodeRawFrame)
//     agrees with the decoder on every frame and every rejection;
//  4. every decoded frame re-encodes (encodeFrame) to exactly the bytes it was
//     decoded from (COBS is canonical for frames below 254 bytes), and those bytes
//     decode again to the same frame in a fresh decoder.
// Findings abort with a message on stderr (libFuzzer then saves the input).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "protocol/cobs.h"
#include "protocol/frames.h"
#include "protocol/stream_decoder.h"

namespace {

using cranelab::protocol::DecodeError;
using cranelab::protocol::DecoderStats;
using cranelab::protocol::Frame;
using cranelab::protocol::StreamDecoder;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "FUZZ FINDING (stream decoder): %s\n", what);
  std::abort();
}

void check(bool ok, const char* what) {
  if (!ok) finding(what);
}

/// The counters that every version of DecoderStats has, and the byte counters where
/// they exist (added in issue 8), so that the target builds either way.
void checkMonotonic(const DecoderStats& before, const DecoderStats& after) {
  check(after.frames >= before.frames && after.rejected >= before.rejected &&
            after.crc_errors >= before.crc_errors &&
            after.framing_errors >= before.framing_errors &&
            after.unknown_types >= before.unknown_types,
        "a decoder counter decreased");
  if constexpr (requires {
                  after.bytes;
                  after.frame_bytes;
                  after.invalid_bytes;
                }) {
    check(after.bytes >= before.bytes && after.frame_bytes >= before.frame_bytes &&
              after.invalid_bytes >= before.invalid_bytes,
          "a decoder byte counter decreased");
  }
}

void checkConsistent(const DecoderStats& s, std::uint64_t consumed) {
  check(s.rejected == s.crc_errors + s.framing_errors + s.unknown_types,
        "rejected != crc_errors + framing_errors + unknown_types");
  check(s.corruptedFrames() == s.crc_errors + s.framing_errors,
        "corruptedFrames() != crc_errors + framing_errors");
  if constexpr (requires {
                  s.bytes;
                  s.frame_bytes;
                  s.invalid_bytes;
                }) {
    check(s.bytes == consumed, "stats.bytes differs from the bytes consumed");
    check(s.frame_bytes + s.invalid_bytes <= s.bytes, "frame_bytes + invalid_bytes > bytes");
  }
}

bool sameStats(const DecoderStats& a, const DecoderStats& b) {
  bool same = a.frames == b.frames && a.rejected == b.rejected && a.crc_errors == b.crc_errors &&
              a.framing_errors == b.framing_errors && a.unknown_types == b.unknown_types &&
              a.last_unknown_type == b.last_unknown_type;
  if constexpr (requires {
                  a.bytes;
                  a.frame_bytes;
                  a.invalid_bytes;
                }) {
    same = same && a.bytes == b.bytes && a.frame_bytes == b.frame_bytes &&
           a.invalid_bytes == b.invalid_bytes;
  }
  return same;
}

struct Decoded {
  Frame frame;
  std::size_t end = 0;  ///< index of the frame's delimiter in the stream
};

/// Feeds `stream` in chunks whose sizes come from `next_chunk` (0 is allowed).
template <class ChunkSize>
std::vector<Decoded> decode(std::span<const std::uint8_t> stream, ChunkSize next_chunk,
                            DecoderStats* stats) {
  StreamDecoder decoder;
  std::vector<Decoded> out;
  std::size_t pos = 0;
  DecoderStats last = decoder.stats();
  while (pos <= stream.size()) {
    const std::size_t n = std::min(next_chunk(), stream.size() - pos);
    std::span<const std::uint8_t> chunk = stream.subspan(pos, n);
    Frame frame;
    while (true) {
      const std::size_t before = chunk.size();
      const bool got = decoder.next(chunk, &frame);
      const std::size_t consumed = pos + (n - chunk.size());
      const DecoderStats& now = decoder.stats();
      checkMonotonic(last, now);
      checkConsistent(now, consumed);
      if (!got) {
        check(chunk.empty(), "next() returned false with input left");
        check(now.frames == last.frames, "frames counted without a frame returned");
        last = now;
        break;
      }
      check(chunk.size() < before, "next() returned a frame without consuming a byte");
      check(stream[consumed - 1] == 0x00, "a frame ended on a byte other than 0x00");
      check(now.frames == last.frames + 1, "a returned frame was not counted exactly once");
      out.push_back({frame, consumed - 1});
      last = now;
    }
    pos += n;
    if (pos == stream.size()) break;
  }
  *stats = decoder.stats();
  return out;
}

/// The specification, segment by segment: what the decoder must report.
void checkAgainstReference(std::span<const std::uint8_t> stream, const std::vector<Decoded>& frames,
                           const DecoderStats& stats) {
  using namespace cranelab::protocol;
  std::size_t start = 0;
  std::size_t next_frame = 0;
  DecoderStats expected;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (stream[i] != 0x00) continue;
    const std::span<const std::uint8_t> segment = stream.subspan(start, i - start);
    start = i + 1;
    if (segment.empty()) continue;  // idle delimiter
    DecodeError error = DecodeError::kLength;
    Frame frame;
    std::array<std::uint8_t, kMaxEncodedFrame> raw{};
    if (segment.size() <= kMaxEncodedFrame) {
      const auto n = cobsDecode(segment, raw);
      error = n ? decodeRawFrame(std::span(raw.data(), *n), &frame) : DecodeError::kCobs;
    }
    if (error == DecodeError::kNone) {
      ++expected.frames;
      check(next_frame < frames.size() && frames[next_frame].end == i,
            "the reference decodes a frame the decoder did not return");
      check(frames[next_frame].frame == frame, "the decoder returned another frame");
      ++next_frame;
      // (4) canonical re-encoding, and a fresh decoder agrees.
      WireBuffer wire{};
      const std::size_t size = encodeFrame(frame, wire);
      check(size == segment.size() + 1 && std::equal(segment.begin(), segment.end(), wire.begin()),
            "a decoded frame does not re-encode to the bytes it came from");
      StreamDecoder fresh;
      std::span<const std::uint8_t> input(wire.data(), size);
      Frame again;
      check(fresh.next(input, &again) && input.empty() && again == frame,
            "a re-encoded frame does not decode to the same frame");
      continue;
    }
    ++expected.rejected;
    if (error == DecodeError::kCrc) ++expected.crc_errors;
    if (error == DecodeError::kUnknownType) {
      ++expected.unknown_types;
      expected.last_unknown_type = raw[0];
    }
    if (error == DecodeError::kCobs || error == DecodeError::kLength) ++expected.framing_errors;
  }
  check(next_frame == frames.size(), "the decoder returned a frame the reference rejects");
  check(stats.frames == expected.frames && stats.rejected == expected.rejected &&
            stats.crc_errors == expected.crc_errors &&
            stats.framing_errors == expected.framing_errors &&
            stats.unknown_types == expected.unknown_types &&
            stats.last_unknown_type == expected.last_unknown_type,
        "the decoder's statistics differ from the reference");
}

bool sameFrames(const std::vector<Decoded>& a, const std::vector<Decoded>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].end != b[i].end || !(a[i].frame == b[i].frame)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> stream(data, size);

  DecoderStats whole_stats;
  const auto whole = decode(
      stream, [&] { return size; }, &whole_stats);

  DecoderStats bytewise_stats;
  const auto bytewise = decode(
      stream, [] { return std::size_t{1}; }, &bytewise_stats);

  // Chunk sizes 0..63 from an FNV-1a hash of the input: deterministic per input.
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const std::uint8_t b : stream) h = (h ^ b) * 0x100000001b3ull;
  DecoderStats chunked_stats;
  const auto chunked = decode(
      stream,
      [&] {
        h ^= h >> 29;
        h *= 0xbf58476d1ce4e5b9ull;
        return static_cast<std::size_t>(h >> 58);
      },
      &chunked_stats);

  check(sameFrames(whole, bytewise) && sameStats(whole_stats, bytewise_stats),
        "byte-by-byte feeding decodes differently from one piece");
  check(sameFrames(whole, chunked) && sameStats(whole_stats, chunked_stats),
        "chunked feeding decodes differently from one piece");
  checkAgainstReference(stream, whole, whole_stats);

  // COBS on its own: any frame-sized input round-trips.
  const std::size_t n = std::min(size, cranelab::protocol::kMaxRawFrame);
  std::array<std::uint8_t, cranelab::protocol::kMaxEncodedFrame> encoded{};
  std::array<std::uint8_t, cranelab::protocol::kMaxRawFrame> decoded{};
  const auto e = cranelab::protocol::cobsEncode(stream.first(n), encoded);
  check(e.has_value(), "cobsEncode refused a buffer of cobsMaxEncodedSize");
  check(std::find(encoded.begin(), encoded.begin() + *e, 0) == encoded.begin() + *e,
        "cobsEncode wrote a 0x00");
  const auto d = cranelab::protocol::cobsDecode(std::span(encoded.data(), *e), decoded);
  check(d.has_value() && *d == n && std::equal(decoded.begin(), decoded.begin() + n, data),
        "COBS does not round-trip");
  return 0;
}
