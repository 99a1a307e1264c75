#include "link_statistics.h"

namespace cranelab::protocol {

SequenceVerdict LinkStatistics::accept(std::uint32_t sequence) {
  if (!have_last_) {
    have_last_ = true;
    last_ = sequence;
    ++accepted_;
    return SequenceVerdict::kFirst;
  }
  // Modular difference read as signed: wrap-around at 2^32 is an ordinary step.
  // In 64 bits, so that the magnitude of -2^31 does not overflow.
  const std::int64_t delta = static_cast<std::int32_t>(sequence - last_);
  const std::int64_t magnitude = delta < 0 ? -delta : delta;
  if (magnitude > static_cast<std::int64_t>(kMaxPlausibleSequenceJump)) {
    last_ = sequence;
    ++accepted_;
    ++resyncs_;
    return SequenceVerdict::kResync;
  }
  if (delta <= 0) {
    ++repeated_;
    return SequenceVerdict::kRepeated;
  }
  last_ = sequence;
  ++accepted_;
  if (delta == 1) return SequenceVerdict::kInOrder;
  lost_ += static_cast<std::uint64_t>(delta - 1);
  return SequenceVerdict::kGap;
}

}  // namespace cranelab::protocol
