#pragma once
// Holds outgoing bytes for a fixed time (--delay-ms), preserving their order, to
// emulate a slow link or a slow device.
#include <cstdint>
#include <deque>
#include <vector>

namespace cranelab::emulator {

class DelayLine {
 public:
  explicit DelayLine(std::uint64_t delay_us) : delay_us_(delay_us) {}

  /// Queues bytes sent at now_us.
  void push(std::uint64_t now_us, const std::uint8_t* bytes, std::size_t n);
  /// Appends to `out` everything due at now_us.
  void popDue(std::uint64_t now_us, std::vector<std::uint8_t>* out);
  /// Frames still held back (not delivered yet).
  std::size_t pending() const { return queue_.size(); }

 private:
  struct Item {
    std::uint64_t due_us;
    std::vector<std::uint8_t> bytes;
  };
  std::uint64_t delay_us_;
  std::deque<Item> queue_;
};

}  // namespace cranelab::emulator
