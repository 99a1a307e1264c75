#pragma once
// Coulomb friction at rest. Eq. (1)'s mu sgn(q') is set-valued at q' = 0: a resting
// trolley or jib stays at rest while the friction needed to hold it is at most mu.
// Evaluating sgn(0) = 0 inside a fixed-step integrator instead lets any force, however
// small, creep the axis forward (a 0.05 N push moved the trolley 1.2 mm in 20 s against
// mu_x = 0.36 N). This file gives the dynamics with some actuated axes held at rest and
// the friction force that holds them, so the plant can decide stick or slip per step.
#include <array>

#include "dynamics/friction.h"
#include "dynamics/lu4.h"
#include "dynamics/plant_model.h"

namespace cranelab {

/// Which actuated axes (x, theta) static friction holds at rest over a step.
struct StuckAxes {
  std::array<bool, 2> held{false, false};
  bool any() const { return held[0] || held[1]; }
};

struct HeldDynamics {
  Vec4 qdd = Vec4::Zero();            ///< q'' with the held axes' q'' = 0
  Vec2 holding_force = Vec2::Zero();  ///< friction on each held axis (0 if not held)
};

/// q'' with the held axes at rest (their q' must be 0), viscous and sliding Coulomb
/// friction on the others, and the friction force each held axis needs.
HeldDynamics heldForwardDynamics(const PlantModel& model, const Vec4& q, const Vec4& qd,
                                 const Vec2& u_a, const StuckAxes& stuck);

/// heldForwardDynamics(...).qdd with both actuated axes held, from the swing rows only:
/// their rows become q''_x = q''_theta = 0, so neither the input nor M's other rows matter.
/// Bit for bit the same solve (tests/core/rigid_body_terms_test.cpp); the holding forces
/// are not computed (the stages of a held step do not need them). Inline: every RK4 stage
/// of a crane at rest.
inline Vec4 bothHeldAcceleration(const PlantModel& model, const Vec4& q, const Vec4& qd) {
  const SwingRows r = model.swingRows(q, qd);
  // heldForwardDynamics' constrained system: unit rows (+0 elsewhere, as setZero leaves
  // them) with a +0 right-hand side above the swing rows of M q'' = rhs (lu4.h).
  const Vec2 swing_rhs = -r.C - r.G - frictionForces(model.parameters(), qd).tail<2>();
  return solveWithActuatedRowsHeld(r.M, swing_rhs);
}

/// What the stick-slip check needs when it holds both actuated axes (their q' must be 0):
/// heldForwardDynamics' q'' and the magnitudes of its holding forces, bit for bit.
struct BothHeldCheck {
  Vec4 qdd = Vec4::Zero();
  Vec2 holding_magnitude = Vec2::Zero();  ///< |holding_force| of each axis
};

/// heldForwardDynamics(model, q, qd, u_a, both held), as a BothHeldCheck. For the paper model
/// (a crane at rest: every step of most of a long run) from the swing rows alone: neither m11
/// nor M's other rows are evaluated (stiction.cpp says why the bits are the same).
BothHeldCheck bothHeldCheck(const PlantModel& model, const Vec4& q, const Vec4& qd,
                            const Vec2& u_a);

/// Coulomb level mu of an actuated axis (0 = x, 1 = theta).
double coulombLevel(const CraneParameters& p, int axis);

}  // namespace cranelab
