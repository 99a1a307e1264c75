#pragma once
// Bounded lock-free single-producer/single-consumer ring buffer.
//
// One thread pushes (the control loop), one other thread pops (a recorder or the
// GUI). Storage is allocated once in the constructor; push() never allocates or
// blocks: when the ring is full the sample is dropped and counted. The indices
// grow without wrapping (64 bits) and are masked into a power-of-two capacity.
// Each side owns one index and publishes it with a release store; the other side
// reads it with an acquire load, which orders the slot's contents with it.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace cranelab {

template <typename T>
class SpscRing {
 public:
  /// Capacity rounded up to a power of two (at least 2).
  explicit SpscRing(std::size_t min_capacity)
      : capacity_(roundUpToPowerOfTwo(min_capacity)),
        mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  /// Producer only. False (and one more drop counted) when the ring is full.
  bool push(const T& value) {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - cached_tail_ == capacity_) {
      cached_tail_ = tail_.load(std::memory_order_acquire);
      if (head - cached_tail_ == capacity_) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[head & mask_] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Producer only: whether a push now would be refused.
  bool full() {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - cached_tail_ < capacity_) return false;
    cached_tail_ = tail_.load(std::memory_order_acquire);
    return head - cached_tail_ == capacity_;
  }

  /// Consumer only. False when the ring is empty.
  bool pop(T* out) {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == cached_head_) {
      cached_head_ = head_.load(std::memory_order_acquire);
      if (tail == cached_head_) return false;
    }
    *out = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only: pops up to max_count values into out; returns how many.
  std::size_t popMany(T* out, std::size_t max_count) {
    std::size_t n = 0;
    while (n < max_count && pop(out + n)) ++n;
    return n;
  }

  /// Any thread: values waiting (exact only when both sides are idle).
  std::size_t size() const {
    const std::uint64_t tail = tail_.load(std::memory_order_acquire);
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) - tail);
  }
  std::size_t capacity() const { return capacity_; }
  /// Any thread: pushes refused because the ring was full.
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  static std::size_t roundUpToPowerOfTwo(std::size_t n) {
    std::size_t c = 2;
    while (c < n) c <<= 1;
    return c;
  }

  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  // Each index on its own cache line with the copy of the other index its owner keeps,
  // so the two threads do not invalidate each other's line on every operation.
  alignas(64) std::atomic<std::uint64_t> head_{0};  ///< next slot to write (producer)
  std::uint64_t cached_tail_ = 0;                   ///< producer's last view of tail_
  alignas(64) std::atomic<std::uint64_t> tail_{0};  ///< next slot to read (consumer)
  std::uint64_t cached_head_ = 0;                   ///< consumer's last view of head_
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace cranelab
