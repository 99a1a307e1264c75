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

}  // namespace
}  // namespace cranelab
