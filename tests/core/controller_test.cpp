// The control law against its defining property and its failure modes.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "control/saturation.h"
#include "control/sliding_mode_controller.h"
#include "dynamics/forward_dynamics.h"

namespace cranelab {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Saturation, LinearInsideTheBoundaryLayerAndSignOutside) {
  EXPECT_DOUBLE_EQ(sat(0.5, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(sat(-2.0, 2.0), -1.0);
  EXPECT_DOUBLE_EQ(sat(7.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(sat(-7.0, 0.5), -1.0);
  EXPECT_DOUBLE_EQ(sat(1e-9, 0.0), 1.0);  // epsilon = 0 means sgn
  EXPECT_DOUBLE_EQ(sat(0.0, 0.0), 0.0);
  EXPECT_EQ(sat(Vec2(0.1, -3.0), 0.5), Vec2(0.2, -1.0));
}

CraneState randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(0.05, 0.5), ang(-30 * kDeg, 30 * kDeg), th(-2.0, 2.0),
      vel(-1.0, 1.0);
  CraneState s;
  s.q << pos(rng), th(rng), ang(rng), ang(rng);
  s.qd << vel(rng), vel(rng), vel(rng), vel(rng);
  return s;
}

Vec2 surfaceRate(const SlidingGains& g, bool integral, const CraneState& x, const Vec4& qdd,
                 const Vec2& setpoint) {
  Vec2 rate = qdd.head<2>() + g.lambda1.cwiseProduct(actuated(x.qd)) +
              g.alpha.cwiseProduct(qdd.tail<2>()) + g.lambda3.cwiseProduct(unactuated(x.qd));
  if (integral) rate += g.lambda2.cwiseProduct(actuated(x.q) - setpoint);
  return rate;
}

// Plant = nominal model, no friction: the law must give s' = -K sat(s, eps) exactly.
TEST(SlidingModeController, ReachingLawHoldsOnTheNominalModel) {
  std::mt19937 rng(7);
  const Vec2 setpoint(0.3, 135 * kDeg);
  for (ModelKind kind : {ModelKind::kPaper, ModelKind::kLagrange}) {
    const auto model = makePlantModel(kind, CraneParameters{});
    for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc}) {
      for (double eps : {0.0, 0.5, 2.0}) {
        ControllerConfig cfg{type, defaultGains(type), eps, false};
        const SlidingModeController ctl(*model, cfg);
        for (int n = 0; n < 200; ++n) {
          const CraneState x = randomState(rng);
          ControllerState z;
          z.integral_error = Vec2(0.2 * (n % 5) - 0.4, 0.1 * (n % 3));
          const ControlResult u = ctl.compute(x, setpoint, z);
          ASSERT_TRUE(u.ok());
          const Vec4 qdd = forwardDynamics(*model, x.q, x.qd, u.force, false);
          const Vec2 expected = -cfg.gains.K.cwiseProduct(sat(u.surface, eps));
          const Vec2 actual =
              surfaceRate(cfg.gains, type == ControllerType::kIsmc, x, qdd, setpoint);
          EXPECT_LT((actual - expected).norm(), 1e-9 * (1.0 + u.force.norm()))
              << modelKindName(kind) << " " << controllerTypeName(type) << " eps " << eps;
        }
      }
    }
  }
}

TEST(SlidingModeController, SurfaceFollowsEquations14And18) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  SlidingGains g;
  g.lambda1 = {1, 2};
  g.lambda2 = {3, 4};
  g.lambda3 = {5, 6};
  g.alpha = {0.1, 0.2};
  CraneState x;
  x.q << 0.4, 1.0, 0.01, 0.02;
  x.qd << 0.5, 0.6, 0.7, 0.8;
  ControllerState z;
  z.integral_error = {10, 20};
  const Vec2 sp(0.3, 0.5);
  const Vec2 s_ismc =
      SlidingModeController(*model, {ControllerType::kIsmc, g, 1, false}).surface(x, sp, z);
  const Vec2 s_smc =
      SlidingModeController(*model, {ControllerType::kSmc, g, 1, false}).surface(x, sp, z);
  EXPECT_NEAR(s_smc[0], 0.5 + 1 * 0.1 + 0.1 * 0.7 + 5 * 0.01, 1e-14);
  EXPECT_NEAR(s_smc[1], 0.6 + 2 * 0.5 + 0.2 * 0.8 + 6 * 0.02, 1e-14);
  EXPECT_NEAR(s_ismc[0] - s_smc[0], 3 * 10, 1e-12);  // SMC ignores lambda2
  EXPECT_NEAR(s_ismc[1] - s_smc[1], 4 * 20, 1e-12);
}

TEST(SlidingModeController, IntegralStartsAtZeroOrOnTheSurface) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  CraneState x0;
  x0.q << 0.0, 0.0, 0.02, -0.01;
  x0.qd << 0.1, 0.0, 0.0, 0.0;
  const Vec2 sp(0.3, 135 * kDeg);
  ControllerConfig cfg;  // ISMC defaults
  const SlidingModeController plain(*model, cfg);
  EXPECT_EQ(plain.initialState(x0, sp).integral_error, Vec2::Zero());
  cfg.reaching_free = true;
  const SlidingModeController free(*model, cfg);
  const ControllerState z = free.initialState(x0, sp);
  EXPECT_NE(z.integral_error, Vec2::Zero());
  EXPECT_LT(free.surface(x0, sp, z).norm(), 1e-12);
  EXPECT_EQ(SlidingModeController::stateRate(x0, sp), Vec2(-0.3, -135 * kDeg));
}

TEST(SlidingModeController, SingularDecouplingMatrixIsAnErrorNotNaN) {
  const CraneParameters p;
  const auto model = makePlantModel(ModelKind::kPaper, p);
  // At alpha = 0, A_x = (1 - alpha_x m31 / m33) / m11 vanishes for alpha_x = m33 / m31.
  ControllerConfig cfg;
  const double L = p.cable_length_m, m2 = p.payload_mass_kg;
  cfg.gains.alpha[0] = (p.payload_inertia_kgm2 + L * L * m2) / (L * m2);
  const SlidingModeController ctl(*model, cfg);
  CraneState x;
  x.q << 0.2, 0.0, 0.0, 0.0;
  const ControlResult u = ctl.compute(x, Vec2(0.3, 0.0), {});
  EXPECT_EQ(u.status, ControlStatus::kSingularDecoupling);
  EXPECT_TRUE(u.force.allFinite());
  EXPECT_STRNE(controlStatusMessage(u.status), "");
}

TEST(SlidingModeController, NonFiniteStateIsReported) {
  const auto model = makePlantModel(ModelKind::kLagrange, CraneParameters{});
  const SlidingModeController ctl(*model, ControllerConfig{});
  CraneState x;
  x.qd[kX] = std::numeric_limits<double>::quiet_NaN();
  const ControlResult u = ctl.compute(x, Vec2(0.3, 0.0), {});
  EXPECT_FALSE(u.ok());
  EXPECT_TRUE(u.force.allFinite());
}

TEST(SlidingModeController, AtTheSetPointWithoutSwingTheForceIsZero) {
  for (ModelKind kind : {ModelKind::kPaper, ModelKind::kLagrange}) {
    const auto model = makePlantModel(kind, CraneParameters{});
    const SlidingModeController ctl(*model, ControllerConfig{});
    CraneState x;
    x.q << 0.3, 1.0, 0.0, 0.0;
    const ControlResult u = ctl.compute(x, Vec2(0.3, 1.0), {});
    ASSERT_TRUE(u.ok());
    EXPECT_LT(u.force.norm(), 1e-12);
  }
}

}  // namespace
}  // namespace cranelab
