#pragma once
// Collects the telemetry of the current move (from the last "Move" or start) and
// computes its metrics on demand. GUI thread only.
#include <vector>

#include "analysis/metrics.h"
#include "runtime/telemetry_ring.h"

namespace cranelab::ui {

class MoveTracker {
 public:
  /// A new move starts with the next sample, from the current position to `target`.
  void beginMove(const Vec2& target);
  void add(const std::vector<TelemetrySample>& samples);
  bool active() const { return active_; }
  bool hasData() const { return !samples_.empty(); }
  double elapsed() const { return samples_.empty() ? 0.0 : samples_.back().t - samples_.front().t; }
  /// Metrics of the move so far (its last second is the steady-state window).
  MoveMetrics metrics() const;

 private:
  bool active_ = false;
  Vec2 target_ = Vec2::Zero();
  Vec2 start_ = Vec2::Zero();
  double t0_ = 0.0;
  std::vector<Sample> samples_;
  static constexpr std::size_t kMaxSamples = 600000;  ///< 10 min at 1 kHz
};

}  // namespace cranelab::ui
