#pragma once
// computeMetrics() (metrics.h) for a move without pushes, fed one sample at a time: a run
// of any length is measured without keeping it (`cranelab simulate` does not store its
// 300 000 samples). Only the last settle window's tracking errors are kept, in a ring that
// stops growing once the window is full. The result is bit for bit computeMetrics(): the
// same comparisons and sums, in the same order (tests/core/move_metrics_accumulator_test).
#include <cstddef>
#include <vector>

#include "analysis/metrics.h"

namespace cranelab {

class MoveMetricsAccumulator {
 public:
  /// A move from `start` to `target` ([x m, theta rad]); the steady-state error is the mean
  /// over the last `settle_window_s` of the samples added.
  MoveMetricsAccumulator(const Vec2& start, const Vec2& target, double settle_window_s = 1.0);

  /// The next sample (t ascending).
  void add(const Sample& s);
  /// computeMetrics(all samples added, start, target, settle_window_s).
  MoveMetrics result() const;

 private:
  /// Rise and overshoot bookkeeping of one actuated axis (axisMetrics in metrics.cpp).
  struct Axis {
    double start = 0.0, target = 0.0;
    bool moves = false;
    double t10, t90, max_progress = 0.0, peak_effort = 0.0;
  };
  /// The final calm stretch of one swing angle (calmFrom/settleTime in metrics.cpp).
  struct Swing {
    bool ever_above = false, last_above = false;
    double calm_from_t = 0.0;  ///< t of the first sample after the latest one above
  };
  /// |x - x_d| and |theta - theta_d| of a sample that may fall in the final window.
  struct WindowEntry {
    double t, error[2];
  };

  void addToWindow(const WindowEntry& e);
  /// An index into the ring, modulo its size (a power of two).
  std::size_t wrap(std::size_t i) const { return i & (ring_.size() - 1); }
  AxisMetrics axisResult(int axis) const;
  double settleTime(const Swing& s) const;

  Axis axes_[2];
  Swing swings_[2];
  double window_s_, threshold_;
  double t_first_ = 0.0, t_last_ = 0.0;
  std::size_t count_ = 0;
  std::vector<WindowEntry> ring_;  ///< capacity grows by doubling until the window fits
  std::size_t ring_head_ = 0, ring_size_ = 0;
};

}  // namespace cranelab
