#include "analysis/metrics.h"

#include <algorithm>
#include <cmath>

namespace cranelab {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Progress of the axis towards the target: 0 at the start, 1 at the target.
double progress(double value, double start, double target) {
  return (value - start) / (target - start);
}

double minimumMove(int axis) {
  return axis == kX ? kMinMoveX_m : kMinMoveTheta_rad;
}

AxisMetrics axisMetrics(std::span<const Sample> s, int axis, double start, double target,
                        double window_s) {
  AxisMetrics m;
  const double t_end = s.back().t;
  const bool moves = std::abs(target - start) >= minimumMove(axis);
  double t10 = kNaN, t90 = kNaN, max_progress = 0.0, err_sum = 0.0;
  long err_n = 0;
  for (const Sample& k : s) {
    const double v = k.x.q[axis];
    m.peak_effort = std::max(m.peak_effort, std::abs(k.force[axis]));
    if (k.t >= t_end - window_s) {
      err_sum += std::abs(v - target);
      ++err_n;
    }
    if (!moves) continue;
    const double p = progress(v, start, target);
    max_progress = std::max(max_progress, p);
    if (std::isnan(t10) && p >= 0.1) t10 = k.t;
    if (std::isnan(t90) && p >= 0.9) t90 = k.t;
  }
  m.rise_time_s = moves ? t90 - t10 : kNaN;
  m.overshoot_percent = moves ? std::max(0.0, max_progress - 1.0) * 100.0 : kNaN;
  m.steady_state_error = err_n > 0 ? err_sum / static_cast<double>(err_n) : kNaN;
  return m;
}

/// Index of the first sample of the final stretch below the threshold: 0 if every sample is
/// below it, size() if the last one is still above it.
std::size_t calmFrom(std::span<const Sample> s, int axis, double threshold) {
  for (std::size_t i = s.size(); i > 0; --i) {
    if (std::abs(s[i - 1].x.q[axis]) >= threshold) return i;
  }
  return 0;
}

/// How long after `t_from` the swing settled: 0 if it never exceeded the threshold, NaN if it is
/// still above it at the end.
double settleTime(std::span<const Sample> s, int axis, double threshold, double t_from) {
  const std::size_t i = calmFrom(s, axis, threshold);
  if (i == s.size()) return kNaN;
  return i == 0 ? 0.0 : s[i].t - t_from;
}

double maxError(std::span<const Sample> s, int axis, double target) {
  double e = 0.0;
  for (const Sample& k : s) e = std::max(e, std::abs(k.x.q[axis] - target));
  return e;
}

/// After the push at `t_push`: the samples that follow it.
DisturbanceMetrics disturbanceMetrics(std::span<const Sample> after, double t_push,
                                      const Vec2& target, double threshold) {
  DisturbanceMetrics d;
  d.push_time_s = t_push;
  if (after.empty()) return d;
  d.elapsed_s = after.back().t - t_push;
  d.max_x_error_m = maxError(after, kX, target[0]);
  d.max_theta_error_rad = maxError(after, kTheta, target[1]);
  d.alpha_settle_time_s = settleTime(after, kAlpha, threshold, t_push);
  d.beta_settle_time_s = settleTime(after, kBeta, threshold, t_push);
  return d;
}
}  // namespace

MoveMetrics computeMetrics(std::span<const Sample> samples, const Vec2& start, const Vec2& target,
                           double settle_window_s) {
  MoveMetrics m;
  if (samples.empty()) return m;
  m.x = axisMetrics(samples, kX, start[0], target[0], settle_window_s);
  m.theta = axisMetrics(samples, kTheta, start[1], target[1], settle_window_s);
  const double t0 = samples.front().t;
  m.alpha_settle_time_s = settleTime(samples, kAlpha, m.swing_threshold_rad, t0);
  m.beta_settle_time_s = settleTime(samples, kBeta, m.swing_threshold_rad, t0);
  m.response_s = samples.back().t - t0;
  return m;
}

MoveMetrics computeMetrics(std::span<const Sample> samples, const Vec2& start, const Vec2& target,
                           std::span<const double> push_times_s, double settle_window_s) {
  if (samples.empty()) return computeMetrics(samples, start, target, settle_window_s);
  double first = kNaN, last = kNaN;
  for (double t : push_times_s) {
    if (!(t >= samples.front().t)) continue;  // before the move (or NaN): its starting state
    first = std::isnan(first) ? t : std::min(first, t);
    last = std::isnan(last) ? t : std::max(last, t);
  }
  if (std::isnan(first)) return computeMetrics(samples, start, target, settle_window_s);
  const auto after = [&](double t) {
    return static_cast<std::size_t>(
        std::upper_bound(samples.begin(), samples.end(), t,
                         [](double time, const Sample& s) { return time < s.t; }) -
        samples.begin());
  };
  MoveMetrics m = computeMetrics(samples.first(after(first)), start, target, settle_window_s);
  m.frozen_at_push = true;
  m.disturbance =
      disturbanceMetrics(samples.subspan(after(last)), last, target, m.swing_threshold_rad);
  return m;
}

}  // namespace cranelab
