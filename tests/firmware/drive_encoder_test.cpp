// Duty -> PWM compare and direction, the limit-switch cut, the encoder scaling and the
// 16-bit encoder timers extended to 32 bits.
#include <gtest/gtest.h>

#include <cstdint>

#include "drive.h"
#include "encoder.h"

namespace cranelab::firmware {
namespace {

TEST(DutyToPwm, ScalesRoundsSaturatesAndSetsTheDirection) {
  EXPECT_EQ(dutyToPwm(0, 4500), (DriveOutput{0, false}));
  EXPECT_EQ(dutyToPwm(32767, 4500), (DriveOutput{4500, false}));
  EXPECT_EQ(dutyToPwm(-32767, 4500), (DriveOutput{4500, true}));
  EXPECT_EQ(dutyToPwm(-32768, 4500), (DriveOutput{4500, true})) << "-32768 is -1.0";
  EXPECT_EQ(dutyToPwm(16384, 4500), (DriveOutput{2250, false}));  // 2250.07
  EXPECT_EQ(dutyToPwm(-1, 4500), (DriveOutput{0, true}));         // 0.137 rounds to 0
  EXPECT_EQ(dutyToPwm(4, 4500), (DriveOutput{1, false}));         // 0.549 rounds to 1
  EXPECT_EQ(dutyToPwm(32767, 0xFFFFFFFFu).compare, 0xFFFFFFFFu) << "no overflow";
  for (int d = -32768; d <= 32767; d += 97) {
    const DriveOutput out = dutyToPwm(static_cast<std::int16_t>(d), 1000);
    ASSERT_LE(out.compare, 1000u) << d;
  }
}

TEST(CutTowardsClosedSwitches, CutsOnlyTheDutyIntoAClosedSwitch) {
  using D = std::array<std::int16_t, 2>;
  EXPECT_EQ(cutTowardsClosedSwitches({100, -100}, 0), (D{100, -100}));
  EXPECT_EQ(cutTowardsClosedSwitches({100, -100}, kFlagLimitXMax), (D{0, -100}));
  EXPECT_EQ(cutTowardsClosedSwitches({-100, -100}, kFlagLimitXMax), (D{-100, -100}));
  EXPECT_EQ(cutTowardsClosedSwitches({-100, 100}, kFlagLimitXMin), (D{0, 100}));
  EXPECT_EQ(cutTowardsClosedSwitches({-100, -100}, kFlagLimitThetaMin), (D{-100, 0}));
  EXPECT_EQ(cutTowardsClosedSwitches({-100, 100}, kFlagLimitThetaMax), (D{-100, 0}));
  EXPECT_EQ(cutTowardsClosedSwitches({100, 100}, kLimitSwitchFlags), (D{0, 0}));
}

TEST(EncoderScaling, RoundsTiesAwayFromZeroAndSaturates) {
  EXPECT_EQ(scaleCount(5, {1, 2, 0}), 3);    // 2.5
  EXPECT_EQ(scaleCount(-5, {1, 2, 0}), -3);  // -2.5
  EXPECT_EQ(scaleCount(1, {1, 2, 0}), 1);    // 0.5
  EXPECT_EQ(scaleCount(-1, {1, 2, 0}), -1);
  EXPECT_EQ(scaleCount(1, {1, 4, 0}), 0);  // 0.25
  EXPECT_EQ(scaleCount(3, {1, 4, 0}), 1);  // 0.75
  EXPECT_EQ(scaleCount(-3, {1, 4, 0}), -1);
  EXPECT_EQ(scaleCount(7, {1, 1, -1000}), -993);
  EXPECT_EQ(scaleCount(INT32_MAX, {4, 1, 0}), INT32_MAX);
  EXPECT_EQ(scaleCount(INT32_MIN, {4, 1, 0}), INT32_MIN);
  EXPECT_EQ(scaleCounts({1, 2, 3, 4}, EncoderScaling{}), (std::array<std::int32_t, 4>{1, 2, 3, 4}));
}

TEST(EncoderExtender16, FollowsTheTimerAcrossItsWrapBothWays) {
  EncoderExtender16 e(65530);
  EXPECT_EQ(e.update(65535), 5);
  EXPECT_EQ(e.update(4), 10);     // wrapped forwards
  EXPECT_EQ(e.update(65534), 4);  // and back
  EXPECT_EQ(e.update(65534 - 30000), -29996);
  std::int32_t expected = -29996;
  std::uint16_t raw = 65534 - 30000;
  for (int k = 0; k < 100; ++k) {  // 100 x 30000 counts forwards: far beyond 16 bits
    raw = static_cast<std::uint16_t>(raw + 30000);
    expected += 30000;
    ASSERT_EQ(e.update(raw), expected);
  }
}

}  // namespace
}  // namespace cranelab::firmware
