#include "gap_histogram.h"

#include <algorithm>
#include <cmath>

namespace cranelab::emulator {

void GapHistogram::add(std::uint64_t at_us) {
  if (has_last_) {
    const std::uint64_t gap = at_us >= last_us_ ? at_us - last_us_ : 0;
    // Bin k holds the gaps in ((k - 1) * 10 us, k * 10 us]: a quantile reported as the
    // bin's upper edge is never below the gaps it stands for, and 1 ms shows as 1000 us.
    const auto bin =
        static_cast<int>(std::min<std::uint64_t>((gap + kBinUs - 1) / kBinUs, kBins - 1));
    ++bins_[bin];
    ++count_;
    max_us_ = std::max(max_us_, gap);
  }
  last_us_ = at_us;
  has_last_ = true;
}

std::uint64_t GapHistogram::percentileUs(double p) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins - 1; ++i) {
    seen += bins_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1))
      return std::min<std::uint64_t>(static_cast<std::uint64_t>(i) * kBinUs, max_us_);
  }
  return max_us_;
}

}  // namespace cranelab::emulator
