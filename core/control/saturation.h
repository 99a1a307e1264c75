#pragma once
// Boundary-layer saturation of eq. (26); epsilon = 0 means the sign function.
#include <algorithm>

#include "dynamics/friction.h"
#include "dynamics/types.h"

namespace cranelab {

inline double sat(double s, double epsilon) {
  if (epsilon <= 0.0) return sgn(s);
  return std::clamp(s / epsilon, -1.0, 1.0);
}

inline Vec2 sat(const Vec2& s, double epsilon) {
  return {sat(s[0], epsilon), sat(s[1], epsilon)};
}

}  // namespace cranelab
