#pragma once
// The whole run's history of the plotted signals, at several resolutions (a pyramid):
//
//   level  resolution          entries kept (at 1 kHz)   memory at most
//   0      every sample        262 144 (4.4 min)         13.3 MB
//   1      4 ms min/max        131 072 (8.7 min)         13.2 MB
//   2      16 ms min/max       131 072 (35 min)          13.2 MB
//   3      64 ms min/max       131 072 (2.3 h)           13.2 MB
//   4      256 ms min/max      131 072 (9.3 h)           13.2 MB
//
// Every sample goes into every level as it arrives (a few compares each), so nothing is
// ever recomputed. A plot reads, for its time range, the coarsest level whose buckets are
// no wider than a pixel column: a 120 s window scans ~2 000 buckets per series instead of
// 120 000 samples, and older parts of a range come from the coarser levels that still hold
// them. Memory stays under maxBytes() (66.2 MB) however long the run (52 MB after 2 h);
// a run longer than 9.3 h loses its oldest part. GUI thread only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "plots/history_level.h"
#include "plots/plot_channels.h"

namespace cranelab::ui {

/// A part of a time range and the level it is read from.
struct LevelSpan {
  int level = 0;
  double from = 0.0;  ///< entries with from <= t < to (the newest span: t <= to)
  double to = 0.0;
};

/// What the history knows about one channel at one time (the cursor readout).
struct HistoryReading {
  bool valid = false;            ///< there is an entry close enough to the time asked
  bool stale = false;            ///< a measured channel without a fresh sample there
  double time = 0.0;             ///< the entry's time
  double low = 0.0, high = 0.0;  ///< equal at full rate; a bucket's range otherwise
};

class SignalHistory {
 public:
  static constexpr int kLevels = 5;

  SignalHistory();

  void append(double t, const std::array<double, kChannelCount>& values, bool fresh = true);
  void clear();

  bool empty() const { return levels_[0].empty(); }
  double latestTime() const { return latest_; }
  /// Oldest time held at any resolution (0 when empty).
  double oldestTime() const;
  /// Changes on every append and clear: a cheap "anything new?" for redraws.
  std::uint64_t revision() const { return revision_; }

  // The full-rate part (the newest samples), e.g. for checks on what was received.
  class ChannelView {
   public:
    ChannelView(const HistoryLevel& l, Channel c) : level_(&l), c_(c) {}
    double operator[](int i) const { return level_->low(c_, i); }

   private:
    const HistoryLevel* level_;
    Channel c_;
  };
  int size() const { return levels_[0].size(); }
  double time(int i) const { return levels_[0].time(i); }
  bool fresh(int i) const { return !levels_[0].stale(i); }
  ChannelView channel(Channel c) const { return ChannelView(levels_[0], c); }

  const HistoryLevel& level(int k) const { return levels_[k]; }
  /// The spans, oldest first, to read [t_begin, t_end] with buckets no wider than
  /// column_s where the history still has them, coarser where it does not.
  std::vector<LevelSpan> plan(double t_begin, double t_end, double column_s) const;
  /// Channel c at time t from the finest level that holds t; not valid when the nearest
  /// entry is more than `tolerance_s` (or one bucket) away.
  HistoryReading readingAt(Channel c, double t, double tolerance_s) const;

  /// Entries stored over all levels, and the bytes allocated for them.
  std::size_t storedEntries() const;
  std::size_t bytes() const;
  /// The bound on bytes(), whatever the run's length.
  static std::size_t maxBytes();

 private:
  std::array<HistoryLevel, kLevels> levels_;
  double latest_ = 0.0;
  std::uint64_t revision_ = 0;
};

}  // namespace cranelab::ui
