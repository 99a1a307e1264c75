#pragma once
// One resolution of the plot history. Level 0 holds the samples themselves; a coarser
// level holds one entry per time bucket of `bucket_s` seconds: for each channel the
// minimum and maximum of the bucket's samples, so that a spike stays visible however far
// the plot zooms out. Entries live in fixed-size chunks: dropping the oldest entry at
// capacity costs nothing (no compaction, no reallocation), and memory grows a chunk at a
// time up to at most capacity + one chunk. Values are floats: 7 significant digits are
// more than a plot or its readout shows, and they halve the memory of a long run. A
// bucket also keeps, per channel, whether its minimum came before its maximum: drawn at
// the bucket's two ends in that order, a smooth signal stays a smooth line (not a
// staircase that the pixel simplifier would have to keep point by point).
// GUI thread only.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "plots/plot_channels.h"

namespace cranelab::ui {

class HistoryLevel {
 public:
  static constexpr int kChunk = 4096;

  /// bucket_s == 0: every sample is an entry. capacity: entries kept (newest).
  HistoryLevel(double bucket_s, int capacity);

  /// Adds a sample (times ascending). `values` has kChannelCount entries.
  void add(double t, const float* values, bool fresh);
  void clear();

  double bucketSeconds() const { return bucket_s_; }
  int capacity() const { return capacity_; }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }

  /// Time of entry i (0 = oldest): the sample's time, or the first sample's of the bucket.
  double time(int i) const { return chunk(i).t[slot(i)]; }
  /// Smallest and largest value of channel c in entry i. For a measured channel only fresh
  /// samples count; low > high when the entry has none.
  float low(Channel c, int i) const { return chunk(i).low(c)[slot(i)]; }
  float high(Channel c, int i) const { return chunk(i).high(c)[slot(i)]; }
  /// In entry i, channel c's minimum came before its maximum (a bucket's line rises).
  bool lowFirst(Channel c, int i) const {
    const Chunk& k = chunk(i);
    return !k.envelope || (k.order[slot(i)] >> static_cast<int>(c) & 1u);
  }
  /// Time of the last sample in entry i (its time for level 0).
  double endTime(int i) const {
    const Chunk& k = chunk(i);
    return k.envelope ? k.t[slot(i)] + k.span[slot(i)] : k.t[slot(i)];
  }
  /// Entry i holds a sample that is not fresh: its measured channels are not shown.
  bool stale(int i) const { return chunk(i).stale[slot(i)] != 0; }

  /// First entry with time >= t (size() if none).
  int lowerBound(double t) const;
  /// Bytes allocated for entries (the chunks).
  std::size_t bytes() const { return chunks_.size() * chunkBytes(); }
  /// Bytes a level of this kind and capacity can ever allocate.
  static std::size_t maxBytes(bool envelope, int capacity);

 private:
  struct Chunk {
    Chunk(bool envelope);
    std::vector<double> t;
    std::vector<float> values;  ///< [low of each channel][, high of each channel]
    std::vector<std::uint8_t> stale;
    std::vector<std::uint16_t> order;  ///< bit c: channel c's minimum came first
    std::vector<float> span;           ///< last sample's time - first sample's
    bool envelope;
    float* low(Channel c) { return values.data() + static_cast<int>(c) * kChunk; }
    float* high(Channel c) { return envelope ? low(c) + kChannelCount * kChunk : low(c); }
    const float* low(Channel c) const { return values.data() + static_cast<int>(c) * kChunk; }
    const float* high(Channel c) const {
      return envelope ? low(c) + kChannelCount * kChunk : low(c);
    }
  };
  static std::size_t chunkBytes(bool envelope);
  std::size_t chunkBytes() const { return chunkBytes(bucket_s_ > 0.0); }
  const Chunk& chunk(int i) const { return *chunks_[(head_ + i) / kChunk]; }
  int slot(int i) const { return (head_ + i) % kChunk; }
  void pushEntry(double t, const float* values, bool fresh);
  void mergeIntoLast(double t, const float* values, bool fresh);
  void dropOldest();

  double bucket_s_;
  int capacity_;
  int head_ = 0;  ///< slot of the oldest entry in the first chunk
  int size_ = 0;
  std::int64_t open_bucket_ = 0;  ///< bucket number of the newest entry (coarse levels)
  std::deque<std::unique_ptr<Chunk>> chunks_;
};

}  // namespace cranelab::ui
