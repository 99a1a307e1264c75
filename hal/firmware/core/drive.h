#pragma once
// Duty -> PWM compare value and direction pin, and the limit-switch cut.
#include <array>
#include <cstdint>

#include "board.h"

namespace cranelab::firmware {

/// The wire duty (docs/serial-protocol.md 4.4: +-32767 = +-1.0; -32768 reads as -1.0) as a
/// compare value in [0, period], rounded to the nearest (ties up), and the direction:
/// positive duty drives towards increasing counts (reverse = false).
DriveOutput dutyToPwm(std::int16_t duty, std::uint32_t period);

/// The duties [x, theta] with every component that drives towards a closed limit switch
/// set to zero (x: negative into kFlagLimitXMin, positive into kFlagLimitXMax; theta
/// likewise). The duty away from a closed switch stays, so the axis can be driven off it.
std::array<std::int16_t, 2> cutTowardsClosedSwitches(std::array<std::int16_t, 2> duty,
                                                     std::uint32_t switch_flags);

}  // namespace cranelab::firmware
