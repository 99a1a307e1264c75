#pragma once
// Sequence-number bookkeeping of the receiving side of a link: every frame
// carries sequence = previous + 1 (mod 2^32); a jump forward means frames were
// lost (dropped, or rejected as corrupted), a number not ahead of the last one
// means a repeat (or a stale frame) that must not be used as new data.
#include <cstdint>

namespace cranelab::protocol {

enum class SequenceVerdict {
  kFirst,     ///< first frame since start or restart(): accepted
  kInOrder,   ///< last + 1: accepted
  kGap,       ///< ahead by more than one: accepted, the missing ones counted as lost
  kRepeated,  ///< equal to or behind the last one: reject the frame
};

class LinkStatistics {
 public:
  SequenceVerdict accept(std::uint32_t sequence);
  /// The next frame starts a new sequence (the peer restarts at a handshake);
  /// the counters keep their totals.
  void restart() { have_last_ = false; }

  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t lost() const { return lost_; }
  std::uint64_t repeated() const { return repeated_; }
  std::uint32_t last() const { return last_; }

 private:
  bool have_last_ = false;
  std::uint32_t last_ = 0;
  std::uint64_t accepted_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t repeated_ = 0;
};

}  // namespace cranelab::protocol
