// Faults the loop must latch with zero duty: missing frames, backend errors, swing
// beyond the limit; and the travel limits that stop the trolley without a fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fake_backend.h"
#include "recorder.h"
#include "runtime/control_loop.h"
#include "sim/simulator_backend.h"

namespace cranelab {
namespace {

using test::freeRun;

TEST(LoopFaults, MissingFramesLatchASensorTimeoutWithinTwentyMilliseconds) {
  test::FakeBackend backend;
  constexpr std::size_t kLastFresh = 499;
  backend.stale_from_read = kLastFresh + 1;
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(800, &recorder));
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  const auto first_fault = std::find_if(
      s.begin(), s.end(), [](const TelemetrySample& x) { return x.fault != FaultCode::kNone; });
  ASSERT_NE(first_fault, s.end());
  const std::size_t k = first_fault - s.begin();
  EXPECT_EQ(first_fault->fault, FaultCode::kSensorTimeout);
  EXPECT_EQ(first_fault->state, LoopState::kFault);
  const double silence_s = s[k].t_s - s[kLastFresh].t_s;
  EXPECT_LE(silence_s, 0.020 + 1e-9);              // within 20 ms of the last fresh frame
  EXPECT_GE(silence_s, 0.019);                     // and not earlier: short gaps are ridden through
  EXPECT_NE(backend.duties[k - 1], Vec2::Zero());  // it drove until then
  for (std::size_t j = k; j < backend.duties.size(); ++j)
    ASSERT_EQ(backend.duties[j], Vec2::Zero());
  EXPECT_FALSE(backend.active);
}

TEST(LoopFaults, AShortGapInTheFramesIsRiddenThrough) {
  test::FakeBackend backend;
  backend.stale_from_read = 300;
  backend.fresh_again_from_read = 315;  // 15 missing frames
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(600, &recorder));
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  EXPECT_EQ(loop.status().fault, FaultCode::kNone);
  EXPECT_EQ(recorder.samples.back().state, LoopState::kRunning);
  EXPECT_NE(backend.duties[599], Vec2::Zero());
  EXPECT_FALSE(backend.fresh[310]);  // the gap was there
}

TEST(LoopFaults, ALostLinkIsNotExtrapolatedBeyondOneSensorTimeout) {
  test::FakeBackend backend;
  // The trolley and the jib move at 0.1 m/s and 1 rad/s until the link goes at read 500.
  backend.on_read = [&](std::uint64_t index) {
    backend.position = Vec4(0.2 + 1e-4 * index, 1e-3 * index, 0.0, 0.0);
  };
  backend.stale_from_read = 500;
  backend.fresh_again_from_read = 700;
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(800, &recorder));
  ASSERT_TRUE(loop.launch().ok());  // idle: the estimator runs, nothing faults
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  ASSERT_EQ(s.size(), 800u);
  EXPECT_TRUE(s[499].fresh);
  EXPECT_TRUE(s[510].fresh) << "a short gap is bridged by prediction";
  EXPECT_GT(s[510].q[kX], s[499].q[kX]);
  const double timeout_s = SafetyLimits{}.sensor_timeout_s;
  std::size_t first_stale = 0;
  for (std::size_t k = 500; k < 700 && !first_stale; ++k)
    if (!s[k].fresh) first_stale = k;
  ASSERT_GT(first_stale, 0u);
  EXPECT_LE(s[first_stale].t_s - s[499].t_s, timeout_s + 2e-3);
  for (std::size_t k = first_stale; k < 700; ++k) {
    ASSERT_FALSE(s[k].fresh) << k;
    ASSERT_EQ(s[k].q, s[first_stale].q) << "held, not extrapolated, at " << k;
  }
  // Beyond the gap: the measurement again, and no velocity invented across the jump.
  EXPECT_TRUE(s[700].fresh);
  EXPECT_NEAR(s[700].q[kX], 0.2 + 1e-4 * 700, 1e-12);
  EXPECT_LT(std::abs(s[701].qd[kX]), 0.5) << "no spike from the 20 mm jump across the gap";
}

TEST(LoopFaults, ABackendReadErrorLatchesUntilReset) {
  test::FakeBackend backend;
  backend.fail_read_at = 300;  // one failed read; the ones after it succeed again
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(1000, &recorder));
  backend.on_read = [&](std::uint64_t index) {
    if (index == 700) loop.reset();
  };
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  EXPECT_EQ(s[299].state, LoopState::kRunning);
  for (std::size_t k = 300; k < 700; ++k) {
    ASSERT_EQ(s[k].fault, FaultCode::kBackendReadError) << k;
    ASSERT_EQ(backend.duties[k], Vec2::Zero()) << k;
  }
  EXPECT_EQ(s[800].state, LoopState::kIdle);  // reset clears the latch, drives stay off
  EXPECT_EQ(backend.deactivations, 1);
}

TEST(LoopFaults, ABackendReadErrorKeepsTheBackendsReason) {
  test::FakeBackend backend;
  backend.fail_read_at = 50;
  ControlLoop loop(backend, freeRun(100));
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const LoopStatus status = loop.status();
  EXPECT_EQ(status.state, LoopState::kFault);
  EXPECT_STREQ(status.fault_detail, "fake: serial port vanished");
}

SimulatorConfig exactSimulator() {
  SimulatorConfig config;
  config.initial.q << 0.1, 0.0, 0.0, 0.0;
  return config;
}

TEST(LoopFaults, TravelLimitStopsTheTrolleyWithoutAFault) {
  SimulatorBackend sim(exactSimulator());
  RuntimeParameters params;
  params.setpoint << 0.5, 0.0;  // beyond the tightened limit below
  params.limits.x_max_m = 0.35;
  test::Recorder recorder(20000);
  ControlLoop loop(sim, freeRun(15000, &recorder), params);
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  double max_x = 0.0;
  for (const TelemetrySample& s : recorder.samples) max_x = std::max(max_x, s.q[kX]);
  EXPECT_GT(max_x, 0.35);          // it did reach the limit ...
  EXPECT_LT(max_x, 0.35 + 0.005);  // ... and stopped within a few mm (back-EMF braking)
  EXPECT_LT(std::abs(sim.trueState().qd[kX]), 1e-3);  // at rest against the limit
  const LoopStatus status = loop.status();
  EXPECT_EQ(status.fault, FaultCode::kNone);  // not a fault: it may be driven back
  EXPECT_EQ(recorder.samples.back().state, LoopState::kRunning);
  EXPECT_TRUE(status.travel_inhibited & kInhibitXPositive);
  EXPECT_LE(recorder.samples.back().duty[0], 0.0);
}

TEST(LoopFaults, SwingBeyondThirtyDegreesStopsTheCrane) {
  SimulatorBackend sim(exactSimulator());
  RuntimeParameters params;
  params.setpoint << 0.1, 0.0;  // hold still where it is
  test::Recorder recorder(20000);
  // Strike the payload from the loop thread at 1 s: alpha' += 3 rad/s swings it to
  // about 3 / sqrt(g / L) = 0.68 rad = 39 deg.
  recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
    if (s.step == 1000) sim.requestSwingImpulse(kAlpha, 3.0);
  };
  ControlLoop loop(sim, freeRun(3000, &recorder), params);
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  EXPECT_EQ(s[1000].state, LoopState::kRunning);
  const auto first_fault = std::find_if(
      s.begin(), s.end(), [](const TelemetrySample& x) { return x.fault != FaultCode::kNone; });
  ASSERT_NE(first_fault, s.end());
  EXPECT_EQ(first_fault->fault, FaultCode::kSwingLimit);
  EXPECT_GT(std::abs(first_fault->q[kAlpha]), 30.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(first_fault->q[kAlpha]), 31.0 * M_PI / 180.0);  // caught on the way
  EXPECT_EQ(first_fault->duty, Vec2::Zero());
  EXPECT_EQ(s.back().duty, Vec2::Zero());
}

TEST(LoopFaults, ASmallSwingIsNoFault) {
  SimulatorBackend sim(exactSimulator());
  RuntimeParameters params;
  params.setpoint << 0.1, 0.0;
  test::Recorder recorder(20000);
  recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
    if (s.step == 1000) sim.requestSwingImpulse(kBeta, 1.0);  // ~13 deg
  };
  ControlLoop loop(sim, freeRun(3000, &recorder), params);
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  double max_beta = 0.0;
  for (const TelemetrySample& s : recorder.samples)
    max_beta = std::max(max_beta, std::abs(s.q[kBeta]));
  EXPECT_GT(max_beta, 8.0 * M_PI / 180.0);  // the impulse did swing it
  EXPECT_EQ(loop.status().fault, FaultCode::kNone);
  EXPECT_EQ(recorder.samples.back().state, LoopState::kRunning);
}

}  // namespace
}  // namespace cranelab
