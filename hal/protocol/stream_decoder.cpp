#include "stream_decoder.h"

namespace cranelab::protocol {

bool StreamDecoder::next(std::span<const std::uint8_t>& input, Frame* out) {
  while (!input.empty()) {
    const std::uint8_t byte = input.front();
    input = input.subspan(1);
    ++stats_.bytes;
    if (byte == 0x00) {
      if (finishFrame(out)) return true;
      continue;
    }
    ++frame_bytes_;
    if (size_ == buffer_.size()) {
      overflow_ = true;  // keep discarding until the delimiter
      continue;
    }
    buffer_[size_++] = byte;
  }
  return false;
}

bool StreamDecoder::finishFrame(Frame* out) {
  if (size_ == 0 && !overflow_) return false;  // idle delimiters are allowed
  const DecodeError error = overflow_ ? DecodeError::kLength : decodeBuffered(out);
  const std::uint64_t frame_bytes = frame_bytes_ + 1;  // and its delimiter
  reset();
  if (error != DecodeError::kNone) {
    reject(error);
    (error == DecodeError::kUnknownType ? stats_.unknown_type_bytes : stats_.invalid_bytes) +=
        frame_bytes;
    return false;
  }
  ++stats_.frames;
  stats_.frame_bytes += frame_bytes;
  return true;
}

DecodeError StreamDecoder::decodeBuffered(Frame* out) {
  std::array<std::uint8_t, kMaxEncodedFrame> raw{};
  const auto n = cobsDecode(std::span(buffer_.data(), size_), raw);
  if (!n) return DecodeError::kCobs;
  const DecodeError error = decodeRawFrame(std::span(raw.data(), *n), out);
  if (error == DecodeError::kUnknownType) stats_.last_unknown_type = raw[0];
  return error;
}

void StreamDecoder::reject(DecodeError error) {
  ++stats_.rejected;
  if (error == DecodeError::kCrc) ++stats_.crc_errors;
  if (error == DecodeError::kUnknownType) ++stats_.unknown_types;
  if (error == DecodeError::kCobs || error == DecodeError::kLength) ++stats_.framing_errors;
}

void StreamDecoder::reset() {
  size_ = 0;
  frame_bytes_ = 0;
  overflow_ = false;
}

}  // namespace cranelab::protocol
