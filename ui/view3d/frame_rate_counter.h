#pragma once
// Rendered frames per second over the last second, from the frames' timestamps.
#include <chrono>
#include <deque>

namespace cranelab::ui::view3d {

class FrameRateCounter {
 public:
  using Clock = std::chrono::steady_clock;

  void addFrame(Clock::time_point t);
  /// Frames in (now − 1 s, now]: it falls to 0 within a second once rendering stops.
  double fps(Clock::time_point now) const;

 private:
  std::deque<Clock::time_point> frames_;
};

}  // namespace cranelab::ui::view3d
