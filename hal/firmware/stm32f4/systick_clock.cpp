#include "systick_clock.h"

#include "registers.h"

namespace cranelab::firmware::stm32f4 {

namespace {
constexpr std::uintptr_t kIcsr = 0xE000ED04;
constexpr std::uint32_t kPendStSet = 1u << 26;
constexpr std::uintptr_t kShpr3 = 0xE000ED20;
}  // namespace

void SysTickClock::start(std::uint32_t cpu_hz, std::uint8_t priority) {
  ticks_per_ms_ = cpu_hz / 1000;
  ticks_per_us_ = cpu_hz / 1000000;
  reg(systick::LOAD) = ticks_per_ms_ - 1;
  reg(systick::VAL) = 0;
  reg(kShpr3) = (reg(kShpr3) & 0x00FFFFFFu) | (static_cast<std::uint32_t>(priority) << 24);
  reg(systick::CTRL) = systick::kEnable | systick::kTickInt | systick::kProcessorClock;
}

std::uint64_t SysTickClock::nowUs() const {
  for (;;) {
    CriticalSection lock;
    const std::uint64_t ms = ms_;
    const std::uint32_t val = reg(systick::VAL);
    // The counter reloaded but its interrupt is not taken yet (interrupts off here, or the
    // few cycles before it is): the millisecond has passed all the same.
    const bool pending = (reg(kIcsr) & kPendStSet) != 0;
    const std::uint32_t elapsed = ticks_per_ms_ - 1 - val;
    std::uint64_t us = ms * 1000 + elapsed / ticks_per_us_;
    if (pending && val > ticks_per_ms_ / 2) us += 1000;
    if (us >= last_us_) {
      last_us_ = us;
      return us;
    }
    return last_us_;  // never backwards
  }
}

}  // namespace cranelab::firmware::stm32f4
