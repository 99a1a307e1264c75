#include "view3d/payload_trail.h"

#include <algorithm>
#include <cmath>

namespace cranelab::ui::view3d {

void PayloadTrail::setWindow(double window_s) {
  if (!(window_s > 0.0) || !std::isfinite(window_s)) return;
  window_s_ = window_s;
  dropExpired();
}

void PayloadTrail::append(double time_s, const Eigen::Vector3d& position) {
  if (!samples_.empty() && time_s < samples_.back().time_s) samples_.clear();
  // The newest sample is the trail's moving head: it follows the payload until it is far enough
  // from the point before it to become a point of the trail itself.
  const std::size_t n = samples_.size();
  const bool head_is_movable =
      n >= 2 && samples_[n - 1].time_s - samples_[n - 2].time_s < kMinSpacing_s;
  if (head_is_movable) {
    samples_.back() = {time_s, position};
  } else {
    samples_.push_back({time_s, position});
  }
  dropExpired();
}

double PayloadTrail::ageFraction(const Sample& sample) const {
  if (samples_.empty()) return 0.0;
  return std::clamp((samples_.back().time_s - sample.time_s) / window_s_, 0.0, 1.0);
}

void PayloadTrail::dropExpired() {
  if (samples_.empty()) return;
  const double oldest_kept = samples_.back().time_s - window_s_;
  while (samples_.front().time_s < oldest_kept) samples_.pop_front();
}

}  // namespace cranelab::ui::view3d
