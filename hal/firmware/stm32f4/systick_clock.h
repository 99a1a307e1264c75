#pragma once
// The device clock: SysTick at 1 kHz on the processor clock, counting milliseconds in its
// interrupt; nowUs() adds the microseconds of the current millisecond from SysTick's
// down-counter. Monotonic, 64 bits (no wrap in 584 000 years).
#include <cstdint>

namespace cranelab::firmware::stm32f4 {

class SysTickClock {
 public:
  /// Starts SysTick: one interrupt per ms of a cpu_hz processor clock.
  void start(std::uint32_t cpu_hz, std::uint8_t priority);
  /// From SysTick_Handler.
  void onTick() { ms_ = ms_ + 1; }
  std::uint64_t nowUs() const;
  std::uint64_t nowMs() const { return ms_; }

 private:
  volatile std::uint64_t ms_ = 0;
  std::uint32_t ticks_per_ms_ = 1;
  std::uint32_t ticks_per_us_ = 1;
  mutable std::uint64_t last_us_ = 0;
};

}  // namespace cranelab::firmware::stm32f4
