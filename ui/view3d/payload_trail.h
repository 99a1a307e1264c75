#pragma once
// The payload's recent path: world positions over the last `window` seconds of sample time
// (not wall-clock time, so a paused simulation freezes its trail instead of fading it).
#include <deque>

#include <Eigen/Core>

namespace cranelab::ui::view3d {

class PayloadTrail {
 public:
  struct Sample {
    double time_s;
    Eigen::Vector3d position;
  };

  /// Samples closer together than this replace the newest one instead of adding a point, so a
  /// fast producer (a 1 kHz loop) bounds the trail at ~1000 points per second of window.
  static constexpr double kMinSpacing_s = 1e-3;

  explicit PayloadTrail(double window_s = 5.0) : window_s_(window_s) {}

  /// Ignored unless positive and finite.
  void setWindow(double window_s);
  double window() const { return window_s_; }

  /// A sample older than the newest one means that time restarted: the trail starts afresh.
  void append(double time_s, const Eigen::Vector3d& position);
  void clear() { samples_.clear(); }

  const std::deque<Sample>& samples() const { return samples_; }
  /// Age of a sample relative to the newest, as a fraction of the window (0 newest, 1 oldest).
  double ageFraction(const Sample& sample) const;

 private:
  void dropExpired();

  double window_s_;
  std::deque<Sample> samples_;
};

}  // namespace cranelab::ui::view3d
