#pragma once
// Friction of eq. (1): viscous B q' on all four coordinates, Coulomb mu sgn(q')
// on x and theta. sgn(0) = 0 and there is no smoothing, as in the paper.
#include "dynamics/crane_parameters.h"
#include "dynamics/types.h"

namespace cranelab {

/// Sign with sgn(0) = 0.
inline double sgn(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

Vec4 frictionForces(const CraneParameters& p, const Vec4& qd);

}  // namespace cranelab
