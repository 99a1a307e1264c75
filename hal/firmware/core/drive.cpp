#include "drive.h"

namespace cranelab::firmware {

DriveOutput dutyToPwm(std::int16_t duty, std::uint32_t period) {
  constexpr std::uint64_t kFull = 32767;
  const std::int32_t d = duty;
  std::uint64_t magnitude = static_cast<std::uint64_t>(d < 0 ? -d : d);
  if (magnitude > kFull) magnitude = kFull;  // -32768 is -1.0
  const std::uint64_t compare = (magnitude * period + kFull / 2) / kFull;
  return {static_cast<std::uint32_t>(compare > period ? period : compare), d < 0};
}

std::array<std::int16_t, 2> cutTowardsClosedSwitches(std::array<std::int16_t, 2> duty,
                                                     std::uint32_t switch_flags) {
  if ((switch_flags & kFlagLimitXMin) && duty[0] < 0) duty[0] = 0;
  if ((switch_flags & kFlagLimitXMax) && duty[0] > 0) duty[0] = 0;
  if ((switch_flags & kFlagLimitThetaMin) && duty[1] < 0) duty[1] = 0;
  if ((switch_flags & kFlagLimitThetaMax) && duty[1] > 0) duty[1] = 0;
  return duty;
}

}  // namespace cranelab::firmware
