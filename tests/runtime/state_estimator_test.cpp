#include "runtime/state_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// Encoder counts: slow motion is seen as one count after a long dwell.
constexpr double kCount = 1e-5;  // the trolley encoder, 10 um

EstimatorConfig quantisedX() {
  EstimatorConfig config;
  config.count_size[kX] = kCount;
  return config;
}

/// Largest |x velocity| over `steps` samples holding the reading at x.
double peakSpeedHolding(StateEstimator& estimator, double x, int steps) {
  double peak = 0.0;
  for (int k = 0; k < steps; ++k) {
    estimator.update(Vec4(x, 0, 0, 0), kDt);
    peak = std::max(peak, std::abs(estimator.estimate().qd[kX]));
  }
  return peak;
}

TEST(StateEstimator, AOneCountStepAfterALongDwellMeansSlowMotionNotAPulse) {
  StateEstimator plain, counted(quantisedX());
  for (StateEstimator* e : {&plain, &counted}) {
    e->reset(Vec4::Zero());
    peakSpeedHolding(*e, 0.0, 199);  // 200 ms on one count, the step comes on the 200th
  }
  const double plain_peak = peakSpeedHolding(plain, kCount, 50);
  const double counted_peak = peakSpeedHolding(counted, kCount, 50);
  EXPECT_GT(plain_peak, 0.8e-3);                  // the observer alone: ~0.9 mm/s
  EXPECT_LE(counted_peak, 1.001 * kCount / 0.2);  // one count in 200 ms: 0.05 mm/s
  EXPECT_GT(counted_peak, 0.9 * kCount / 0.2);
}

TEST(StateEstimator, AVelocityDecaysAsOneCountPerDwellOnceTheAxisStops) {
  StateEstimator estimator(quantisedX());
  estimator.reset(Vec4::Zero());
  double x = 0.0;
  for (int k = 1; k <= 200; ++k) {  // 0.2 m/s, quantised: 20 counts per sample
    x = std::round(0.2 * k * kDt / kCount) * kCount;
    estimator.update(Vec4(x, 0, 0, 0), kDt);
  }
  EXPECT_NEAR(estimator.estimate().qd[kX], 0.2, 0.002);  // fast motion: the observer as before
  peakSpeedHolding(estimator, x, 500);                   // stopped for 0.5 s
  EXPECT_LE(std::abs(estimator.estimate().qd[kX]), kCount / 0.5 + 1e-12);
}

TEST(StateEstimator, CountsOnlyChangeTheAxesThatHaveThem) {
  StateEstimator plain, counted(quantisedX());
  for (StateEstimator* e : {&plain, &counted}) {
    e->reset(Vec4::Zero());
    for (int k = 1; k <= 300; ++k) {
      const double x = k > 200 ? kCount : 0.0;  // x: one slow count at 200 ms
      e->update(Vec4(x, 0.2 * k * kDt, 0.1 * k * kDt, 0.05 * k * kDt), kDt);
    }
  }
  EXPECT_NE(plain.estimate().qd[kX], counted.estimate().qd[kX]);
  EXPECT_EQ(plain.estimate().qd.tail<3>(), counted.estimate().qd.tail<3>());
}

TEST(StateEstimator, AOneCountReversalKeepsTheObserversVelocity) {
  StateEstimator estimator(quantisedX());
  estimator.reset(Vec4::Zero());
  peakSpeedHolding(estimator, 0.0, 99);
  estimator.update(Vec4(kCount, 0, 0, 0), kDt);  // up one count after 100 ms: slow motion
  ASSERT_NEAR(estimator.estimate().qd[kX], kCount / 0.1, 1e-12);
  peakSpeedHolding(estimator, kCount, 99);
  estimator.update(Vec4::Zero(), kDt);  // back down after another 100 ms: a turn
  // Not -c/D (which would claim a steady speed downwards): the observer's answer.
  const double v = estimator.estimate().qd[kX];
  EXPECT_LT(v, 0.0);
  EXPECT_GT(std::abs(v + kCount / 0.1), 1e-5);
}

}  // namespace
}  // namespace cranelab
