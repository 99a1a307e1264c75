#pragma once
// Wait-free latest-value slot for one writer thread and one reader thread (a
// triple buffer). The writer fills its private buffer and swaps it with the shared
// middle one; the reader swaps its buffer with the middle one only when the writer
// has published something since. Neither side ever waits on the other, so the
// control loop can take the newest sensor frame while the port thread is busy.
// Older values the reader never took are overwritten: only the newest matters.
#include <array>
#include <atomic>
#include <cstdint>

namespace cranelab {

template <typename T>
class LatestValue {
 public:
  LatestValue() = default;
  LatestValue(const LatestValue&) = delete;
  LatestValue& operator=(const LatestValue&) = delete;

  /// Writer only: the buffer to fill before publish().
  T& back() { return buffers_[back_]; }
  /// Writer only: makes back() the newest value.
  void publish() {
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) &
            kIndex;
  }

  /// Reader only: takes the newest value if one was published since the last take.
  /// Returns false (and front() unchanged) otherwise.
  bool take() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  /// Reader only: the value taken last (a default T before the first take).
  const T& front() const { return buffers_[front_]; }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  std::array<T, 3> buffers_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};  ///< index of the shared buffer + fresh bit
  alignas(64) std::uint8_t back_ = 0;                ///< writer's buffer
  alignas(64) std::uint8_t front_ = 2;               ///< reader's buffer
};

}  // namespace cranelab
