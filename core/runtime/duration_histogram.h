#pragma once
// Distribution of loop periods (or step execution times) with 1 us bins.
//
// One thread records (the loop); any thread may summarise. The bins are relaxed
// atomics written by their single owner with load + store (no read-modify-write
// needed), so recording is a few instructions and never allocates; a summary taken
// while the loop runs may mix samples of neighbouring steps, which is harmless for
// percentiles. Durations at or above kBins us land in one overflow bin; the
// maximum is kept exactly.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace cranelab {

struct DurationSummary {
  std::uint64_t count = 0;
  double p50_us = 0.0;  ///< lower edge of the 1 us bin holding the median
  double p99_us = 0.0;
  double max_us = 0.0;  ///< exact
  double mean_us = 0.0;
};

class DurationHistogram {
 public:
  static constexpr std::size_t kBins = 20000;  ///< 0 .. 20 ms in 1 us bins

  DurationHistogram();
  DurationHistogram(const DurationHistogram&) = delete;
  DurationHistogram& operator=(const DurationHistogram&) = delete;

  /// Recording thread only.
  void record(std::int64_t duration_ns);
  /// Recording thread only: forget every sample.
  void clear();
  /// Any thread.
  DurationSummary summary() const;

 private:
  static void increment(std::atomic<std::uint64_t>& counter, std::uint64_t by) {
    counter.store(counter.load(std::memory_order_relaxed) + by, std::memory_order_relaxed);
  }

  std::unique_ptr<std::atomic<std::uint32_t>[]> bins_;  ///< kBins + 1 (overflow)
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_ns_{0};
  std::atomic<std::int64_t> max_ns_{0};
};

}  // namespace cranelab
