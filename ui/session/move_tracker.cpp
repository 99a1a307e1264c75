#include "session/move_tracker.h"

namespace cranelab::ui {

void MoveTracker::beginMove(const Vec2& target) {
  active_ = true;
  target_ = target;
  samples_.clear();
}

void MoveTracker::add(const std::vector<TelemetrySample>& samples) {
  if (!active_) return;
  for (const TelemetrySample& t : samples) {
    if (t.state != LoopState::kRunning) continue;  // only what the controller drove
    if (samples_.size() >= kMaxSamples) return;
    if (samples_.empty()) {
      start_ = actuated(t.q);
      t0_ = t.t_s;
    }
    Sample s;
    s.t = t.t_s - t0_;  // relative to the move, so settling times read as in the paper
    s.x.q = t.q;
    s.x.qd = t.qd;
    s.force = t.force;
    s.duty = t.duty;
    s.surface = t.surface;
    samples_.push_back(s);
  }
}

MoveMetrics MoveTracker::metrics() const {
  return computeMetrics(samples_, start_, target_);
}

}  // namespace cranelab::ui
