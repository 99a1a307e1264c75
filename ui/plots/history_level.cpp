#include "plots/history_level.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cranelab::ui {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

HistoryLevel::Chunk::Chunk(bool env)
    : t(kChunk),
      values((env ? 2 : 1) * kChannelCount * kChunk),
      stale(kChunk),
      order(env ? kChunk : 0),
      span(env ? kChunk : 0),
      envelope(env) {}

std::size_t HistoryLevel::chunkBytes(bool envelope) {
  return sizeof(Chunk) +
         kChunk * (sizeof(double) + (envelope ? 2 : 1) * kChannelCount * sizeof(float) + 1 +
                   (envelope ? sizeof(std::uint16_t) + sizeof(float) : 0));
}

std::size_t HistoryLevel::maxBytes(bool envelope, int capacity) {
  return (static_cast<std::size_t>(capacity) / kChunk + 2) * chunkBytes(envelope);
}

HistoryLevel::HistoryLevel(double bucket_s, int capacity)
    : bucket_s_(std::max(0.0, bucket_s)), capacity_(std::max(1, capacity)) {}

void HistoryLevel::clear() {
  chunks_.clear();
  head_ = size_ = 0;
}

void HistoryLevel::add(double t, const float* values, bool fresh) {
  if (bucket_s_ <= 0.0) {
    pushEntry(t, values, fresh);
    return;
  }
  const auto bucket = static_cast<std::int64_t>(std::floor(t / bucket_s_));
  if (size_ > 0 && bucket == open_bucket_) {
    mergeIntoLast(t, values, fresh);
    return;
  }
  open_bucket_ = bucket;
  pushEntry(t, values, fresh);
}

void HistoryLevel::pushEntry(double t, const float* values, bool fresh) {
  if (size_ == capacity_) dropOldest();
  const int end = head_ + size_;
  if (end == static_cast<int>(chunks_.size()) * kChunk)
    chunks_.push_back(std::make_unique<Chunk>(bucket_s_ > 0.0));
  Chunk& c = *chunks_[end / kChunk];
  const int s = end % kChunk;
  c.t[s] = t;
  c.stale[s] = fresh ? 0 : 1;
  ++size_;
  if (!c.envelope) {
    for (int k = 0; k < kChannelCount; ++k) c.low(static_cast<Channel>(k))[s] = values[k];
    return;
  }
  for (int k = 0; k < kChannelCount; ++k) {
    const auto ch = static_cast<Channel>(k);
    c.low(ch)[s] = kInf;
    c.high(ch)[s] = -kInf;
  }
  c.order[s] = 0xFFFF;
  c.span[s] = 0.0f;
  mergeIntoLast(t, values, fresh);
}

void HistoryLevel::mergeIntoLast(double t, const float* values, bool fresh) {
  const int last = head_ + size_ - 1;
  Chunk& c = *chunks_[last / kChunk];
  const int s = last % kChunk;
  if (!fresh) c.stale[s] = 1;
  c.span[s] = static_cast<float>(t - c.t[s]);
  for (int k = 0; k < kChannelCount; ++k) {
    if (!fresh && kChannelInfo[k].measured) continue;  // a held value is no measurement
    const auto ch = static_cast<Channel>(k);
    const float v = values[k];
    // Written so that NaN changes nothing. A new extreme is the latest of the two.
    const std::uint16_t bit = 1u << k;
    if (v < c.low(ch)[s]) {
      c.low(ch)[s] = v;
      c.order[s] &= static_cast<std::uint16_t>(~bit);
    }
    if (v > c.high(ch)[s]) {
      c.high(ch)[s] = v;
      c.order[s] |= bit;
    }
  }
}

void HistoryLevel::dropOldest() {
  ++head_;
  --size_;
  if (head_ == kChunk) {
    chunks_.pop_front();
    head_ = 0;
  }
}

int HistoryLevel::lowerBound(double t) const {
  int lo = 0, hi = size_;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (time(mid) < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace cranelab::ui
