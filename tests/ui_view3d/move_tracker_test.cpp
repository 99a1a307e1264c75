// MoveTracker (ui/session, Qt-free): which telemetry samples make up a move's metrics. Held
// samples after a lost link, pushes and an earlier loop's samples must not leak into them.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "session/move_tracker.h"

namespace cranelab::ui {
namespace {

constexpr double kDt = 1e-3;

/// A move of x from 0 to 0.4 m and θ from 0 to 1 rad: a ramp over 4 s, 10 % overshoot at 5 s,
/// settled on the target from 8 s on.
Vec2 response(double t) {
  const double s =
      t < 4.0 ? t / 4.0
              : (t < 5.0 ? 1.0 + 0.1 * (t - 4.0) : 1.1 - 0.1 * std::min(1.0, (t - 5.0) / 3.0));
  return Vec2(0.4 * s, 1.0 * s);
}

TelemetrySample sampleAt(double t, bool fresh = true) {
  TelemetrySample k;
  k.t_s = t;
  k.state = LoopState::kRunning;
  k.fresh = fresh;
  const Vec2 a = response(t);
  k.q << a[0], a[1], 0.0, 0.0;
  k.setpoint = Vec2(0.4, 1.0);
  return k;
}

/// Samples for t in [from, to) (loop time, ms steps).
std::vector<TelemetrySample> run(double from, double to, bool fresh = true) {
  std::vector<TelemetrySample> v;
  for (long k = std::lround(from / kDt); k * kDt < to - 1e-9; ++k)
    v.push_back(sampleAt(k * kDt, fresh));
  return v;
}

MoveTracker trackerOver(double from, double to) {
  MoveTracker m;
  m.beginMove(Vec2(0.4, 1.0));
  m.add(run(from, to));
  return m;
}

TEST(MoveTracker, MeasuresTheMove) {
  const MoveMetrics m = trackerOver(0.0, 12.0).metrics();
  EXPECT_NEAR(m.x.overshoot_percent, 10.0, 0.05);
  EXPECT_NEAR(m.theta.overshoot_percent, 10.0, 0.05);
  EXPECT_NEAR(m.x.rise_time_s, 3.2, 2e-3);
  EXPECT_LT(m.x.steady_state_error, 1e-9);
}

TEST(MoveTracker, StaleSamplesWithAbsurdValuesDoNotChangeTheMetrics) {
  const MoveMetrics clean = trackerOver(0.0, 12.0).metrics();
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  tracker.add(run(0.0, 6.0));
  // The link is lost for 1 s: the loop holds (or, before it did, extrapolated) absurd values.
  std::vector<TelemetrySample> lost = run(6.0, 7.0, false);
  for (std::size_t i = 0; i < lost.size(); ++i) {
    lost[i].q << 0.7 + i, -900.0 * M_PI / 180.0 * i, -250.0, 1e9;
    lost[i].force << 1e6, -1e6;
  }
  tracker.add(lost);
  tracker.add(run(7.0, 12.0));
  EXPECT_EQ(tracker.staleSamplesSkipped(), lost.size());
  const MoveMetrics m = tracker.metrics();
  EXPECT_DOUBLE_EQ(m.x.overshoot_percent, clean.x.overshoot_percent);
  EXPECT_DOUBLE_EQ(m.theta.overshoot_percent, clean.theta.overshoot_percent);
  EXPECT_DOUBLE_EQ(m.x.rise_time_s, clean.x.rise_time_s);
  EXPECT_DOUBLE_EQ(m.x.steady_state_error, clean.x.steady_state_error);
  EXPECT_DOUBLE_EQ(m.x.peak_effort, clean.x.peak_effort);
  EXPECT_DOUBLE_EQ(m.alpha_settle_time_s, clean.alpha_settle_time_s);
  EXPECT_DOUBLE_EQ(m.beta_settle_time_s, clean.beta_settle_time_s);
}

TEST(MoveTracker, AStaleFirstSampleIsNotTheMovesStart) {
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  std::vector<TelemetrySample> held = run(0.0, 0.1, false);
  for (auto& k : held) k.q << 5.0, 5.0, 0.0, 0.0;
  tracker.add(held);
  tracker.add(run(0.1, 12.0));
  // The same as a move that began with the first measured sample (from 0.01 m, not 5 m).
  const MoveMetrics expected = trackerOver(0.1, 12.0).metrics();
  const MoveMetrics m = tracker.metrics();
  EXPECT_DOUBLE_EQ(m.x.overshoot_percent, expected.x.overshoot_percent);
  EXPECT_DOUBLE_EQ(m.x.rise_time_s, expected.x.rise_time_s);
  EXPECT_NEAR(m.x.overshoot_percent, 10.26, 0.01);
}

TEST(MoveTracker, APushAfterSettlingDoesNotChangeTheOvershoot) {
  const MoveMetrics clean = trackerOver(0.0, 12.0).metrics();
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  tracker.add(run(0.0, 10.0));
  tracker.notePush();
  std::vector<TelemetrySample> after = run(10.0, 14.0);
  for (auto& k : after) {
    const double since = k.t_s - 10.0;
    k.q[kX] += 0.2 * std::sin(4.0 * since) * std::exp(-since);  // 50 % of the move
    k.q[kAlpha] = 0.08 * std::exp(-since) * std::cos(5.0 * since);
  }
  tracker.add(after);
  const MoveMetrics m = tracker.metrics();
  EXPECT_TRUE(m.frozen_at_push);
  EXPECT_DOUBLE_EQ(m.x.overshoot_percent, clean.x.overshoot_percent);
  EXPECT_DOUBLE_EQ(m.theta.overshoot_percent, clean.theta.overshoot_percent);
  EXPECT_NEAR(m.response_s, 9.999, 1e-9);
  EXPECT_NEAR(m.disturbance.push_time_s, 9.999, 1e-9);
  EXPECT_GT(m.disturbance.max_x_error_m, 0.1);
  EXPECT_GT(m.disturbance.alpha_settle_time_s, 1.0);
  EXPECT_NEAR(tracker.elapsed(), 13.999, 1e-9);
}

TEST(MoveTracker, APushBeforeTheFirstSampleIsIgnored) {
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  tracker.notePush();
  tracker.add(run(0.0, 12.0));
  EXPECT_FALSE(tracker.metrics().frozen_at_push);
}

TEST(MoveTracker, ANewLoopStartsAFreshMove) {
  // Start without Move after the loop restarted (loop time back at 0): the old loop's samples
  // are gone; an earlier move from elsewhere must not shape this one.
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  std::vector<TelemetrySample> old_loop = run(0.0, 30.0);
  for (auto& k : old_loop) k.q << -0.3, -2.0, 0.0, 0.0;  // somewhere else altogether
  tracker.add(old_loop);
  tracker.add(run(0.0, 12.0));
  const MoveMetrics m = tracker.metrics();
  EXPECT_NEAR(m.x.overshoot_percent, 10.0, 0.05);
  EXPECT_NEAR(m.x.rise_time_s, 3.2, 2e-3);
  EXPECT_NEAR(tracker.elapsed(), 11.999, 1e-9);
}

TEST(MoveTracker, IdleSamplesDoNotCount) {
  MoveTracker tracker;
  tracker.beginMove(Vec2(0.4, 1.0));
  std::vector<TelemetrySample> idle = run(0.0, 1.0);
  for (auto& k : idle) {
    k.state = LoopState::kIdle;
    k.q << 9.0, 9.0, 0.0, 0.0;
  }
  tracker.add(idle);
  EXPECT_FALSE(tracker.hasData());
  tracker.add(run(1.0, 12.0));
  EXPECT_TRUE(tracker.hasData());
}

}  // namespace
}  // namespace cranelab::ui
