#pragma once
// What the sliding-mode view draws, without painting (testable on its own): the sliding
// variables s_1, s_2 over a time window, the tracking errors e = q_a − q_d and their rates
// ė = q̇_a − q̇_d per actuated axis, and the controller's ε and λ1 that place the
// boundary layer ±ε and the line ė = −λ1 e. Everything is SI and radians here; the view
// converts to mm and degrees.
#include <cstddef>
#include <deque>
#include <span>
#include <vector>

#include "plots/time_interval.h"
#include "runtime/telemetry_ring.h"

namespace cranelab::ui {

/// A controller as the view sees it. A controller has a sliding variable when its
/// diagnostics are named s_1, s_2 (SMC, ISMC) and its schema has lambda1 and epsilon.
struct SlidingSurfaceParameters {
  ControllerId controller = 0;
  bool has_surface = false;
  double epsilon = 0.0;         ///< boundary layer, one for both rows [m/s | rad/s]; 0 = sgn
  Vec2 lambda1 = Vec2::Zero();  ///< [1/s, 1/s]
};
bool hasSlidingVariable(ControllerId id);
SlidingSurfaceParameters slidingSurfaceParameters(const ControllerSettings& settings);

/// ė on the line s = 0 of one axis' (e, ė) plane, with the swing terms (α q̇_u + λ3 q_u)
/// and ISMC's integral at zero: ė = −λ1 e. Off the crane's rest those terms move the
/// actual surface, so a point in the sliding phase lies on this line only near rest.
inline double slidingLineRate(const SlidingSurfaceParameters& p, int axis, double e) {
  return -p.lambda1[axis] * e;
}

/// One telemetry sample as the view uses it. NaN marks what is not known: s while the
/// controller is not in command (the loop reports 0 then, which is no sliding variable),
/// e and ė while the state is not measured or the reference is not known (a simulation
/// CSV without x_ref).
struct SlidingPoint {
  double t_s = 0.0;
  Vec2 s = Vec2::Zero();
  Vec2 e = Vec2::Zero();
  Vec2 e_dot = Vec2::Zero();
};
SlidingPoint slidingPointOf(const TelemetrySample& sample);

/// The newest window of points, as the live plots hold theirs: appended per drained batch,
/// or replaced whole by the window before a replay's time.
class SlidingModeTrace {
 public:
  static constexpr double kDefaultWindowS = 10.0;
  explicit SlidingModeTrace(double window_s = kDefaultWindowS) : window_s_(window_s) {}

  void setWindowSeconds(double window_s);
  double windowSeconds() const { return window_s_; }
  /// Live. A time going backwards (a new connection restarts the loop's clock) starts
  /// afresh; points older than the window before the newest are dropped.
  void append(std::span<const TelemetrySample> samples);
  /// Replay: the window ending at the last of `samples` (time ascending) replaces the trace.
  void assign(std::span<const TelemetrySample> samples);
  void clear() { points_.clear(); }

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const SlidingPoint& operator[](std::size_t k) const { return points_[k]; }
  const SlidingPoint& newest() const { return points_.back(); }
  /// [newest − window, newest] once the window is full; before, the window from the oldest
  /// point (it fills from the left, as the live plots do); [0, window] when empty.
  TimeInterval timeRange() const;
  /// The controller of the newest sample, or -1 when empty.
  ControllerId controller() const { return controller_; }

  /// The largest |s_i| held (0 when none is known).
  double largestSurface(int axis) const;
  struct PhaseBounds {
    double e_low = 0, e_high = 0, rate_low = 0, rate_high = 0;
    bool any = false;  ///< false: no known (e, ė) in the trace
  };
  PhaseBounds phaseBounds(int axis) const;
  /// Sign changes of s_i between consecutive known values.
  int signChanges(int axis) const;
  /// How often s_i went from above +ε to below −ε or back: the switching term jumping from
  /// one end to the other, i.e. chattering. Unlike signChanges(), noise inside the layer
  /// does not count. For ε = 0 it is signChanges().
  int layerCrossings(int axis, double epsilon) const;

 private:
  void push(const TelemetrySample& sample);
  void dropOld();

  std::deque<SlidingPoint> points_;
  double window_s_;
  ControllerId controller_ = -1;
};

}  // namespace cranelab::ui
