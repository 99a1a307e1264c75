// Commands to the loop: start, stop (ramp), emergency stop (same step), reset.
#include <gtest/gtest.h>

#include "fake_backend.h"
#include "recorder.h"
#include "runtime/control_loop.h"

namespace cranelab {
namespace {

using test::freeRun;

TEST(LoopCommands, StartActivatesTheDrivesAndTheControllerDrives) {
  test::FakeBackend backend;  // x = 0.2 m, theta = 1 rad: far from the 0.3 m / 135 deg set-point
  ControlLoop loop(backend, freeRun(100));
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  EXPECT_EQ(backend.activations, 1);
  ASSERT_EQ(backend.duties.size(), 101u);  // write() in every step, and a zero one at the end
  EXPECT_GT(backend.duties[99][0], 0.0);   // pushes towards the larger set-points
  EXPECT_GT(backend.duties[99][1], 0.0);
  EXPECT_EQ(backend.duties[100], Vec2::Zero());
  EXPECT_EQ(backend.deactivations, 1);  // the worker's end turns the drives off
  EXPECT_EQ(loop.status().state, LoopState::kIdle);
  EXPECT_EQ(loop.status().steps, 100u);
}

TEST(LoopCommands, EmergencyStopZeroesTheDutyInTheSameStep) {
  test::FakeBackend backend;
  ControlLoop loop(backend, freeRun(400));
  constexpr std::uint64_t kStopStep = 200;
  // Posted from inside read() of step 200, i.e. after that step has begun.
  backend.on_read = [&](std::uint64_t index) {
    if (index == kStopStep) loop.emergencyStop();
  };
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  ASSERT_EQ(backend.duties.size(), 400u);
  EXPECT_NE(backend.duties[kStopStep - 1], Vec2::Zero());  // it was driving
  EXPECT_EQ(backend.duties[kStopStep], Vec2::Zero());      // zero in the very step
  for (std::size_t k = kStopStep; k < backend.duties.size(); ++k)
    ASSERT_EQ(backend.duties[k], Vec2::Zero()) << "latched: step " << k;
  const LoopStatus status = loop.status();
  EXPECT_EQ(status.state, LoopState::kEstopped);
  EXPECT_EQ(status.fault, FaultCode::kEmergencyStop);
  EXPECT_FALSE(backend.active);
}

TEST(LoopCommands, EstopStaysLatchedUntilResetThenStartWorksAgain) {
  test::FakeBackend backend;
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(1000, &recorder));
  backend.on_read = [&](std::uint64_t index) {
    if (index == 100) loop.emergencyStop();
    if (index == 300) loop.start();  // refused: still latched
    if (index == 500) loop.reset();
    if (index == 700) loop.start();
  };
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  EXPECT_EQ(s[99].state, LoopState::kRunning);
  EXPECT_EQ(s[400].state, LoopState::kEstopped);
  EXPECT_EQ(backend.duties[400], Vec2::Zero());
  EXPECT_EQ(s[600].state, LoopState::kIdle);
  EXPECT_EQ(s[600].fault, FaultCode::kNone);
  EXPECT_EQ(s[800].state, LoopState::kRunning);
  EXPECT_NE(backend.duties[800], Vec2::Zero());
  EXPECT_EQ(backend.activations, 2);
}

TEST(LoopCommands, StopRampsTheDutyToZeroOverHalfASecondThenDeactivates) {
  test::FakeBackend backend;
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(2000, &recorder));
  constexpr std::size_t kStop = 500;
  backend.on_read = [&](std::uint64_t index) {
    if (index == kStop) loop.stop();
  };
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& d = backend.duties;
  // The fake crane never moves, so the controller's own duty would not fall: the ramp
  // does it. Before the ramp each duty is at most 1; during it at most 1 - (t - t_stop) / 0.5 s.
  ASSERT_GT(d[kStop - 1].norm(), 0.1);
  for (std::size_t j = 0; j <= 500; ++j) {
    const double envelope = 1.0 - static_cast<double>(j) / 500.0;
    ASSERT_LE(d[kStop + j].cwiseAbs().maxCoeff(), envelope + 1e-9) << "step " << kStop + j;
  }
  EXPECT_EQ(recorder.samples[kStop + 250].state, LoopState::kStopping);
  EXPECT_GT(d[kStop + 250].norm(), 0.2 * d[kStop - 1].norm());  // still driving mid-ramp
  EXPECT_EQ(d[kStop + 500], Vec2::Zero());
  EXPECT_EQ(recorder.samples[kStop + 501].state, LoopState::kIdle);
  for (std::size_t k = kStop + 500; k < d.size(); ++k) ASSERT_EQ(d[k], Vec2::Zero()) << k;
  EXPECT_EQ(backend.deactivations, 1);  // once, at the end of the ramp
  EXPECT_FALSE(backend.active);
}

TEST(LoopCommands, ResetIsIgnoredWhileRunning) {
  test::FakeBackend backend;
  test::Recorder recorder;
  ControlLoop loop(backend, freeRun(300, &recorder));
  backend.on_read = [&](std::uint64_t index) {
    if (index == 100) loop.reset();
  };
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  EXPECT_EQ(recorder.samples[200].state, LoopState::kRunning);
  EXPECT_EQ(backend.activations, 1);
}

TEST(LoopCommands, TheTelemetryCarriesTheReferenceAndItsVelocity) {
  test::FakeBackend backend;
  test::Recorder recorder;
  RuntimeParameters p;
  p.trajectory.kind = TrajectoryKind::kSCurve;  // a reference that moves (a step's does not)
  ControlLoop loop(backend, freeRun(1500, &recorder), p);
  loop.start();
  ASSERT_TRUE(loop.launch().ok());
  loop.waitUntilFinished();
  const auto& s = recorder.samples;
  ASSERT_EQ(s.size(), 1500u);
  double fastest = 0.0;
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    // The velocity is the reference's own: its central difference, to the S-curve's jerk.
    const Vec2 difference =
        (s[k + 1].reference - s[k - 1].reference) / (s[k + 1].t_s - s[k - 1].t_s);
    ASSERT_NEAR(s[k].reference_velocity[0], difference[0], 1e-4) << "step " << k;
    ASSERT_NEAR(s[k].reference_velocity[1], difference[1], 1e-4) << "step " << k;
    fastest = std::max(fastest, s[k].reference_velocity.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(fastest, 0.05) << "the reference moved";
}

}  // namespace
}  // namespace cranelab
