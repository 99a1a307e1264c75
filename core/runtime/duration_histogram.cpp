#include "runtime/duration_histogram.h"

#include <algorithm>

namespace cranelab {
namespace {
using Bin = std::atomic<std::uint32_t>;

/// Lower edge (us) of the first bin at which the cumulative count reaches `rank`.
double binAtRank(const Bin* bins, std::uint64_t rank) {
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i <= DurationHistogram::kBins; ++i) {
    cumulative += bins[i].load(std::memory_order_relaxed);
    if (cumulative >= rank) return static_cast<double>(i);
  }
  return static_cast<double>(DurationHistogram::kBins);
}
}  // namespace

DurationHistogram::DurationHistogram() : bins_(new Bin[kBins + 1]()) {}

void DurationHistogram::record(std::int64_t duration_ns) {
  const std::int64_t ns = std::max<std::int64_t>(duration_ns, 0);
  const std::size_t bin = std::min<std::size_t>(static_cast<std::size_t>(ns / 1000), kBins);
  Bin& b = bins_[bin];
  b.store(b.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  increment(count_, 1);
  increment(sum_ns_, static_cast<std::uint64_t>(ns));
  if (ns > max_ns_.load(std::memory_order_relaxed)) max_ns_.store(ns, std::memory_order_relaxed);
}

void DurationHistogram::clear() {
  for (std::size_t i = 0; i <= kBins; ++i) bins_[i].store(0, std::memory_order_relaxed);
  count_.store(0, std::memory_order_relaxed);
  sum_ns_.store(0, std::memory_order_relaxed);
  max_ns_.store(0, std::memory_order_relaxed);
}

DurationSummary DurationHistogram::summary() const {
  DurationSummary s;
  for (std::size_t i = 0; i <= kBins; ++i) s.count += bins_[i].load(std::memory_order_relaxed);
  if (s.count == 0) return s;
  // Ranks are ceil(q n), the nearest-rank definition: p99 of 100 samples is the 99th.
  s.p50_us = binAtRank(bins_.get(), (s.count + 1) / 2);
  s.p99_us = binAtRank(bins_.get(), (s.count * 99 + 99) / 100);
  s.max_us = static_cast<double>(max_ns_.load(std::memory_order_relaxed)) / 1000.0;
  const std::uint64_t n = std::max<std::uint64_t>(count_.load(std::memory_order_relaxed), 1);
  s.mean_us = static_cast<double>(sum_ns_.load(std::memory_order_relaxed)) / 1000.0 / n;
  return s;
}

}  // namespace cranelab
