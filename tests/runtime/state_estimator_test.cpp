#include "runtime/state_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cranelab {
namespace {
constexpr double kDt = 0.001;

TEST(StateEstimator, TracksAConstantVelocityExactlyOnceSettled) {
  StateEstimator estimator;
  estimator.reset(Vec4::Zero());
  const Vec4 velocity(0.2, -0.5, 0.1, 0.05);
  for (int k = 1; k <= 500; ++k) estimator.update(velocity * (k * kDt), kDt);
  EXPECT_LT((estimator.estimate().qd - velocity).norm(), 1e-9);
  EXPECT_EQ(estimator.estimate().q, velocity * 0.5);  // the measured position, unfiltered
}

TEST(StateEstimator, SettlesWithinTheBandwidthsTimeScale) {
  StateEstimator estimator;  // 40 Hz on x: time constant 1/(2 pi 40) = 4 ms
  estimator.reset(Vec4::Zero());
  const Vec4 velocity(0.3, 0.0, 0.0, 0.0);
  double error_at_5ms = 0.0;
  for (int k = 1; k <= 40; ++k) {
    estimator.update(velocity * (k * kDt), kDt);
    if (k == 5) error_at_5ms = std::abs(estimator.estimate().qd[kX] - 0.3);
  }
  EXPECT_GT(error_at_5ms, 0.03);  // it does take time: a filter, not a raw difference
  EXPECT_LT(std::abs(estimator.estimate().qd[kX] - 0.3), 0.3 * 0.01);  // 1 % after 40 ms
}

TEST(StateEstimator, SwingVelocityAt0p6HzHasTheDocumentedSmallLag) {
  // alpha = A sin(w t): the estimate should be A w cos(w t - lag), lag = 2 atan(f / 20 Hz).
  StateEstimator estimator;
  const double f = 0.6, w = 2.0 * M_PI * f, amplitude = 0.1;
  estimator.reset(Vec4::Zero());
  double worst_error = 0.0;
  const double lag = 2.0 * std::atan(f / 20.0);
  const double gain = 1.0 / (1.0 + (f / 20.0) * (f / 20.0));
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * kDt;
    Vec4 q = Vec4::Zero();
    q[kAlpha] = amplitude * std::sin(w * t);
    estimator.update(q, kDt);
    if (t > 2.0) {
      const double expected = gain * amplitude * w * std::cos(w * t - lag);
      worst_error = std::max(worst_error, std::abs(estimator.estimate().qd[kAlpha] - expected));
    }
  }
  EXPECT_LT(worst_error, 0.01 * amplitude * w);  // the lag model holds to 1 %
  EXPECT_LT(lag * 180.0 / M_PI, 3.5);            // and the lag is small
}

TEST(StateEstimator, PredictsThroughMissingFramesAndRecovers) {
  StateEstimator estimator;
  estimator.reset(Vec4::Zero());
  const Vec4 velocity(0.1, 0.2, 0.0, 0.0);
  int k = 1;
  for (; k <= 300; ++k) estimator.update(velocity * (k * kDt), kDt);
  for (int missing = 0; missing < 10; ++missing, ++k) estimator.predict(kDt);
  // Extrapolated to where the axes are now although no frame arrived.
  EXPECT_LT((estimator.estimate().q - velocity * ((k - 1) * kDt)).norm(), 1e-9);
  for (int j = 0; j < 50; ++j, ++k) estimator.update(velocity * (k * kDt), kDt);
  EXPECT_LT((estimator.estimate().qd - velocity).norm(), 1e-9);
}

TEST(StateEstimator, ResetStartsAtRestAtTheGivenPosition) {
  StateEstimator estimator;
  estimator.reset(Vec4::Zero());
  for (int k = 1; k <= 100; ++k) estimator.update(Vec4::Constant(k * kDt), kDt);
  ASSERT_GT(estimator.estimate().qd.norm(), 1.0);
  const Vec4 q(0.3, 2.0, 0.01, -0.01);
  estimator.reset(q);
  EXPECT_EQ(estimator.estimate().q, q);
  EXPECT_EQ(estimator.estimate().qd, Vec4::Zero());
  estimator.update(q, kDt);  // standing still after the reset: no velocity kick
  EXPECT_EQ(estimator.estimate().qd, Vec4::Zero());
}

}  // namespace
}  // namespace cranelab
