#pragma once
// The gaps between consecutive events (the host's commands as the device receives them),
// kept as a histogram of 10 us bins up to 200 ms plus the exact largest gap: the median and
// p99 to 10 us (rounded up) over a run of any length, without storing the gaps or
// allocating.
// docs/serial-protocol.md 7.2: what the host guarantees about its command stream is
// measured with it (tests/bench/link_load_bench.sh).
#include <array>
#include <cstdint>

namespace cranelab::emulator {

class GapHistogram {
 public:
  static constexpr std::uint64_t kBinUs = 10;
  static constexpr int kBins = 20000;  ///< 200 ms; longer gaps land in the last bin

  /// An event at `at_us`: records the gap since the previous one (none for the first).
  void add(std::uint64_t at_us);
  /// The next event starts a new series (a handshake: the gap across it is not the
  /// stream's).
  void restart() { has_last_ = false; }
  std::uint64_t count() const { return count_; }
  /// The upper edge of the bin holding the p-quantile, p in (0, 1]; 0 when empty. A
  /// quantile in the last bin is reported as the largest gap.
  std::uint64_t percentileUs(double p) const;
  std::uint64_t maxUs() const { return max_us_; }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::uint64_t max_us_ = 0;
  std::uint64_t last_us_ = 0;
  bool has_last_ = false;
};

}  // namespace cranelab::emulator
