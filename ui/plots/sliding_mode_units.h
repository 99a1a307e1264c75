#pragma once
// The sliding-mode view's units at the screen, per actuated axis: the trolley in mm (its
// errors near the target are millimetres), the jib in degrees. Inside, SI and radians.
#include <numbers>

namespace cranelab::ui {

struct SlidingAxisUnits {
  const char* name;      ///< the axis, e.g. "x"
  double scale;          ///< SI -> shown: m -> mm, rad -> deg (for e, ė and s alike)
  const char* unit;      ///< of e, e.g. "mm"
  const char* rate;      ///< of ė and s, e.g. "mm/s"
  double min_e_span;     ///< a flat e is shown on at least this span (shown units)
  double min_rate_span;  ///< likewise ė and s
};

inline constexpr SlidingAxisUnits kSlidingAxisUnits[2] = {
    {"x", 1000.0, "mm", "mm/s", 2.0, 10.0},
    {"θ", 180.0 / std::numbers::pi, "°", "°/s", 1.0, 5.0},
};

}  // namespace cranelab::ui
