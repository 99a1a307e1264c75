#include "analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cranelab {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Progress of the axis towards the target: 0 at the start, 1 at the target.
double progress(double value, double start, double target) {
  return (value - start) / (target - start);
}

AxisMetrics axisMetrics(const std::vector<Sample>& s, int axis, double start, double target,
                        double window_s) {
  AxisMetrics m;
  const double t_end = s.back().t;
  const bool moves = std::abs(target - start) > 1e-12;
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
  m.rise_time_s = moves ? t90 - t10 : 0.0;
  m.overshoot_percent = moves ? std::max(0.0, max_progress - 1.0) * 100.0 : 0.0;
  m.steady_state_error = err_n > 0 ? err_sum / static_cast<double>(err_n) : kNaN;
  return m;
}

double settleTime(const std::vector<Sample>& s, int axis, double threshold) {
  for (auto it = s.rbegin(); it != s.rend(); ++it) {
    if (std::abs(it->x.q[axis]) >= threshold) {
      return it == s.rbegin() ? kNaN : (it - 1)->t;  // first sample of the final calm stretch
    }
  }
  return 0.0;
}
}  // namespace

MoveMetrics computeMetrics(const std::vector<Sample>& samples, const Vec2& start,
                           const Vec2& target, double settle_window_s) {
  MoveMetrics m;
  if (samples.empty()) return m;
  m.x = axisMetrics(samples, kX, start[0], target[0], settle_window_s);
  m.theta = axisMetrics(samples, kTheta, start[1], target[1], settle_window_s);
  m.alpha_settle_time_s = settleTime(samples, kAlpha, m.swing_threshold_rad);
  m.beta_settle_time_s = settleTime(samples, kBeta, m.swing_threshold_rad);
  return m;
}

}  // namespace cranelab
