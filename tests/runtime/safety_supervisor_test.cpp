#include "runtime/safety_supervisor.h"

#include <gtest/gtest.h>

namespace cranelab {
namespace {

SensorFrame freshFrame(std::uint32_t flags = 0) {
  SensorFrame frame;
  frame.fresh = true;
  frame.flags = flags;
  return frame;
}

const Vec4 kInside(0.3, 1.0, 0.0, 0.0);

TEST(SafetySupervisor, SaturatesTheDutyToPlusMinusOne) {
  SafetySupervisor safety;
  safety.reset(0.0);
  const SafetyVerdict v = safety.check(0.001, freshFrame(), kInside, Vec2(3.0, -7.0));
  EXPECT_TRUE(v.ok());
  EXPECT_EQ(v.duty, Vec2(1.0, -1.0));
  EXPECT_EQ(safety.check(0.002, freshFrame(), kInside, Vec2(0.25, -0.5)).duty, Vec2(0.25, -0.5));
}

TEST(SafetySupervisor, TravelLimitsCutOnlyTheOutwardDuty) {
  SafetySupervisor safety;  // x in [0.02, 0.55], theta in [-pi, pi]
  safety.reset(0.0);
  const Vec4 below(0.0, -4.0, 0.0, 0.0);  // x below x_min, theta below -pi
  SafetyVerdict v = safety.check(0.001, freshFrame(), below, Vec2(-0.5, -0.5));
  EXPECT_TRUE(v.ok());  // not a fault: the axis may be driven back
  EXPECT_EQ(v.duty, Vec2(0.0, 0.0));
  EXPECT_EQ(v.inhibited, kInhibitXNegative | kInhibitThetaNegative);
  v = safety.check(0.002, freshFrame(), below, Vec2(0.5, 0.5));
  EXPECT_EQ(v.duty, Vec2(0.5, 0.5));  // inwards is allowed
  EXPECT_EQ(v.inhibited, 0);
  const Vec4 above(0.6, 4.0, 0.0, 0.0);
  v = safety.check(0.003, freshFrame(), above, Vec2(0.5, 0.5));
  EXPECT_EQ(v.duty, Vec2(0.0, 0.0));
  EXPECT_EQ(v.inhibited, kInhibitXPositive | kInhibitThetaPositive);
}

TEST(SafetySupervisor, SwingBeyondTheLimitLatchesAFault) {
  SafetySupervisor safety;
  safety.reset(0.0);
  Vec4 q = kInside;
  q[kBeta] = 29.0 * M_PI / 180.0;
  EXPECT_TRUE(safety.check(0.001, freshFrame(), q, Vec2(0.5, 0.5)).ok());
  q[kBeta] = -31.0 * M_PI / 180.0;
  SafetyVerdict v = safety.check(0.002, freshFrame(), q, Vec2(0.5, 0.5));
  EXPECT_EQ(v.fault, FaultCode::kSwingLimit);
  EXPECT_EQ(v.duty, Vec2::Zero());
  // Latched: the swing dying down does not release it, only reset() does.
  v = safety.check(0.003, freshFrame(), kInside, Vec2(0.5, 0.5));
  EXPECT_EQ(v.fault, FaultCode::kSwingLimit);
  EXPECT_EQ(v.duty, Vec2::Zero());
  safety.reset(0.003);
  EXPECT_TRUE(safety.check(0.004, freshFrame(), kInside, Vec2(0.5, 0.5)).ok());
}

TEST(SafetySupervisor, LimitSwitchAndDeviceFlagsLatch) {
  for (std::uint32_t flag : {kLimitXMin, kLimitXMax, kLimitThetaMin, kLimitThetaMax}) {
    SafetySupervisor safety;
    safety.reset(0.0);
    const SafetyVerdict v = safety.check(0.001, freshFrame(flag), kInside, Vec2(0.5, 0.5));
    EXPECT_EQ(v.fault, FaultCode::kLimitSwitch) << "flag " << flag;
    EXPECT_EQ(v.duty, Vec2::Zero());
  }
  SafetySupervisor safety;
  safety.reset(0.0);
  EXPECT_EQ(safety.check(0.001, freshFrame(kDeviceFault), kInside, Vec2::Zero()).fault,
            FaultCode::kDeviceFault);
}

TEST(SafetySupervisor, AfterResetTheAxisCanBeDrivenOffTheSwitchButNotFurtherOn) {
  SafetySupervisor safety;
  safety.reset(0.0);
  ASSERT_EQ(safety.check(0.001, freshFrame(kLimitXMax), kInside, Vec2(0.5, 0.0)).fault,
            FaultCode::kLimitSwitch);
  safety.reset(0.002);  // the operator resets while the trolley sits on the switch
  SafetyVerdict v = safety.check(0.003, freshFrame(kLimitXMax), kInside, Vec2(0.5, 0.3));
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v.duty, Vec2(0.0, 0.3));  // further onto the switch: cut; the jib is free
  EXPECT_TRUE(v.inhibited & kInhibitXPositive);
  v = safety.check(0.004, freshFrame(kLimitXMax), kInside, Vec2(-0.5, 0.0));
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v.duty, Vec2(-0.5, 0.0));  // back off it: allowed
  // Another switch closing is a fault at once.
  EXPECT_EQ(
      safety.check(0.005, freshFrame(kLimitXMax | kLimitThetaMin), kInside, Vec2::Zero()).fault,
      FaultCode::kLimitSwitch);
}

TEST(SafetySupervisor, ASwitchThatOpenedAfterTheResetIsWatchedAgain) {
  SafetySupervisor safety;
  safety.reset(0.0);
  ASSERT_FALSE(safety.check(0.001, freshFrame(kLimitXMin), kInside, Vec2::Zero()).ok());
  safety.reset(0.002);
  ASSERT_TRUE(safety.check(0.003, freshFrame(kLimitXMin), kInside, Vec2(0.5, 0.0)).ok());
  ASSERT_TRUE(safety.check(0.004, freshFrame(), kInside, Vec2(0.5, 0.0)).ok());  // off it
  EXPECT_EQ(safety.check(0.005, freshFrame(kLimitXMin), kInside, Vec2::Zero()).fault,
            FaultCode::kLimitSwitch);
}

TEST(SafetySupervisor, AResetOfAnotherFaultToleratesNoSwitch) {
  SafetySupervisor safety;
  safety.reset(0.0);
  safety.latch(FaultCode::kEmergencyStop);
  ASSERT_FALSE(safety.check(0.001, freshFrame(kLimitXMax), kInside, Vec2::Zero()).ok());
  safety.reset(0.002);
  EXPECT_EQ(safety.check(0.003, freshFrame(kLimitXMax), kInside, Vec2::Zero()).fault,
            FaultCode::kLimitSwitch);
}

TEST(SafetySupervisor, ANewRunToleratesNoSwitchAndALaterSwitchIsNotTolerated) {
  SafetySupervisor safety;
  safety.reset(0.0);
  ASSERT_FALSE(safety.check(0.001, freshFrame(kLimitXMax), kInside, Vec2::Zero()).ok());
  ASSERT_FALSE(safety.check(0.002, freshFrame(kLimitXMax | kLimitThetaMax), kInside,
                            Vec2::Zero())
                   .ok());  // the jib coasted onto its switch after the fault latched
  safety.reset(0.003);      // tolerates x-max, which caused the fault, not theta-max
  EXPECT_EQ(
      safety.check(0.004, freshFrame(kLimitXMax | kLimitThetaMax), kInside, Vec2::Zero()).fault,
      FaultCode::kLimitSwitch);
  safety.restart(0.005);  // a new run: nobody acknowledged the switch
  EXPECT_EQ(safety.check(0.006, freshFrame(kLimitXMax), kInside, Vec2::Zero()).fault,
            FaultCode::kLimitSwitch);
}

TEST(SafetySupervisor, SensorWatchdogFiresAtTwentyMillisecondsOfSilence) {
  SafetySupervisor safety;
  safety.reset(0.0);
  SensorFrame stale;  // fresh = false
  ASSERT_TRUE(safety.check(0.100, freshFrame(), kInside, Vec2(0.5, 0.5)).ok());
  for (int ms = 1; ms < 20; ++ms)
    ASSERT_TRUE(safety.check(0.100 + ms * 0.001, stale, kInside, Vec2(0.5, 0.5)).ok()) << ms;
  const SafetyVerdict v = safety.check(0.120, stale, kInside, Vec2(0.5, 0.5));
  EXPECT_EQ(v.fault, FaultCode::kSensorTimeout);
  EXPECT_EQ(v.duty, Vec2::Zero());
}

TEST(SafetySupervisor, KeepsTheFirstReasonAndRejectsNonFiniteValues) {
  SafetySupervisor safety;
  safety.reset(0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(safety.check(0.001, freshFrame(), kInside, Vec2(nan, 0.0)).fault,
            FaultCode::kNonFiniteCommand);
  safety.latch(FaultCode::kEmergencyStop);
  EXPECT_EQ(safety.latched(), FaultCode::kNonFiniteCommand);
  safety.reset(0.002);
  EXPECT_EQ(safety.check(0.003, freshFrame(), Vec4(nan, 0, 0, 0), Vec2::Zero()).fault,
            FaultCode::kNonFiniteMeasurement);
}

// A device starts with its watchdog tripped until the first command: with the drives
// off that is the expected state, with them on it is a fault.
TEST(SafetySupervisor, DeviceWatchdogFaultsOnlyWhileTheDrivesAreOn) {
  SafetySupervisor safety;
  safety.reset(0.0);
  EXPECT_TRUE(safety.check(0.001, freshFrame(kDeviceWatchdog), kInside, Vec2::Zero(), false).ok());
  EXPECT_EQ(safety.latched(), FaultCode::kNone);
  const SafetyVerdict v =
      safety.check(0.002, freshFrame(kDeviceWatchdog), kInside, Vec2(0.5, 0.5), true);
  EXPECT_EQ(v.fault, FaultCode::kDeviceWatchdog);
  EXPECT_EQ(v.duty, Vec2::Zero());
}

}  // namespace
}  // namespace cranelab
