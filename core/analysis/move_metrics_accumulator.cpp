#include "analysis/move_metrics_accumulator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace cranelab {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Entries the window ring starts with: 1 s at 1 ms, so the default run never regrows it.
/// A power of two, and the ring only doubles, so an index wraps with a mask (a division by
/// the size was the latency of every sample).
constexpr std::size_t kInitialWindowEntries = 1024;
static_assert(std::has_single_bit(kInitialWindowEntries));
}  // namespace

MoveMetricsAccumulator::MoveMetricsAccumulator(const Vec2& start, const Vec2& target,
                                               double settle_window_s)
    : window_s_(settle_window_s), threshold_(MoveMetrics{}.swing_threshold_rad) {
  for (int a = 0; a < 2; ++a) {
    Axis& axis = axes_[a];
    axis.start = start[a];
    axis.target = target[a];
    axis.moves = std::abs(target[a] - start[a]) >= (a == kX ? kMinMoveX_m : kMinMoveTheta_rad);
    axis.t10 = axis.t90 = kNaN;
  }
  ring_.resize(kInitialWindowEntries);
}

void MoveMetricsAccumulator::add(const Sample& s) {
  if (count_ == 0) t_first_ = s.t;
  t_last_ = s.t;
  ++count_;
  WindowEntry e{s.t, {}};
  for (int a = 0; a < 2; ++a) {
    Axis& axis = axes_[a];
    const double v = s.x.q[a];
    axis.peak_effort = std::max(axis.peak_effort, std::abs(s.force[a]));
    e.error[a] = std::abs(v - axis.target);
    if (!axis.moves) continue;
    const double p = (v - axis.start) / (axis.target - axis.start);
    axis.max_progress = std::max(axis.max_progress, p);
    if (std::isnan(axis.t10) && p >= 0.1) axis.t10 = s.t;
    if (std::isnan(axis.t90) && p >= 0.9) axis.t90 = s.t;
  }
  addToWindow(e);
  for (int i = 0; i < 2; ++i) {
    Swing& swing = swings_[i];
    const bool above = std::abs(s.x.q[kAlpha + i]) >= threshold_;
    if (!above && swing.last_above) swing.calm_from_t = s.t;
    swing.last_above = above;
    swing.ever_above = swing.ever_above || above;
  }
}

void MoveMetricsAccumulator::addToWindow(const WindowEntry& e) {
  // A sample before t - window can never be within the window of a later end: drop it.
  // computeMetrics keeps those with t >= t_end - window, the same test with t_end.
  while (ring_size_ > 0 && !(ring_[ring_head_].t >= e.t - window_s_)) {
    ring_head_ = wrap(ring_head_ + 1);
    --ring_size_;
  }
  if (ring_size_ == ring_.size()) {  // the window holds more samples than the ring
    std::vector<WindowEntry> grown(2 * ring_.size());
    for (std::size_t i = 0; i < ring_size_; ++i) grown[i] = ring_[wrap(ring_head_ + i)];
    ring_.swap(grown);
    ring_head_ = 0;
  }
  ring_[wrap(ring_head_ + ring_size_)] = e;
  ++ring_size_;
}

AxisMetrics MoveMetricsAccumulator::axisResult(int a) const {
  const Axis& axis = axes_[a];
  AxisMetrics m;
  m.peak_effort = axis.peak_effort;
  m.rise_time_s = axis.moves ? axis.t90 - axis.t10 : kNaN;
  m.overshoot_percent = axis.moves ? std::max(0.0, axis.max_progress - 1.0) * 100.0 : kNaN;
  // Summed oldest first, as computeMetrics sums them.
  double err_sum = 0.0;
  for (std::size_t i = 0; i < ring_size_; ++i) err_sum += ring_[wrap(ring_head_ + i)].error[a];
  m.steady_state_error = ring_size_ > 0 ? err_sum / static_cast<double>(ring_size_) : kNaN;
  return m;
}

double MoveMetricsAccumulator::settleTime(const Swing& s) const {
  if (s.last_above) return kNaN;
  return s.ever_above ? s.calm_from_t - t_first_ : 0.0;
}

MoveMetrics MoveMetricsAccumulator::result() const {
  MoveMetrics m;
  if (count_ == 0) return m;
  m.x = axisResult(kX);
  m.theta = axisResult(kTheta);
  m.alpha_settle_time_s = settleTime(swings_[0]);
  m.beta_settle_time_s = settleTime(swings_[1]);
  m.response_s = t_last_ - t_first_;
  return m;
}

}  // namespace cranelab
