#include "control/stability.h"

#include <algorithm>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace cranelab {
namespace {

using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat8 = Eigen::Matrix<double, 8, 8>;
/// Up to 8x8 without heap allocation (the GUI calls this on every knob change).
using MatUpTo8 = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;
/// Eigenvalues closer to the imaginary axis than this are not called stable.
constexpr double kStabilityMargin = 1e-9;

/// Right-hand side of the sliding-surface dynamics (eq. 31) for the ISMC state
/// x = [q_u, q_u', int(e_a), e_a]. For SMC the integral block is held at zero.
Vec8 surfaceDynamics(const PlantModel& model, const SlidingGains& g, bool integral, double x_d,
                     const Vec8& x) {
  const Vec2 qu = x.segment<2>(0), qud = x.segment<2>(2), ie = x.segment<2>(4), e = x.segment<2>(6);
  const Vec2 l2 = integral ? g.lambda2 : Vec2::Zero();
  // s = 0 (eq. 27): the actuated velocity is fixed by the surface.
  const Vec2 qad = -g.lambda1.cwiseProduct(e) - l2.cwiseProduct(ie) - g.alpha.cwiseProduct(qud) -
                   g.lambda3.cwiseProduct(qu);
  Vec4 q, qd;
  q << x_d + e[0], e[1], qu;  // theta_d does not enter the dynamics
  qd << qad, qud;
  const Mat4 M = model.massMatrix(q);
  const CraneParameters& p = model.parameters();
  const Vec4 b = model.coriolis(q, qd) + model.gravity(q);
  Vec2 swing_friction(p.viscous_alpha_Nms_per_rad * qud[0], p.viscous_beta_Nms_per_rad * qud[1]);
  // s' = 0 and the unactuated equations of motion, solved together for q''.
  Mat4 lhs;
  lhs << Mat2::Identity(), Mat2(g.alpha.asDiagonal()), M.bottomRows<2>();
  Vec4 rhs;
  rhs << -g.lambda1.cwiseProduct(qad) - l2.cwiseProduct(e) - g.lambda3.cwiseProduct(qud),
      -b.tail<2>() - swing_friction;
  const Vec4 qdd = lhs.partialPivLu().solve(rhs);
  Vec8 f;
  f << qud, qdd.tail<2>(), (integral ? e : Vec2::Zero()), qad;
  return f;
}

/// Central-difference Jacobian of the surface dynamics at the set-point (x = 0).
Mat8 linearise(const PlantModel& model, const SlidingGains& g, bool integral, double x_d) {
  constexpr double kStep = 1e-6;
  Mat8 A;
  for (int j = 0; j < 8; ++j) {
    Vec8 dx = Vec8::Zero();
    dx[j] = kStep;
    A.col(j) = (surfaceDynamics(model, g, integral, x_d, dx) -
                surfaceDynamics(model, g, integral, x_d, -dx)) /
               (2.0 * kStep);
  }
  return A;
}

/// Keep the rows/columns of the states that exist for the controller.
MatUpTo8 reduceToStates(const Mat8& A, bool integral) {
  if (integral) return A;
  const int idx[6] = {0, 1, 2, 3, 6, 7};
  MatUpTo8 R(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) R(i, j) = A(idx[i], idx[j]);
  return R;
}

std::array<ConditionCheck, 4> eq35(const CraneParameters& p, const SlidingGains& g, double x_d) {
  const double L = p.cable_length_m, m2 = p.payload_mass_kg, J2 = p.payload_inertia_kgm2;
  const double Ba = p.viscous_alpha_Nms_per_rad, Bb = p.viscous_beta_Nms_per_rad;
  std::array<ConditionCheck, 4> c;
  c[0] = {"L^2 l1x m2 + Ba + l1x J2 > l3x L m2", L * L * g.lambda1[0] * m2 + Ba + g.lambda1[0] * J2,
          g.lambda3[0] * L * m2};
  c[1] = {"L^2 l1t m2 + Bb + l1t J2 > l3t L m2 xd",
          L * L * g.lambda1[1] * m2 + Bb + g.lambda1[1] * J2, g.lambda3[1] * L * m2 * x_d};
  c[2] = {"L^2 m2 + J2 > alpha_x L m2", L * L * m2 + J2, g.alpha[0] * L * m2};
  c[3] = {"L^2 m2 + J2 > alpha_t L m2 xd", L * L * m2 + J2, g.alpha[1] * L * m2 * x_d};
  for (ConditionCheck& k : c) k.pass = k.lhs > k.rhs;
  return c;
}

}  // namespace

Mat8 linearisedSurfaceDynamics(const PlantModel& model, const SlidingGains& gains,
                               ControllerType type, double x_d_m) {
  return linearise(model, gains, type == ControllerType::kIsmc, x_d_m);
}

StabilityReport analyseStability(const PlantModel& model, const SlidingGains& gains,
                                 ControllerType type, double x_d_m) {
  const bool integral = type == ControllerType::kIsmc;
  StabilityReport rep;
  rep.conditions = eq35(model.parameters(), gains, x_d_m);
  rep.conditions_pass = true;
  for (const ConditionCheck& c : rep.conditions) rep.conditions_pass &= c.pass;

  const MatUpTo8 A = reduceToStates(linearise(model, gains, integral, x_d_m), integral);
  rep.dimension = static_cast<int>(A.rows());
  rep.hurwitz = false;
  rep.max_real_part = std::numeric_limits<double>::quiet_NaN();
  if (!A.allFinite()) return rep;
  Eigen::EigenSolver<MatUpTo8> solver(A, false);
  if (solver.info() != Eigen::Success) return rep;
  rep.max_real_part = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < rep.dimension; ++i) {
    rep.eigenvalues[i] = solver.eigenvalues()[i];
    rep.max_real_part = std::max(rep.max_real_part, rep.eigenvalues[i].real());
  }
  rep.hurwitz = rep.max_real_part < -kStabilityMargin;
  return rep;
}

}  // namespace cranelab
