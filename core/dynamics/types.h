#pragma once
// Fixed-size Eigen types used throughout the core. q = [x, theta, alpha, beta]:
// indices 0..1 are the actuated coordinates q_a, 2..3 the unactuated swing q_u.
#include <Eigen/Core>

namespace cranelab {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat2 = Eigen::Matrix<double, 2, 2>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

/// Generalised coordinate indices.
enum Coord : int { kX = 0, kTheta = 1, kAlpha = 2, kBeta = 3 };

/// Actuated part q_a = [x, theta] of a 4-vector.
inline Vec2 actuated(const Vec4& v) {
  return v.head<2>();
}
/// Unactuated part q_u = [alpha, beta] of a 4-vector.
inline Vec2 unactuated(const Vec4& v) {
  return v.tail<2>();
}

/// Mechanical state of the crane: positions and velocities, SI units and radians.
struct CraneState {
  Vec4 q = Vec4::Zero();
  Vec4 qd = Vec4::Zero();
};

}  // namespace cranelab
