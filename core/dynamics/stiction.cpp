#include "dynamics/stiction.h"

#include "dynamics/friction.h"
#include "dynamics/lu4.h"

namespace cranelab {

HeldDynamics heldForwardDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd,
                                 const Vec2& u_a, const StuckAxes& stuck) {
  // Same right-hand side as forwardDynamics; a held axis has q' = 0, so its own
  // friction term is zero there and its holding force is the unknown.
  // terms() and solvePartialPivLu4: the bits of coriolis(), gravity(), massMatrix() and
  // Eigen's partialPivLu().solve(), faster (lu4.h).
  const RigidBodyTerms t = model.terms(q, qd);
  Vec4 rhs = -t.C - t.G;
  rhs.head<2>() += u_a;
  rhs -= frictionForces(model.parameters(), qd);
  const Mat4& M = t.M;
  // Replace each held axis' row of M q'' = rhs by q''_i = 0; the other rows keep their
  // coupling to it, which is what transmits the holding force to the payload.
  Mat4 constrained = M;
  Vec4 constrained_rhs = rhs;
  for (int i = 0; i < 2; ++i) {
    if (!stuck.held[i]) continue;
    constrained.row(i).setZero();
    constrained(i, i) = 1.0;
    constrained_rhs[i] = 0.0;
  }
  HeldDynamics out;
  // Both held (a crane at rest, most of a long run): the same system, whose unit rows
  // solveWithActuatedRowsHeld folds away (lu4.h: the same operations on the other entries).
  out.qdd = stuck.held[0] && stuck.held[1]
                ? solveWithActuatedRowsHeld(constrained.bottomRows<2>(), constrained_rhs.tail<2>())
                : solvePartialPivLu4(constrained, constrained_rhs);
  const Vec4 unbalanced = rhs - M * out.qdd;  // what friction must absorb on each row
  for (int i = 0; i < 2; ++i) out.holding_force[i] = stuck.held[i] ? unbalanced[i] : 0.0;
  return out;
}

Vec4 bothHeldAcceleration(const PlantModel& model, const Vec4& q, const Vec4& qd) {
  const SwingRows r = model.swingRows(q, qd);
  // heldForwardDynamics' constrained system: unit rows (+0 elsewhere, as setZero leaves
  // them) with a +0 right-hand side above the swing rows of M q'' = rhs (lu4.h).
  const Vec2 swing_rhs = -r.C - r.G - frictionForces(model.parameters(), qd).tail<2>();
  return solveWithActuatedRowsHeld(r.M, swing_rhs);
}

double coulombLevel(const CraneParameters& p, int axis) {
  return axis == kX ? p.coulomb_x_N : p.coulomb_theta_Nm;
}

}  // namespace cranelab
