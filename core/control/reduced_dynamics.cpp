#include "control/reduced_dynamics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace cranelab {

ReducedDynamics reduceDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd) {
  // One evaluation of M, C and G (the same bits as massMatrix(), coriolis(), gravity()).
  const RigidBodyTerms t = model.terms(q, qd);
  const Mat4& M = t.M;
  const Vec4 b = t.C + t.G;
  ReducedDynamics r;
  r.M11 = M.topLeftCorner<2, 2>();
  r.M12 = M.topRightCorner<2, 2>();
  r.M21 = M.bottomLeftCorner<2, 2>();
  r.M22 = M.bottomRightCorner<2, 2>();
  r.G2 = t.G.tail<2>();
  r.B11 = b.head<2>();  // actuated gravity (zero here) folded into B11
  r.B21 = b.tail<2>() - r.G2;
  r.ok = isInvertible(r.M11) && isInvertible(r.M22);
  if (!r.ok) return r;
  r.M11_inv = r.M11.inverse();
  r.M22_inv = r.M22.inverse();
  r.M1_bar = r.M11 - r.M12 * r.M22_inv * r.M21;
  r.M2_bar = r.M22 - r.M21 * r.M11_inv * r.M12;
  r.B1_bar = r.B11 - r.M12 * r.M22_inv * r.B21;
  r.B2_bar = r.B21 - r.M21 * r.M11_inv * r.B11;
  r.G1 = -r.M12 * r.M22_inv * r.G2;
  r.ok = isInvertible(r.M1_bar) && isInvertible(r.M2_bar);
  return r;
}

}  // namespace cranelab
