#pragma once
// Accelerations of the plant: q'' = M(q)^-1 (u - C - G - F).
#include "dynamics/plant_model.h"

namespace cranelab {

/// q'' for the applied generalised forces u_a = [F_x, F_theta]. Friction is
/// added when `with_friction` is set. M is solved by LU because the paper's
/// M is not symmetric.
Vec4 forwardDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd, const Vec2& u_a,
                     bool with_friction);

}  // namespace cranelab
