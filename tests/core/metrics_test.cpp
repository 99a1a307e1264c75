// Metrics on synthetic trajectories whose answers are known in closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/metrics.h"

namespace cranelab {
namespace {

/// x follows `shape(t)` from 0 to 1 m, theta from 0 to 2 rad with the same shape.
template <typename Shape>
std::vector<Sample> trajectory(Shape shape, double duration, double dt = 1e-3) {
  std::vector<Sample> s;
  for (long k = 0; k * dt <= duration + 1e-12; ++k) {
    Sample p;
    p.t = k * dt;
    p.x.q << shape(p.t), 2.0 * shape(p.t), 0.0, 0.0;
    p.force << std::sin(p.t), -3.0 * std::sin(p.t);
    s.push_back(p);
  }
  return s;
}

TEST(Metrics, RampGivesRiseTimeOfEightyPercentOfItsLength) {
  const auto s = trajectory([](double t) { return std::min(t / 10.0, 1.0); }, 20.0);
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(1, 2));
  EXPECT_NEAR(m.x.rise_time_s, 8.0, 2e-3);
  EXPECT_NEAR(m.theta.rise_time_s, 8.0, 2e-3);
  EXPECT_DOUBLE_EQ(m.x.overshoot_percent, 0.0);
  EXPECT_NEAR(m.x.steady_state_error, 0.0, 1e-12);
  EXPECT_NEAR(m.x.peak_effort, 1.0, 1e-6);
  EXPECT_NEAR(m.theta.peak_effort, 3.0, 1e-6);
}

TEST(Metrics, OvershootAndSteadyStateErrorOfAnOffsetResponse) {
  // Rises to 1.2 at t = 5 s, then settles at 1.05: 20 % overshoot, 0.05 error.
  const auto s = trajectory(
      [](double t) { return t < 5 ? 1.2 * t / 5 : 1.05 + 0.15 * std::exp(-(t - 5)); }, 30.0);
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(1, 2));
  EXPECT_NEAR(m.x.overshoot_percent, 20.0, 1e-6);
  EXPECT_NEAR(m.x.steady_state_error, 0.05, 1e-6);
  EXPECT_NEAR(m.theta.steady_state_error, 0.1, 1e-6);  // rad
}

TEST(Metrics, SwingSettlingTimeIsTheStartOfTheFinalCalmStretch) {
  std::vector<Sample> s;
  for (int k = 0; k <= 20000; ++k) {
    Sample p;
    p.t = k * 1e-3;
    p.x.q[kAlpha] = 0.1 * std::exp(-p.t / 2.0) * std::cos(4 * p.t);
    p.x.q[kBeta] = (p.t < 3.0) ? 0.05 : 0.0;
    s.push_back(p);
  }
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(0, 0));
  // The envelope 0.1 e^{-t/2} drops below 0.5 deg at t = 2 ln(0.1 / 0.5 deg).
  const double envelope = 2.0 * std::log(0.1 / m.swing_threshold_rad);
  EXPECT_LT(m.alpha_settle_time_s, envelope);
  EXPECT_GT(m.alpha_settle_time_s, envelope - M_PI / 4);  // within a half swing period
  EXPECT_NEAR(m.beta_settle_time_s, 3.0, 1e-9);
}

TEST(Metrics, StillSwingingAtTheEndIsNotSettled) {
  std::vector<Sample> s(100);
  for (size_t k = 0; k < s.size(); ++k) {
    s[k].t = k * 0.01;
    s[k].x.q[kAlpha] = 0.1;
  }
  EXPECT_TRUE(std::isnan(computeMetrics(s, Vec2(0, 0), Vec2(1, 1)).alpha_settle_time_s));
  EXPECT_TRUE(std::isnan(computeMetrics(s, Vec2(0, 0), Vec2(1, 1)).x.rise_time_s));
}

TEST(Metrics, AMoveBelowTheMinimumHasNoRiseTimeOrOvershoot) {
  // x creeps 1 mm to its target and wobbles by 3 mm on the way (the jib's slewing shaking the
  // trolley): as a percentage of a 1 mm move that would be a 300 % overshoot.
  const auto s = trajectory(
      [](double t) { return 0.001 * std::min(t / 2.0, 1.0) + 0.003 * std::sin(t) * std::exp(-t); },
      10.0);
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(0.001, 0.5 * kMinMoveTheta_rad));
  EXPECT_TRUE(std::isnan(m.x.rise_time_s));
  EXPECT_TRUE(std::isnan(m.x.overshoot_percent));
  EXPECT_TRUE(std::isnan(m.theta.rise_time_s));
  EXPECT_TRUE(std::isnan(m.theta.overshoot_percent));
  // Holding an axis still has a steady-state error and an effort worth showing.
  EXPECT_TRUE(std::isfinite(m.x.steady_state_error));
  EXPECT_NEAR(m.x.peak_effort, 1.0, 1e-6);
}

TEST(Metrics, AMoveOfTheMinimumHasMetrics) {
  const auto s = trajectory([](double t) { return kMinMoveX_m * std::min(t / 10.0, 1.0); }, 20.0);
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(kMinMoveX_m, kMinMoveTheta_rad));
  EXPECT_NEAR(m.x.rise_time_s, 8.0, 2e-3);
  EXPECT_DOUBLE_EQ(m.x.overshoot_percent, 0.0);
  // θ's trajectory is 2 × x's, i.e. 10 mrad against a 17.5 mrad target: 90 % is never reached.
  EXPECT_TRUE(std::isnan(m.theta.rise_time_s));
  EXPECT_DOUBLE_EQ(m.theta.overshoot_percent, 0.0);
}

constexpr std::size_t kPushIndex = 20000;  // t = 20 s

/// Overshoots by 20 % at 5 s, settles on the target by 15 s; a push at 20 s drives x 50 % past
/// the target again (the recovery of the push, not the move's overshoot).
std::vector<Sample> responseWithPushAt20s(bool with_push) {
  auto s = trajectory(
      [](double t) { return t < 5 ? 1.2 * t / 5 : 1.0 + 0.2 * std::exp(-2.0 * (t - 5)); }, 30.0);
  for (std::size_t k = kPushIndex + 1; with_push && k < s.size(); ++k) {
    Sample& p = s[k];
    const double since = p.t - s[kPushIndex].t;
    p.x.q[kX] += 0.5 * std::sin(3.0 * since) * std::exp(-since);
    p.x.q[kAlpha] = 0.1 * std::exp(-since) * std::cos(5.0 * since);
  }
  return s;
}

TEST(Metrics, APushAfterSettlingDoesNotChangeTheMovesMetrics) {
  const MoveMetrics calm = computeMetrics(responseWithPushAt20s(false), Vec2(0, 0), Vec2(1, 2));
  const auto pushed = responseWithPushAt20s(true);
  const std::vector<double> push{pushed[kPushIndex].t};  // a push acts after a sample (MoveTracker)
  const MoveMetrics m = computeMetrics(pushed, Vec2(0, 0), Vec2(1, 2), push);
  EXPECT_NEAR(calm.x.overshoot_percent, 20.0, 1e-6);
  EXPECT_NEAR(m.x.overshoot_percent, 20.0, 1e-6);
  EXPECT_DOUBLE_EQ(m.x.rise_time_s, calm.x.rise_time_s);
  EXPECT_TRUE(m.frozen_at_push);
  EXPECT_NEAR(m.response_s, 20.0, 1e-9);
  // The steady-state window is the last second before the push: settled.
  EXPECT_LT(m.x.steady_state_error, 1e-4);
  EXPECT_DOUBLE_EQ(m.alpha_settle_time_s, 0.0);
  // Without the rule the push would count as the move's overshoot.
  EXPECT_GT(computeMetrics(pushed, Vec2(0, 0), Vec2(1, 2)).x.overshoot_percent, 25.0);

  // The push itself is described separately, on the move's clock.
  const DisturbanceMetrics& d = m.disturbance;
  EXPECT_DOUBLE_EQ(d.push_time_s, push[0]);
  EXPECT_NEAR(d.elapsed_s, 10.0, 1e-9);
  EXPECT_GT(d.max_x_error_m, 0.3);
  EXPECT_LT(d.max_x_error_m, 0.5);
  const double envelope = std::log(0.1 / m.swing_threshold_rad);  // 0.1 e^{-t} below 0.5°
  EXPECT_LT(d.alpha_settle_time_s, envelope);
  EXPECT_GT(d.alpha_settle_time_s, envelope - M_PI / 5);
  EXPECT_DOUBLE_EQ(d.beta_settle_time_s, 0.0);
}

TEST(Metrics, PushesBeforeTheMoveAreItsStartingState) {
  const auto s = responseWithPushAt20s(false);
  const std::vector<double> before{-1.0};
  const MoveMetrics m = computeMetrics(s, Vec2(0, 0), Vec2(1, 2), before);
  EXPECT_FALSE(m.frozen_at_push);
  EXPECT_TRUE(std::isnan(m.disturbance.push_time_s));
  EXPECT_NEAR(m.response_s, 30.0, 1e-9);
}

}  // namespace
}  // namespace cranelab
