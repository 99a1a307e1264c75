#pragma once
// Sequence-number bookkeeping of the receiving side of a link: every frame
// carries sequence = previous + 1 (mod 2^32); a jump forward means frames were
// lost (dropped, or rejected as corrupted), a number not ahead of the last one
// means a repeat (or a stale frame) that must not be used as new data.
//
// Only jumps of a plausible size count as loss or repeats: a jump of more than
// kMaxPlausibleSequenceJump either way (a forged or CRC-colliding sequence
// number, a peer that restarted its sequence without a handshake) is a
// resynchronisation: the frame is accepted as the new base and counted once in
// resyncs(), not as billions of lost frames nor as a repeat of everything after it.
#include <cstdint>

namespace cranelab::protocol {

/// The largest sequence jump, either way, taken at face value: 1000 frames, 1 s of
/// sensor frames at their 1 ms period. A real gap cannot be longer: the host reports
/// a stale link after 100 ms without a sensor frame, and a device drops frames its
/// transmit buffer cannot hold (well under 1 s of them) rather than queue them. A
/// larger jump is not evidence of loss, so at most this many frames are ever counted
/// lost for one jump. Both directions, so that one bad frame far ahead does not make
/// every later genuine frame a "repeat" (a frozen link): the next genuine frame is
/// then itself a jump this large and resynchronises back.
inline constexpr std::uint32_t kMaxPlausibleSequenceJump = 1000;

enum class SequenceVerdict {
  kFirst,     ///< first frame since start or restart(): accepted
  kInOrder,   ///< last + 1: accepted
  kGap,       ///< ahead by 2..kMaxPlausibleSequenceJump: accepted, the missing ones lost
  kRepeated,  ///< equal to the last one or up to kMaxPlausibleSequenceJump behind: reject
  kResync,    ///< further away either way: accepted as the new base, nothing lost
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
  /// Implausible jumps, each accepted as a new base (kResync).
  std::uint64_t resyncs() const { return resyncs_; }
  std::uint32_t last() const { return last_; }

 private:
  bool have_last_ = false;
  std::uint32_t last_ = 0;
  std::uint64_t accepted_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t repeated_ = 0;
  std::uint64_t resyncs_ = 0;
};

}  // namespace cranelab::protocol
