#pragma once
// Step-response metrics of one move (x and theta), the drives' peak effort and
// the swing settling time.
#include <vector>

#include "sim/closed_loop_simulation.h"

namespace cranelab {

struct AxisMetrics {
  double rise_time_s = 0.0;         ///< 10 % -> 90 % of the move; NaN if 90 % is never reached
  double overshoot_percent = 0.0;   ///< beyond the target, as % of the move (0 if none)
  double steady_state_error = 0.0;  ///< mean |e| over the last second (m or rad)
  double peak_effort = 0.0;         ///< max |F| (N or N m)
};

struct MoveMetrics {
  AxisMetrics x, theta;
  /// Time after which |alpha| (|beta|) stays below the threshold; 0 if it never exceeds it,
  /// NaN if it is still above at the end.
  double alpha_settle_time_s = 0.0;
  double beta_settle_time_s = 0.0;
  double swing_threshold_rad = 0.5 * 3.14159265358979323846 / 180.0;
};

/// Metrics of a trajectory sampled at uniform steps (t ascending) for a move
/// from `start` to `target` ([x m, theta rad]).
MoveMetrics computeMetrics(const std::vector<Sample>& samples, const Vec2& start,
                           const Vec2& target, double settle_window_s = 1.0);

}  // namespace cranelab
