#include "plots/signal_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cranelab::ui {
namespace {

struct LevelSpec {
  double bucket_s;
  int capacity;
};
constexpr std::array<LevelSpec, SignalHistory::kLevels> kSpecs{{
    {0.0, 1 << 18},
    {0.004, 1 << 17},
    {0.016, 1 << 17},
    {0.064, 1 << 17},
    {0.256, 1 << 17},
}};

}  // namespace

SignalHistory::SignalHistory()
    : levels_{HistoryLevel(kSpecs[0].bucket_s, kSpecs[0].capacity),
              HistoryLevel(kSpecs[1].bucket_s, kSpecs[1].capacity),
              HistoryLevel(kSpecs[2].bucket_s, kSpecs[2].capacity),
              HistoryLevel(kSpecs[3].bucket_s, kSpecs[3].capacity),
              HistoryLevel(kSpecs[4].bucket_s, kSpecs[4].capacity)} {}

void SignalHistory::append(double t, const std::array<double, kChannelCount>& values, bool fresh) {
  std::array<float, kChannelCount> v;
  for (int c = 0; c < kChannelCount; ++c) v[c] = static_cast<float>(values[c]);
  for (HistoryLevel& level : levels_) level.add(t, v.data(), fresh);
  latest_ = t;
  ++revision_;
}

void SignalHistory::clear() {
  for (HistoryLevel& level : levels_) level.clear();
  latest_ = 0.0;
  ++revision_;
}

double SignalHistory::oldestTime() const {
  double oldest = std::numeric_limits<double>::infinity();
  for (const HistoryLevel& level : levels_)
    if (!level.empty()) oldest = std::min(oldest, level.time(0));
  return std::isfinite(oldest) ? oldest : 0.0;
}

std::vector<LevelSpan> SignalHistory::plan(double t_begin, double t_end, double column_s) const {
  std::vector<LevelSpan> spans;
  if (empty() || !(t_end > t_begin)) return spans;
  // The coarsest level that still gives every pixel column at least one entry.
  int wanted = 0;
  for (int k = 1; k < kLevels; ++k)
    if (levels_[k].bucketSeconds() <= column_s) wanted = k;
  // Newest part first from the wanted level; what it no longer holds from coarser ones.
  double upper = t_end;
  for (int k = wanted; k < kLevels && upper > t_begin; ++k) {
    const HistoryLevel& level = levels_[k];
    if (level.empty()) continue;
    const double oldest = k == kLevels - 1 ? t_begin : std::max(t_begin, level.time(0));
    if (oldest >= upper) continue;
    spans.push_back({k, oldest, upper});
    upper = oldest;
  }
  std::reverse(spans.begin(), spans.end());
  return spans;
}

HistoryReading SignalHistory::readingAt(Channel c, double t, double tolerance_s) const {
  HistoryReading r;
  for (const HistoryLevel& level : levels_) {
    if (level.empty() || level.time(0) > t + tolerance_s) continue;  // coarser: further back
    const int after = level.lowerBound(t);
    int i;
    double distance;
    if (level.bucketSeconds() > 0.0) {  // the bucket that holds t
      i = after < level.size() && level.time(after) == t ? after : std::max(0, after - 1);
      distance = std::max(0.0, t - level.time(i) - level.bucketSeconds());
    } else {  // the nearest sample
      i = after == level.size() ? after - 1 : after;
      if (after > 0 && t - level.time(after - 1) < std::abs(level.time(i) - t)) i = after - 1;
      distance = std::abs(level.time(i) - t);
    }
    if (distance > tolerance_s) return r;
    r.time = level.time(i);
    r.stale = channelInfo(c).measured && level.stale(i);
    r.low = level.low(c, i);
    r.high = level.high(c, i);
    r.valid = r.stale || r.low <= r.high;
    return r;
  }
  return r;
}

std::size_t SignalHistory::storedEntries() const {
  std::size_t n = 0;
  for (const HistoryLevel& level : levels_) n += static_cast<std::size_t>(level.size());
  return n;
}

std::size_t SignalHistory::bytes() const {
  std::size_t n = 0;
  for (const HistoryLevel& level : levels_) n += level.bytes();
  return n;
}

std::size_t SignalHistory::maxBytes() {
  std::size_t n = 0;
  for (const LevelSpec& s : kSpecs) n += HistoryLevel::maxBytes(s.bucket_s > 0.0, s.capacity);
  return n;
}

}  // namespace cranelab::ui
