#include "view3d/frame_rate_counter.h"

#include <algorithm>

namespace cranelab::ui::view3d {

namespace {
constexpr auto kWindow = std::chrono::seconds(1);
}

void FrameRateCounter::addFrame(Clock::time_point t) {
  frames_.push_back(t);
  while (frames_.front() <= t - kWindow) frames_.pop_front();
}

double FrameRateCounter::fps(Clock::time_point now) const {
  const auto first_in_window = std::upper_bound(frames_.begin(), frames_.end(), now - kWindow);
  const auto in_window = std::distance(first_in_window, frames_.end());
  return static_cast<double>(in_window) / std::chrono::duration<double>(kWindow).count();
}

}  // namespace cranelab::ui::view3d
