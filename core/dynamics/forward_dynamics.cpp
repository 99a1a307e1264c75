#include "dynamics/forward_dynamics.h"

#include <Eigen/LU>

#include "dynamics/friction.h"

namespace cranelab {

Vec4 forwardDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd, const Vec2& u_a,
                     bool with_friction) {
  Vec4 rhs = -model.coriolis(q, qd) - model.gravity(q);
  rhs.head<2>() += u_a;
  if (with_friction) rhs -= frictionForces(model.parameters(), qd);
  return model.massMatrix(q).partialPivLu().solve(rhs);
}

}  // namespace cranelab
