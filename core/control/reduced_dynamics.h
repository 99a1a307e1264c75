#pragma once
// The reformulated dynamics of eqs. (6)-(11): M partitioned into 2x2 blocks by
// actuated (x, theta) and unactuated (alpha, beta) coordinates, and the reduced
// matrices  M1 = M11 - M12 M22^-1 M21,  M2 = M22 - M21 M11^-1 M12,
//   B1 = B11 - M12 M22^-1 B21,  B2 = B21 - M21 M11^-1 B11,  G1 = -M12 M22^-1 G2.
// B11/B21 hold Coriolis terms (and actuated gravity, zero for this crane) only:
// the nominal model never contains friction.
#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "dynamics/plant_model.h"

namespace cranelab {

struct ReducedDynamics {
  Mat2 M11, M12, M21, M22;
  Vec2 B11, B21, G2;
  Mat2 M11_inv, M22_inv;
  Mat2 M1_bar, M2_bar;
  Vec2 B1_bar, B2_bar, G1;
  bool ok = false;  ///< false when M11 or M22 is singular at this state
};

ReducedDynamics reduceDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd);

/// True when a 2x2 matrix is numerically invertible. Inline: the control law asks five
/// times a step, and the call cost as much as the test.
inline bool isInvertible(const Mat2& m) {
  // The largest |entry| without Eigen's visitor (a tenth of the control law's time). With a
  // NaN entry std::max may pass over it, but the determinant is then NaN and fails the
  // comparison, so the answer is the same as cwiseAbs().maxCoeff()'s.
  const double scale = std::max(std::max(std::abs(m(0, 0)), std::abs(m(1, 0))),
                                std::max(std::abs(m(0, 1)), std::abs(m(1, 1))));
  return std::isfinite(scale) && scale > 0.0 && std::abs(m.determinant()) > 1e-12 * scale * scale;
}

}  // namespace cranelab
