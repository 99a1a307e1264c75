// Section 4.1 of the paper: friction in the plant only (the controllers' nominal
// model has none), x 0 -> 0.3 m, theta 0 -> 135 deg, 30 s, ode4 at 1 ms.
// docs/reproduction.md tabulates these figures beside the paper's.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "analysis/metrics.h"

namespace cranelab {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct StudyRun {
  SimulationOutcome outcome;
  MoveMetrics metrics;
};

StudyRun simulate(ControllerType type, double epsilon, ModelKind model = ModelKind::kPaper,
                  double K_x = NAN) {
  SimulationConfig c;
  c.controller.type = type;
  c.controller.gains = defaultGains(type);
  c.controller.epsilon = epsilon;
  c.plant.model = model;
  c.nominal_model = model;
  if (!std::isnan(K_x)) c.controller.gains.K[0] = K_x;
  std::vector<Sample> s;
  ClosedLoopSimulation sim(c);
  StudyRun r;
  r.outcome = sim.run([&](const Sample& k) { s.push_back(k); });
  r.metrics = computeMetrics(s, actuated(c.initial.q), c.setpoint);
  return r;
}

const StudyRun& cached(ControllerType type, double eps) {
  static std::map<std::pair<int, double>, StudyRun> runs;
  const auto key = std::make_pair(static_cast<int>(type), eps);
  if (!runs.count(key)) runs[key] = simulate(type, eps);
  return runs[key];
}

class IsmcReproduction : public ::testing::TestWithParam<double> {};

TEST_P(IsmcReproduction, ReachesTheTargetWithoutSteadyStateErrorOrOvershoot) {
  const StudyRun& r = cached(ControllerType::kIsmc, GetParam());
  ASSERT_TRUE(r.outcome.completed()) << r.outcome.message;
  EXPECT_LT(r.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(r.metrics.theta.steady_state_error, 0.1 * kDeg);
  EXPECT_GE(r.metrics.x.rise_time_s, 2.0);
  EXPECT_LE(r.metrics.x.rise_time_s, 3.5);
  EXPECT_GE(r.metrics.theta.rise_time_s, 2.0);
  EXPECT_LE(r.metrics.theta.rise_time_s, 3.5);
  EXPECT_LT(r.metrics.x.overshoot_percent, 1.0);
  EXPECT_LT(r.metrics.theta.overshoot_percent, 1.0);
  EXPECT_LT(r.metrics.alpha_settle_time_s, 25.0);  // swings settle (below 0.5 deg)
  EXPECT_LT(r.metrics.beta_settle_time_s, 25.0);
}

INSTANTIATE_TEST_SUITE_P(BoundaryLayers, IsmcReproduction, ::testing::Values(2.0, 0.5));

TEST(SmcReproduction, WideBoundaryLayerLeavesAClearSteadyStateError) {
  const StudyRun& r = cached(ControllerType::kSmc, 2.0);
  ASSERT_TRUE(r.outcome.completed()) << r.outcome.message;
  EXPECT_GT(r.metrics.x.steady_state_error, 1e-3);
  EXPECT_GT(r.metrics.theta.steady_state_error, 1.0 * kDeg);
}

TEST(SmcReproduction, NarrowBoundaryLayerShrinksTheErrorAtHigherEffort) {
  const StudyRun& wide = cached(ControllerType::kSmc, 2.0);
  const StudyRun& narrow = cached(ControllerType::kSmc, 0.5);
  ASSERT_TRUE(narrow.outcome.completed()) << narrow.outcome.message;
  EXPECT_LT(narrow.metrics.x.steady_state_error, wide.metrics.x.steady_state_error);
  EXPECT_LT(narrow.metrics.theta.steady_state_error, wide.metrics.theta.steady_state_error);
  EXPECT_GT(narrow.metrics.x.peak_effort, wide.metrics.x.peak_effort);
  EXPECT_GT(narrow.metrics.theta.peak_effort, wide.metrics.theta.peak_effort);
}

TEST(Reproduction, IsmcNeedsLessPeakEffortThanSmc) {
  for (double eps : {2.0, 0.5}) {
    const StudyRun& ismc = cached(ControllerType::kIsmc, eps);
    const StudyRun& smc = cached(ControllerType::kSmc, eps);
    EXPECT_LT(ismc.metrics.x.peak_effort, smc.metrics.x.peak_effort) << "eps " << eps;
    EXPECT_LT(ismc.metrics.theta.peak_effort, smc.metrics.theta.peak_effort) << "eps " << eps;
  }
}

TEST(Reproduction, SwingsSettleUnderBothControllers) {
  for (ControllerType type : {ControllerType::kSmc, ControllerType::kIsmc}) {
    for (double eps : {2.0, 0.5}) {
      const StudyRun& r = cached(type, eps);
      EXPECT_FALSE(std::isnan(r.metrics.alpha_settle_time_s));
      EXPECT_FALSE(std::isnan(r.metrics.beta_settle_time_s));
      EXPECT_LT(r.metrics.alpha_settle_time_s, 25.0);
      EXPECT_LT(r.metrics.beta_settle_time_s, 25.0);
    }
  }
}

// The same study with the full Lagrange model as plant and as nominal model. At rest the
// law's largest force is A^-1 (l2 |e| + K), so the trolley sticks wherever that falls to the
// Coulomb level: ISMC needs K above A mu. Lagrange's m13 = L m2 raises A_x from 0.118 to
// 0.157, so the shipped K_x = 0.0425 (tuned on the paper model) leaves a dead band of a few
// mm; K_x = 0.06 > 0.157 * 0.36 removes it (docs/reproduction.md).
StudyRun simulateLagrange(double K_x) {
  return simulate(ControllerType::kIsmc, 2.0, ModelKind::kLagrange, K_x);
}

TEST(Reproduction, OnTheLagrangeModelIsmcNeedsKAboveItsCoulombLevel) {
  const StudyRun shipped = simulateLagrange(defaultGains(ControllerType::kIsmc).K[0]);
  ASSERT_TRUE(shipped.outcome.completed()) << shipped.outcome.message;
  EXPECT_GT(shipped.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(shipped.metrics.x.steady_state_error, 3e-3);
  EXPECT_LT(shipped.metrics.theta.steady_state_error, 0.1 * kDeg);
  const StudyRun raised = simulateLagrange(0.06);
  ASSERT_TRUE(raised.outcome.completed()) << raised.outcome.message;
  EXPECT_LT(raised.metrics.x.steady_state_error, 1e-3);
  EXPECT_LT(raised.metrics.theta.steady_state_error, 0.1 * kDeg);
}

}  // namespace
}  // namespace cranelab
