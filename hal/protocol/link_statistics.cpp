#include "link_statistics.h"

namespace cranelab::protocol {

SequenceVerdict LinkStatistics::accept(std::uint32_t sequence) {
  if (!have_last_) {
    have_last_ = true;
    last_ = sequence;
    ++accepted_;
    return SequenceVerdict::kFirst;
  }
  // Modular difference read as signed: wrap-around at 2^32 is an ordinary step,
  // anything up to 2^31 behind is a repeat.
  const auto delta = static_cast<std::int32_t>(sequence - last_);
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
