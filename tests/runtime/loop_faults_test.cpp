// Faults the loop must latch with zero duty: missing frames, backend errors, swing
// beyond the limit; and the travel limits that stop the trolley without a fault.
#include <gtest/gtest.h>

#include <algorithm>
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
