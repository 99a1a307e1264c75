#pragma once
// Collects the telemetry of the current move and computes its metrics on demand. Qt-free;
// GUI thread only.
//
// What belongs to a move (docs/gui.md §10):
// - it starts at beginMove() (Move, or the first Start) and ends at the next beginMove();
// - only samples in the RUNNING state that were measured (TelemetrySample::fresh) count: after
//   a lost link the loop holds q and qd, and those held values are not the crane's motion;
// - when the loop's clock goes back (a new loop after Connect or a simulator switch change)
//   a fresh move to the same target starts, so a Start without Move does not add to the
//   previous loop's move;
// - a push (notePush) freezes the move's metrics at the push; what follows it is reported as
//   a disturbance (MoveMetrics::disturbance).
#include <cstddef>
#include <vector>

#include "analysis/metrics.h"
#include "runtime/telemetry_ring.h"

namespace cranelab::ui {

class MoveTracker {
 public:
  /// A new move starts with the next sample, from the current position to `target`.
  void beginMove(const Vec2& target);
  void add(const std::vector<TelemetrySample>& samples);
  /// The operator pushed the payload. The push acts at the loop's next step, after every
  /// sample added so far (samples still in the ring when the push was sent are counted after
  /// it: the move's metrics end up to one frame early, never late). Ignored before the move's
  /// first sample: the swing is then part of its starting state.
  void notePush();

  bool active() const { return active_; }
  bool hasData() const { return !samples_.empty(); }
  double elapsed() const { return samples_.empty() ? 0.0 : samples_.back().t - samples_.front().t; }
  /// Samples left out because they were not measured (fresh == false) while RUNNING.
  std::size_t staleSamplesSkipped() const { return stale_skipped_; }
  /// Metrics of the move so far (its last second before the first push, or the end, is the
  /// steady-state window).
  MoveMetrics metrics() const;

 private:
  void restartMove();

  bool active_ = false;
  Vec2 target_ = Vec2::Zero();
  Vec2 start_ = Vec2::Zero();
  double t0_ = 0.0;
  bool seen_time_ = false;
  double last_time_s_ = 0.0;  ///< the loop time of the last sample seen, in any state
  std::vector<Sample> samples_;
  std::vector<double> push_times_;  ///< on the move's clock (samples_'s t)
  std::size_t stale_skipped_ = 0;
  static constexpr std::size_t kMaxSamples = 600000;  ///< 10 min at 1 kHz
};

}  // namespace cranelab::ui
