#include "dynamics/stiction.h"

#include <cmath>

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

namespace {

/// Every factor the paper model's actuated rows multiply is below 2^100 in magnitude: then
/// each of their products (at most six factors, constants included) is finite, and so are
/// m00 = m1 + m2, m11 (its cosines are in [-1, 1]) and the Coulomb and viscous terms.
bool moderatePaperState(const CraneParameters& p, const Vec4& q, const Vec4& qd) {
  constexpr double kBound = 0x1p100;
  const double values[] = {q[kX],
                           q[kAlpha],
                           q[kBeta],
                           qd[kAlpha],
                           p.trolley_mass_kg,
                           p.payload_mass_kg,
                           p.cable_length_m,
                           p.jib_inertia_kgm2,
                           p.viscous_x_Ns_per_m,
                           p.viscous_theta_Nms_per_rad,
                           p.coulomb_x_N,
                           p.coulomb_theta_Nm};
  bool moderate = true;
  for (const double v : values) moderate = moderate && std::abs(v) < kBound;  // NaN: false
  return moderate;
}

}  // namespace

BothHeldCheck bothHeldCheck(const PlantModel& model, const Vec4& q, const Vec4& qd,
                            const Vec2& u_a) {
  // The paper model, both axes at rest (q'_x = q'_theta = 0): heldForwardDynamics computes
  // rhs = -C - G + [u; 0] - F and the holding forces rhs - M q'' on rows 0 and 1, where
  //  - q'' = (+0, +0, q''_alpha, q''_beta), finite (solveHeldPaperPattern's result; it is
  //    bothHeldAcceleration's, the same solve of the same swing rows);
  //  - C0 = +0 and G0 = G1 = +0 as written; C1 = +-0 and F0 = F1 = +-0, products of finite
  //    factors with q'_x = q'_theta = 0 (moderatePaperState);
  //  - rows 0 and 1 of M are (m00, +0, +0, +0) and (+0, m11, +0, m13) with m00, m11 finite.
  // So rhs0 = u0 - (+-0), rhs1 = u1 + (zeros), (M q'')_0 is a sum of zeros and (M q'')_1 is
  // m13 q''_beta plus zeros, which is m13 q''_beta exactly when that is not 0 (x + (+-0) = x
  // for x != 0). Hence |holding_0| = |u0| and |holding_1| = |u1 - m13 q''_beta|: those values
  // when nothing is 0, and where a 0 decides only a sign, the magnitudes still agree (for
  // u1 = +-0 both are |m13 q''_beta|; for m13 q''_beta = +-0 both are |u1|). Non-finite u
  // gives the same inf or NaN on both sides. m13 = m31 (paper_model.cpp: one expression).
  if (model.kind() == ModelKind::kPaper && moderatePaperState(model.parameters(), q, qd)) {
    const SwingRows r = model.swingRows(q, qd);
    const Vec2 swing_rhs = -r.C - r.G - frictionForces(model.parameters(), qd).tail<2>();
    BothHeldCheck out;
    if (detail::hasPaperSwingPattern(r.M) &&
        detail::solveHeldPaperPattern(r.M(0, 0), r.M(0, 2), r.M(1, 1), r.M(1, 3), swing_rhs[0],
                                      swing_rhs[1], &out.qdd)) {
      const double m13 = r.M(1, 1);
      out.holding_magnitude = Vec2(std::abs(u_a[0]), std::abs(u_a[1] - m13 * out.qdd[kBeta]));
      return out;
    }
  }
  const HeldDynamics held = heldForwardDynamics(model, q, qd, u_a, StuckAxes{{true, true}});
  return {held.qdd, held.holding_force.cwiseAbs()};
}

double coulombLevel(const CraneParameters& p, int axis) {
  return axis == kX ? p.coulomb_x_N : p.coulomb_theta_Nm;
}

}  // namespace cranelab
