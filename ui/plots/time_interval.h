#pragma once
// A closed time interval [begin, end] in seconds of loop time.
namespace cranelab::ui {

struct TimeInterval {
  double begin = 0.0;
  double end = 0.0;
  double span() const { return end - begin; }
  bool operator==(const TimeInterval&) const = default;
};

}  // namespace cranelab::ui
