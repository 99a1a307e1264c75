#include "control/sliding_mode_controller.h"

#include <cmath>

#include <Eigen/LU>

#include "control/reduced_dynamics.h"
#include "control/saturation.h"

namespace cranelab {

ControllerState SlidingModeController::initialState(const CraneState& x0,
                                                    const Reference& r) const {
  ControllerState z;
  if (!usesIntegral() || !config_.reaching_free) return z;
  const Vec2 s0 = surface(x0, r, z);
  for (int i = 0; i < 2; ++i) {
    const double l2 = config_.gains.lambda2[i];
    z.integral_error[i] = l2 > 0.0 ? -s0[i] / l2 : 0.0;  // s(0) = 0 needs l2 > 0
  }
  return z;
}

ControlResult SlidingModeController::compute(const CraneState& x, const Reference& r,
                                             const ControllerState& z) const {
  ControlResult out;
  out.surface = surface(x, r, z);
  const ReducedDynamics d = reduceDynamics(nominal_, x.q, x.qd);
  if (!d.ok) {
    out.status = ControlStatus::kSingularModel;
    return out;
  }
  const SlidingGains& g = config_.gains;
  const Mat2 alpha = g.alpha.asDiagonal();
  const Mat2 M1_inv = d.M1_bar.inverse();
  const Mat2 M2_inv = d.M2_bar.inverse();
  const Mat2 A = M1_inv - alpha * M2_inv * d.M21 * d.M11_inv;
  if (!isInvertible(A)) {
    out.status = ControlStatus::kSingularDecoupling;
    return out;
  }
  const Vec2 e_a = actuated(x.q) - r.position;
  // With a set-point (q_d' = q_d'' = 0) both reference terms vanish exactly.
  Vec2 bracket = M1_inv * (d.B1_bar + d.G1) + alpha * M2_inv * (d.B2_bar + d.G2) -
                 g.lambda1.cwiseProduct(actuated(x.qd) - r.velocity) -
                 g.lambda3.cwiseProduct(unactuated(x.qd)) -
                 g.K.cwiseProduct(sat(out.surface, config_.epsilon));
  if ((r.acceleration.array() != 0.0).any()) bracket += r.acceleration;
  if (usesIntegral()) bracket -= g.lambda2.cwiseProduct(e_a);
  out.force = A.partialPivLu().solve(bracket);
  if (!out.force.allFinite() || !out.surface.allFinite()) {
    out.force.setZero();
    out.status = ControlStatus::kNonFinite;
  }
  return out;
}

}  // namespace cranelab
