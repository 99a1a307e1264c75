#include "control/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "control/reduced_dynamics.h"
#include "dynamics/actuator.h"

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
          g.lambda3[0] * L * m2, false, "L²·m₂·λ1x + Bα + λ1x·J₂ > λ3x·L·m₂"};
  c[1] = {"L^2 l1t m2 + Bb + l1t J2 > l3t L m2 xd",
          L * L * g.lambda1[1] * m2 + Bb + g.lambda1[1] * J2, g.lambda3[1] * L * m2 * x_d, false,
          "L²·m₂·λ1θ + Bβ + λ1θ·J₂ > λ3θ·L·m₂·x_d"};
  c[2] = {"L^2 m2 + J2 > alpha_x L m2", L * L * m2 + J2, g.alpha[0] * L * m2, false,
          "L²·m₂ + J₂ > αx·L·m₂"};
  c[3] = {"L^2 m2 + J2 > alpha_t L m2 xd", L * L * m2 + J2, g.alpha[1] * L * m2 * x_d, false,
          "L²·m₂ + J₂ > αθ·L·m₂·x_d"};
  for (ConditionCheck& k : c) k.pass = k.lhs > k.rhs;
  return c;
}

// ---- The continuous closed loop inside the boundary layer ----------------------------

using Vec10 = Eigen::Matrix<double, 10, 1>;
using Mat10 = Eigen::Matrix<double, 10, 10>;
using MatUpTo10 = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 10, 10>;

/// Target of the closed loop: the set-point at rest, swing zero.
Vec4 targetPositions(const Vec2& setpoint) {
  Vec4 q;
  q << setpoint, 0.0, 0.0;
  return q;
}

/// Viscous friction of the plant; Coulomb friction is left out (a dead band at rest).
Vec4 viscousFriction(const CraneParameters& p, const Vec4& qd) {
  return Vec4(p.viscous_x_Ns_per_m * qd[kX], p.viscous_theta_Nms_per_rad * qd[kTheta],
              p.viscous_alpha_Nms_per_rad * qd[kAlpha], p.viscous_beta_Nms_per_rad * qd[kBeta]);
}

/// q'' of the plant (the nominal model plus its viscous friction) under the force u_a.
Vec4 plantAcceleration(const PlantModel& model, const Vec4& q, const Vec4& qd, const Vec2& u_a) {
  Vec4 rhs = -model.coriolis(q, qd) - model.gravity(q) - viscousFriction(model.parameters(), qd);
  rhs.head<2>() += u_a;
  return model.massMatrix(q).partialPivLu().solve(rhs);
}

/// d/dt [q - q_target, q', int(e_a)] of plant + controller with exact, continuous feedback.
Vec10 closedLoopField(const PlantModel& model, const SlidingModeController& law,
                      const Vec2& setpoint, const Vec10& x) {
  CraneState state;
  state.q = targetPositions(setpoint) + x.head<4>();
  state.qd = x.segment<4>(4);
  ControllerState z;
  z.integral_error = x.tail<2>();
  const ControlResult u = law.compute(state, setpoint, z);
  Vec10 f;
  f << state.qd, plantAcceleration(model, state.q, state.qd, u.force),
      SlidingModeController::stateRate(state, setpoint);
  return f;
}

/// Finite-difference step: small enough to stay deep inside the layer (|s| << eps).
double differenceStep(double epsilon) {
  return std::min(1e-6, 1e-4 * epsilon);
}

template <typename Matrix, typename Field>
Matrix centralDifferences(const Field& f, double step) {
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1>;
  Matrix J;
  for (int j = 0; j < J.cols(); ++j) {
    Vector dx = Vector::Zero();
    dx[j] = step;
    J.col(j) = (f(dx) - f(-dx)) / (2.0 * step);
  }
  return J;
}

template <typename Solver, typename Matrix, std::size_t N>
double eigenvaluesOf(const Matrix& A, std::array<std::complex<double>, N>* out) {
  if (!A.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  Solver solver(A, false);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  double max_re = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < A.rows(); ++i) {
    (*out)[i] = solver.eigenvalues()[i];
    max_re = std::max(max_re, (*out)[i].real());
  }
  return max_re;
}

ClosedLoopReport closedLoopReport(const PlantModel& model, const ControllerConfig& c,
                                  const Vec2& setpoint) {
  ClosedLoopReport rep;
  rep.applicable = c.epsilon > 0.0;
  const bool integral = c.type == ControllerType::kIsmc;
  rep.dimension = integral ? 10 : 8;
  if (!rep.applicable) return rep;
  const MatUpTo10 A =
      linearisedClosedLoop(model, c, setpoint).topLeftCorner(rep.dimension, rep.dimension);
  rep.max_real_part = eigenvaluesOf<Eigen::EigenSolver<MatUpTo10>>(A, &rep.eigenvalues);
  rep.hurwitz = rep.max_real_part < -kStabilityMargin;  // false for NaN
  return rep;
}

// ---- Holding the layer: the sampled loop ---------------------------------------------

using Vec18 = Eigen::Matrix<double, 18, 1>;
using Mat18 = Eigen::Matrix<double, 18, 18>;
using MatUpTo18 = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 18, 18>;

/// Gains of the alpha-beta observer (runtime/state_estimator.h): a = 1 - p^2, b = (1 - p)^2.
struct ObserverGains {
  double a = 1.0, b_over_T = 0.0;
  bool exact = true;  ///< no estimator: the velocity is the true one
};

ObserverGains observerGains(const SampledLoopSpec& spec, int axis) {
  const double fc = spec.estimator_bandwidth_hz[axis], T = spec.period_s;
  if (fc <= 0.0) return {};
  const double p = std::exp(-2.0 * M_PI * fc * T);
  return {1.0 - p * p, (1.0 - p) * (1.0 - p) / T, false};
}

/// Everything one step of the sampled loop needs, fixed for one analysis.
struct SampledLoop {
  const PlantModel& model;
  const SlidingModeController& law;
  Vec2 setpoint;
  double T;
  std::array<ObserverGains, 4> observer;
  Vec2 back_emf;  ///< b of eqs. (2)-(3): the drives' back-EMF, compensated with v^
};

/// One period of the real loop, as deviations from the target at rest:
/// y = [q - q_t, q', observer position - q_t, observer velocity v^, int(e_a)] at t_n,
/// before the frame is read. The frame (exact positions) updates the observer, the
/// integral advances by T e_a, the controller computes the force from [q, v^], the
/// drive compensates its back-EMF with v^ (duty held over the period), and the plant
/// moves over the period under that held duty (one RK4 step, as the simulator).
Vec18 sampledStep(const SampledLoop& loop, const Vec18& y) {
  const Vec4 q_t = targetPositions(loop.setpoint);
  const double T = loop.T;
  Vec4 q = q_t + y.segment<4>(0), qd = y.segment<4>(4);
  Vec4 position = q_t + y.segment<4>(8), velocity = y.segment<4>(12);
  for (int i = 0; i < 4; ++i) {
    const ObserverGains& g = loop.observer[i];
    if (g.exact) {
      position[i] = q[i];
      velocity[i] = qd[i];
      continue;
    }
    const double predicted = position[i] + T * velocity[i];
    const double residual = q[i] - predicted;
    position[i] = predicted + g.a * residual;
    velocity[i] += g.b_over_T * residual;
  }
  ControllerState z;
  z.integral_error = y.segment<2>(16) + T * (actuated(q) - loop.setpoint);
  CraneState estimate;
  estimate.q = q;
  estimate.qd = velocity;
  const Vec2 demand = loop.law.compute(estimate, loop.setpoint, z).force;
  // duty = (u + b v^) / a, force = a duty - b q': the drive adds b (v^ - q') to the demand.
  auto force = [&](const Vec4& v) -> Vec2 {
    return demand + loop.back_emf.cwiseProduct(actuated(velocity) - actuated(v));
  };
  auto acc = [&](const Vec4& qq, const Vec4& vv) {
    return plantAcceleration(loop.model, qq, vv, force(vv));
  };
  const Vec4 k1v = acc(q, qd);
  const Vec4 k2q = qd + 0.5 * T * k1v;
  const Vec4 k2v = acc(q + 0.5 * T * qd, k2q);
  const Vec4 k3q = qd + 0.5 * T * k2v;
  const Vec4 k3v = acc(q + 0.5 * T * k2q, k3q);
  const Vec4 k4q = qd + T * k3v;
  const Vec4 k4v = acc(q + T * k3q, k4q);
  Vec18 next;
  next << q + T / 6.0 * (qd + 2.0 * k2q + 2.0 * k3q + k4q) - q_t,
      qd + T / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v), position - q_t, velocity,
      z.integral_error;
  return next;
}

/// What the controller's velocity estimate of one axis does per unit of acceleration held
/// over each period: the plant's ZOH double integrator T^2 (z + 1) / (2 (z - 1)^2) seen
/// through the observer's y -> v^ filter, or T / (z - 1) with exact velocities.
std::complex<double> seenVelocityPerAcceleration(const ObserverGains& g, double T,
                                                 std::complex<double> z) {
  if (g.exact) return T / (z - 1.0);
  // Observer y -> v^ (runtime/state_estimator.h), with u = 1/z:
  //   v^/y = (b/T)(1 - u) / ((1 - u)(1 - (1 - a) u) + b u).
  const std::complex<double> u = 1.0 / z;
  const double b = g.b_over_T * T;
  const std::complex<double> filter =
      g.b_over_T * (1.0 - u) / ((1.0 - u) * (1.0 - (1.0 - g.a) * u) + b * u);
  return filter * T * T * (z + 1.0) / (2.0 * (z - 1.0) * (z - 1.0));
}

/// Per unit reaching gain, the open loop of one axis at frequency w. Per unit of held
/// acceleration a of the actuated axis: the true velocity V = T/(z - 1), the estimates
/// W_a, W_u; at high frequency v_u = -r v_a, so s = (1 - c) v_a with c = alpha r, and
/// s^ = W_a - c W_u. The controller asks for s' = -k s^; the plant's viscous friction and
/// the drive's back-EMF, compensated with v^, add a = -d_B V - d_b (V - W_a) (taken as held
/// over the period too). So 1 + k P + D = 0 with P = (W_a - c W_u) / (1 - c) and
/// D = (d_B + d_b) V - d_b W_a: this returns P / (1 + D).
std::complex<double> reachingOpenLoop(const std::array<ObserverGains, 4>& obs, double T,
                                      const ReachingAxis& ax, double w) {
  const std::complex<double> z = std::polar(1.0, w * T);
  const std::complex<double> wa = seenVelocityPerAcceleration(obs[ax.axis], T, z);
  const std::complex<double> wu = seenVelocityPerAcceleration(obs[ax.axis + 2], T, z);
  const std::complex<double> v = T / (z - 1.0);
  const double c = ax.swing_share, dB = ax.viscous_per_s, db = ax.back_emf_per_s;
  return (wa - c * wu) / (1.0 - c) / (1.0 + (dB + db) * v - db * wa);
}

/// The largest velocity estimate a single count step of size `count` produces.
double countVelocityPeak(const ObserverGains& g, double T, double count) {
  if (g.exact || count <= 0.0) return 0.0;
  double position = 0.0, velocity = 0.0, peak = 0.0;
  for (int n = 0; n < 5000; ++n) {  // both poles at p < 1: decayed long before
    const double residual = count - (position + T * velocity);
    position += T * velocity + g.a * residual;
    velocity += g.b_over_T * residual;
    peak = std::max(peak, std::abs(velocity));
    if (n > 10 && std::abs(velocity) < 1e-6 * peak) break;
  }
  return peak;
}

/// Largest force step [x, theta] one encoder count causes inside the layer (see the header):
/// the count moves s^ by its velocity pulse plus its position weight (an upper bound: the
/// two do not peak together); the switching term follows by K min(ds/eps, 1), the force by
/// A^-1 of that. Also the smallest eps for which that step stays within the drive's limit.
void countForces(const SampledLoop& loop, const ControllerConfig& c, const SampledLoopSpec& spec,
                 const Mat2& A_inv, std::array<AxisLayerCheck, 2>* axes) {
  const SlidingGains& g = c.gains;
  for (int enc = 0; enc < 4; ++enc) {
    const double count = spec.encoder_count[enc];
    if (count <= 0.0) continue;
    const int row = enc % 2;  // x and alpha act on s_x, theta and beta on s_theta
    const double share = enc < 2 ? 1.0 : g.alpha[row];
    const double weight = enc < 2 ? g.lambda1[row] : g.lambda3[row];
    const double ds = share * countVelocityPeak(loop.observer[enc], loop.T, count) + weight * count;
    const double fraction = c.epsilon > 0.0 ? std::min(ds / c.epsilon, 1.0) : 1.0;
    for (int i = 0; i < 2; ++i) {
      AxisLayerCheck& ax = (*axes)[i];
      const double full_step = std::abs(A_inv(i, row)) * g.K[row];  // sat from 0 to 1
      if (full_step * fraction > ax.count_force) {
        ax.count_force = full_step * fraction;
        ax.count_encoder = enc;
      }
      if (full_step > ax.drive_limit)
        ax.count_min_epsilon = std::max(ax.count_min_epsilon, ds * full_step / ax.drive_limit);
    }
  }
}

LayerHoldReport layerHoldReport(const PlantModel& model, const SlidingModeController& law,
                                const Vec2& setpoint, const SampledLoopSpec& spec) {
  const ControllerConfig& c = law.config();
  LayerHoldReport rep;
  rep.applicable = c.epsilon > 0.0;
  const Actuators drives(model.parameters());
  const SampledLoop loop{model,
                         law,
                         setpoint,
                         spec.period_s,
                         {observerGains(spec, 0), observerGains(spec, 1), observerGains(spec, 2),
                          observerGains(spec, 3)},
                         Vec2(drives.x().back_emf_damping, drives.theta().back_emf_damping)};
  rep.axis[0].drive_limit = drives.x().force_per_duty;
  rep.axis[1].drive_limit = drives.theta().force_per_duty;

  // The decoupling matrix A and the high-frequency swing share c at the target.
  const ReducedDynamics r = reduceDynamics(model, targetPositions(setpoint), Vec4::Zero());
  const Mat2 alpha = c.gains.alpha.asDiagonal();
  const Mat2 A = r.ok ? Mat2(r.M1_bar.inverse() - alpha * r.M2_bar.inverse() * r.M21 * r.M11_inv)
                      : Mat2::Zero();
  if (!r.ok || !isInvertible(A)) return rep;           // the law itself fails here: nothing holds
  const Mat2 swing_share = alpha * r.M22_inv * r.M21;  // q_u'' = -M22^-1 M21 q_a'' (fast)
  const CraneParameters& p = model.parameters();
  const Vec2 viscous(p.viscous_x_Ns_per_m, p.viscous_theta_Nms_per_rad);
  countForces(loop, c, spec, A.inverse(), &rep.axis);

  bool axes_ok = true;
  for (int i = 0; i < 2; ++i) {
    AxisLayerCheck& ax = rep.axis[i];
    // Per unit force, s' changes by A_ii, and s = (1 - c) v_a: the damping in s per unit
    // velocity is A_ii B / (1 - c).
    const double per_force = A(i, i) / (1.0 - swing_share(i, i));
    const ReachingAxis reach{i, swing_share(i, i), per_force * viscous[i],
                             per_force * loop.back_emf[i]};
    ax.critical_gain_per_s = reachingCriticalGain(spec, reach);
    ax.min_epsilon = kRequiredGainMargin * c.gains.K[i] / ax.critical_gain_per_s;
    ax.count_ok = ax.count_force <= ax.drive_limit;
    if (rep.applicable) {
      ax.gain_per_s = c.gains.K[i] / c.epsilon;
      ax.gain_margin = ax.gain_per_s > 0.0 ? ax.critical_gain_per_s / ax.gain_per_s
                                           : std::numeric_limits<double>::infinity();
      ax.margin_ok = ax.gain_margin >= kRequiredGainMargin;
    } else {  // sign: a relay, it chatters by design; only its amplitude is checked
      ax.gain_per_s = std::numeric_limits<double>::infinity();
      ax.gain_margin = 0.0;
      ax.margin_ok = true;
    }
    axes_ok = axes_ok && ax.margin_ok && ax.count_ok;
  }
  if (!rep.applicable) {
    rep.holds = axes_ok;
    return rep;
  }

  const bool integral = c.type == ControllerType::kIsmc;
  const int n = integral ? 18 : 16;
  const Mat18 J = centralDifferences<Mat18>([&](const Vec18& y) { return sampledStep(loop, y); },
                                            differenceStep(c.epsilon));
  const MatUpTo18 Jn = J.topLeftCorner(n, n);
  rep.spectral_radius = std::numeric_limits<double>::quiet_NaN();
  if (Jn.allFinite()) {
    Eigen::EigenSolver<MatUpTo18> solver(Jn, false);
    if (solver.info() == Eigen::Success)
      rep.spectral_radius = solver.eigenvalues().cwiseAbs().maxCoeff();
  }
  rep.growth_rate_per_s = std::log(rep.spectral_radius) / spec.period_s;
  rep.sampled_stable = rep.spectral_radius < 1.0;  // false for NaN
  rep.holds = rep.sampled_stable && axes_ok;
  return rep;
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
  rep.max_real_part = eigenvaluesOf<Eigen::EigenSolver<MatUpTo8>>(A, &rep.eigenvalues);
  rep.hurwitz = rep.max_real_part < -kStabilityMargin;  // false for NaN
  return rep;
}

Eigen::Matrix<double, 10, 10> linearisedClosedLoop(const PlantModel& model,
                                                   const ControllerConfig& controller,
                                                   const Vec2& setpoint) {
  const SlidingModeController law(model, controller);
  Mat10 J = centralDifferences<Mat10>(
      [&](const Vec10& x) { return closedLoopField(model, law, setpoint, x); },
      differenceStep(controller.epsilon));
  if (controller.type != ControllerType::kIsmc) {  // SMC has no integral state
    J.bottomRows<2>().setZero();
    J.rightCols<2>().setZero();
  }
  return J;
}

double reachingCriticalGain(const SampledLoopSpec& spec, const ReachingAxis& axis) {
  const double T = spec.period_s;
  if (std::abs(1.0 - axis.swing_share) < 1e-9) return 0.0;  // s has no velocity term left
  const std::array<ObserverGains, 4> obs{observerGains(spec, 0), observerGains(spec, 1),
                                         observerGains(spec, 2), observerGains(spec, 3)};
  // Walk up to the Nyquist frequency with the phase unwrapped; at every crossing of
  // -180 deg (mod 360) the loop oscillates for k = 1 / |open loop|; keep the smallest.
  constexpr int kPoints = 800;
  // Just past Nyquist, so that a crossing exactly there (exact velocities: k = 2/T) counts.
  const double w_lo = 1e-3 / T, w_hi = (1.0 + 1e-6) * M_PI / T;
  auto phaseAt = [&](double w) { return std::arg(reachingOpenLoop(obs, T, axis, w)); };
  // The band index of a phase: levels -pi + 2 pi j separate the bands.
  auto band = [](double ph) { return std::floor((ph + M_PI) / (2.0 * M_PI)); };
  double k_crit = std::numeric_limits<double>::infinity();
  double w_prev = w_lo, ph_prev = phaseAt(w_lo);  // ~ -90 deg: an integrator
  for (int i = 1; i <= kPoints; ++i) {
    const double w = w_lo * std::pow(w_hi / w_lo, static_cast<double>(i) / kPoints);
    const double ph = ph_prev + std::remainder(phaseAt(w) - ph_prev, 2.0 * M_PI);  // unwrapped
    if (band(ph) != band(ph_prev)) {
      const double level = -M_PI + 2.0 * M_PI * std::max(band(ph), band(ph_prev));
      double a = w_prev, b = w, pa = ph_prev;
      for (int it = 0; it < 40; ++it) {  // bisection on the unwrapped phase
        const double m = 0.5 * (a + b);
        const double pm = pa + std::remainder(phaseAt(m) - pa, 2.0 * M_PI);
        if ((pa - level) * (pm - level) <= 0.0) {
          b = m;
        } else {
          a = m;
          pa = pm;
        }
      }
      const double gain = std::abs(reachingOpenLoop(obs, T, axis, 0.5 * (a + b)));
      if (gain > 0.0) k_crit = std::min(k_crit, 1.0 / gain);
    }
    w_prev = w;
    ph_prev = ph;
  }
  return k_crit;
}

LoopReport analyseLoop(const PlantModel& model, const ControllerConfig& controller,
                       const Vec2& setpoint, const SampledLoopSpec& spec) {
  LoopReport rep;
  rep.epsilon = controller.epsilon;
  rep.surface = analyseStability(model, controller.gains, controller.type, setpoint[0]);
  const SlidingModeController law(model, controller);
  CraneState target;
  target.q = targetPositions(setpoint);
  rep.law_status = law.compute(target, setpoint, ControllerState{}).status;
  if (rep.law_status != ControlStatus::kOk) return rep;  // e.g. A singular: nothing to linearise
  rep.closed = closedLoopReport(model, controller, setpoint);
  rep.layer = layerHoldReport(model, law, setpoint, spec);
  return rep;
}

}  // namespace cranelab
