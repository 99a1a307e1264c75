#include "dynamics/friction.h"

namespace cranelab {

Vec4 frictionForces(const CraneParameters& p, const Vec4& qd) {
  Vec4 f;
  f[kX] = p.viscous_x_Ns_per_m * qd[kX] + p.coulomb_x_N * sgn(qd[kX]);
  f[kTheta] = p.viscous_theta_Nms_per_rad * qd[kTheta] + p.coulomb_theta_Nm * sgn(qd[kTheta]);
  f[kAlpha] = p.viscous_alpha_Nms_per_rad * qd[kAlpha];
  f[kBeta] = p.viscous_beta_Nms_per_rad * qd[kBeta];
  return f;
}

}  // namespace cranelab
