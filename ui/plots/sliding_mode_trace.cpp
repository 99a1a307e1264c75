#include "plots/sliding_mode_trace.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "control/controller_registry.h"

namespace cranelab::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool validController(ControllerId id) {
  return id >= 0 && static_cast<std::size_t>(id) < controllerRegistry().size();
}

bool controlling(LoopState state) {
  return state == LoopState::kRunning || state == LoopState::kStopping;
}

}  // namespace

bool hasSlidingVariable(ControllerId id) {
  if (!validController(id)) return false;
  const ControllerInfo& info = controllerInfo(id);
  // The names are the contract (controller.h): only a law that reports s_1, s_2 has them.
  const bool named = info.diagnostics.size() >= 2 && std::strcmp(info.diagnostics[0], "s_1") == 0 &&
                     std::strcmp(info.diagnostics[1], "s_2") == 0;
  return named && parameterOffset(info.parameters, "lambda1") >= 0 &&
         parameterOffset(info.parameters, "epsilon") >= 0;
}

SlidingSurfaceParameters slidingSurfaceParameters(const ControllerSettings& settings) {
  SlidingSurfaceParameters p;
  p.controller = settings.controller;
  p.has_surface = hasSlidingVariable(settings.controller);
  if (!p.has_surface) return p;
  const ParameterSchema schema = controllerInfo(settings.controller).parameters;
  const int l1 = parameterOffset(schema, "lambda1");
  p.lambda1 = Vec2(settings.values[l1], settings.values[l1 + 1]);
  p.epsilon = settings.values[parameterOffset(schema, "epsilon")];
  return p;
}

SlidingPoint slidingPointOf(const TelemetrySample& sample) {
  SlidingPoint p;
  p.t_s = sample.t_s;
  p.s = controlling(sample.state) ? Vec2(sample.diagnostics.head<2>()) : Vec2(kNaN, kNaN);
  if (!sample.fresh) {
    p.e = p.e_dot = Vec2(kNaN, kNaN);
    return p;
  }
  // A missing reference is NaN already (replay of a CSV without x_ref): so are e and ė.
  p.e = actuated(sample.q) - sample.reference;
  p.e_dot = actuated(sample.qd) - sample.reference_velocity;
  return p;
}

void SlidingModeTrace::setWindowSeconds(double window_s) {
  window_s_ = window_s > 0.0 ? window_s : kDefaultWindowS;
  dropOld();
}

void SlidingModeTrace::push(const TelemetrySample& sample) {
  if (!points_.empty() && sample.t_s < points_.back().t_s) points_.clear();  // a new loop
  points_.push_back(slidingPointOf(sample));
  controller_ = sample.controller;
}

void SlidingModeTrace::dropOld() {
  if (points_.empty()) return;
  const double oldest = points_.back().t_s - window_s_;
  while (points_.front().t_s < oldest) points_.pop_front();
}

void SlidingModeTrace::append(std::span<const TelemetrySample> samples) {
  for (const TelemetrySample& s : samples) push(s);
  dropOld();
}

void SlidingModeTrace::assign(std::span<const TelemetrySample> samples) {
  points_.clear();
  controller_ = -1;
  if (samples.empty()) return;
  // Only the window's part is converted: a slider move over an hour's recording stays cheap.
  const double oldest = samples.back().t_s - window_s_;
  const auto first = std::lower_bound(samples.begin(), samples.end(), oldest,
                                      [](const TelemetrySample& s, double t) { return s.t_s < t; });
  for (auto it = first; it != samples.end(); ++it) push(*it);
}

TimeInterval SlidingModeTrace::timeRange() const {
  if (points_.empty()) return {0.0, window_s_};
  const double begin = std::max(points_.front().t_s, points_.back().t_s - window_s_);
  return {begin, begin + window_s_};
}

double SlidingModeTrace::largestSurface(int axis) const {
  double largest = 0.0;
  for (const SlidingPoint& p : points_)
    if (std::isfinite(p.s[axis])) largest = std::max(largest, std::abs(p.s[axis]));
  return largest;
}

SlidingModeTrace::PhaseBounds SlidingModeTrace::phaseBounds(int axis) const {
  PhaseBounds b;
  for (const SlidingPoint& p : points_) {
    const double e = p.e[axis], r = p.e_dot[axis];
    if (!std::isfinite(e) || !std::isfinite(r)) continue;
    if (!b.any) {
      b = {e, e, r, r, true};
      continue;
    }
    b.e_low = std::min(b.e_low, e);
    b.e_high = std::max(b.e_high, e);
    b.rate_low = std::min(b.rate_low, r);
    b.rate_high = std::max(b.rate_high, r);
  }
  return b;
}

int SlidingModeTrace::layerCrossings(int axis, double epsilon) const {
  int crossings = 0, side = 0;
  for (const SlidingPoint& p : points_) {
    const double s = p.s[axis];
    const int now = s > epsilon ? 1 : s < -epsilon ? -1 : side;  // NaN and inside: no change
    if (side != 0 && now != side) ++crossings;
    side = now;
  }
  return crossings;
}

int SlidingModeTrace::signChanges(int axis) const {
  int changes = 0;
  double previous = 0.0;
  for (const SlidingPoint& p : points_) {
    const double s = p.s[axis];
    if (!std::isfinite(s) || s == 0.0) continue;
    if (previous != 0.0 && (s > 0.0) != (previous > 0.0)) ++changes;
    previous = s;
  }
  return changes;
}

}  // namespace cranelab::ui
