#pragma once
// The STM32F4 registers the firmware uses, from the reference manuals (RM0390 for the
// STM32F446, RM0090 for the STM32F405; the blocks below are at the same addresses and
// have the same layout in both). No vendor library: plain volatile accesses.
#include <cstdint>

namespace cranelab::firmware::stm32f4 {

using Reg = volatile std::uint32_t;

inline Reg& reg(std::uintptr_t address) {
  return *reinterpret_cast<Reg*>(address);
}

// ---- base addresses (RM0390 2.2.2) ----
inline constexpr std::uintptr_t kTim2 = 0x40000000;
inline constexpr std::uintptr_t kTim3 = 0x40000400;
inline constexpr std::uintptr_t kTim4 = 0x40000800;
inline constexpr std::uintptr_t kTim5 = 0x40000C00;
inline constexpr std::uintptr_t kUsart2 = 0x40004400;
inline constexpr std::uintptr_t kPwr = 0x40007000;
inline constexpr std::uintptr_t kTim1 = 0x40010000;
inline constexpr std::uintptr_t kUsart1 = 0x40011000;
inline constexpr std::uintptr_t kSyscfg = 0x40013800;
inline constexpr std::uintptr_t kExti = 0x40013C00;
inline constexpr std::uintptr_t kGpioA = 0x40020000;
inline constexpr std::uintptr_t kGpioB = 0x40020400;
inline constexpr std::uintptr_t kGpioC = 0x40020800;
inline constexpr std::uintptr_t kRcc = 0x40023800;
inline constexpr std::uintptr_t kFlash = 0x40023C00;

// ---- RCC (RM0390 6.3) ----
namespace rcc {
inline constexpr std::uintptr_t CR = kRcc + 0x00;
inline constexpr std::uintptr_t PLLCFGR = kRcc + 0x04;
inline constexpr std::uintptr_t CFGR = kRcc + 0x08;
inline constexpr std::uintptr_t AHB1ENR = kRcc + 0x30;
inline constexpr std::uintptr_t APB1ENR = kRcc + 0x40;
inline constexpr std::uintptr_t APB2ENR = kRcc + 0x44;
}  // namespace rcc

namespace flash {
inline constexpr std::uintptr_t ACR = kFlash + 0x00;
}

// ---- GPIO (RM0390 7.4) ----
struct Gpio {
  std::uintptr_t base;
  Reg& MODER() const { return reg(base + 0x00); }
  Reg& OTYPER() const { return reg(base + 0x04); }
  Reg& OSPEEDR() const { return reg(base + 0x08); }
  Reg& PUPDR() const { return reg(base + 0x0C); }
  Reg& IDR() const { return reg(base + 0x10); }
  Reg& ODR() const { return reg(base + 0x14); }
  Reg& BSRR() const { return reg(base + 0x18); }
  Reg& AFR(int i) const { return reg(base + 0x20 + 4 * static_cast<std::uintptr_t>(i)); }

  enum Mode : std::uint32_t { kInput = 0, kOutput = 1, kAlternate = 2, kAnalog = 3 };
  enum Pull : std::uint32_t { kNoPull = 0, kPullUp = 1, kPullDown = 2 };
  void mode(int pin, Mode m) const {
    MODER() = (MODER() & ~(3u << (2 * pin))) | (static_cast<std::uint32_t>(m) << (2 * pin));
  }
  void pull(int pin, Pull p) const {
    PUPDR() = (PUPDR() & ~(3u << (2 * pin))) | (static_cast<std::uint32_t>(p) << (2 * pin));
  }
  void fast(int pin) const { OSPEEDR() = OSPEEDR() | (3u << (2 * pin)); }
  void alternate(int pin, std::uint32_t af) const {
    Reg& afr = AFR(pin / 8);
    const int shift = 4 * (pin % 8);
    afr = (afr & ~(0xFu << shift)) | (af << shift);
    mode(pin, kAlternate);
  }
  void set(int pin, bool high) const { BSRR() = high ? (1u << pin) : (1u << (pin + 16)); }
  bool read(int pin) const { return (IDR() >> pin) & 1u; }
};

inline constexpr Gpio kPortA{kGpioA};
inline constexpr Gpio kPortB{kGpioB};
inline constexpr Gpio kPortC{kGpioC};

// ---- timers (RM0390 16-18) ----
struct Timer {
  std::uintptr_t base;
  Reg& CR1() const { return reg(base + 0x00); }
  Reg& SMCR() const { return reg(base + 0x08); }
  Reg& DIER() const { return reg(base + 0x0C); }
  Reg& SR() const { return reg(base + 0x10); }
  Reg& EGR() const { return reg(base + 0x14); }
  Reg& CCMR1() const { return reg(base + 0x18); }
  Reg& CCMR2() const { return reg(base + 0x1C); }
  Reg& CCER() const { return reg(base + 0x20); }
  Reg& CNT() const { return reg(base + 0x24); }
  Reg& PSC() const { return reg(base + 0x28); }
  Reg& ARR() const { return reg(base + 0x2C); }
  Reg& CCR(int ch) const { return reg(base + 0x30 + 4 * static_cast<std::uintptr_t>(ch)); }
  Reg& BDTR() const { return reg(base + 0x44); }
};

// ---- USART (RM0390 25.6) ----
struct Usart {
  std::uintptr_t base;
  Reg& SR() const { return reg(base + 0x00); }
  Reg& DR() const { return reg(base + 0x04); }
  Reg& BRR() const { return reg(base + 0x08); }
  Reg& CR1() const { return reg(base + 0x0C); }
  Reg& CR2() const { return reg(base + 0x10); }
  Reg& CR3() const { return reg(base + 0x14); }
};
namespace usart_bits {
inline constexpr std::uint32_t kSrOre = 1u << 3;
inline constexpr std::uint32_t kSrRxne = 1u << 5;
inline constexpr std::uint32_t kSrTc = 1u << 6;
inline constexpr std::uint32_t kSrTxe = 1u << 7;
inline constexpr std::uint32_t kCr1Re = 1u << 2;
inline constexpr std::uint32_t kCr1Te = 1u << 3;
inline constexpr std::uint32_t kCr1Rxneie = 1u << 5;
inline constexpr std::uint32_t kCr1Txeie = 1u << 7;
inline constexpr std::uint32_t kCr1Over8 = 1u << 15;
inline constexpr std::uint32_t kCr1Ue = 1u << 13;
}  // namespace usart_bits

// ---- SYSCFG / EXTI (RM0390 8, 10) ----
namespace syscfg {
inline constexpr std::uintptr_t EXTICR1 = kSyscfg + 0x08;
}
namespace exti {
inline constexpr std::uintptr_t IMR = kExti + 0x00;
inline constexpr std::uintptr_t RTSR = kExti + 0x08;
inline constexpr std::uintptr_t FTSR = kExti + 0x0C;
inline constexpr std::uintptr_t PR = kExti + 0x14;
}  // namespace exti

// ---- Cortex-M4 core (ARMv7-M ARM, PM0214) ----
namespace scb {
inline constexpr std::uintptr_t CPACR = 0xE000ED88;
inline constexpr std::uintptr_t AIRCR = 0xE000ED0C;
}  // namespace scb
namespace systick {
inline constexpr std::uintptr_t CTRL = 0xE000E010;
inline constexpr std::uintptr_t LOAD = 0xE000E014;
inline constexpr std::uintptr_t VAL = 0xE000E018;
inline constexpr std::uint32_t kEnable = 1u << 0;
inline constexpr std::uint32_t kTickInt = 1u << 1;
inline constexpr std::uint32_t kProcessorClock = 1u << 2;
inline constexpr std::uint32_t kCountFlag = 1u << 16;
}  // namespace systick
namespace nvic {
inline void enable(int irq) {
  reg(0xE000E100 + 4 * static_cast<std::uintptr_t>(irq / 32)) = 1u << (irq % 32);
}
inline void priority(int irq, std::uint8_t prio) {
  *reinterpret_cast<volatile std::uint8_t*>(0xE000E400 + static_cast<std::uintptr_t>(irq)) = prio;
}
}  // namespace nvic

// Interrupt numbers (RM0390 table 38; RM0090 table 61: the same for these).
inline constexpr int kIrqExti0 = 6;
inline constexpr int kIrqExti1 = 7;
inline constexpr int kIrqExti2 = 8;
inline constexpr int kIrqExti3 = 9;
inline constexpr int kIrqUsart1 = 37;
inline constexpr int kIrqUsart2 = 38;

inline void disableInterrupts() {
  asm volatile("cpsid i" ::: "memory");
}
inline void enableInterrupts() {
  asm volatile("cpsie i" ::: "memory");
}
/// Interrupts off for its lifetime, restored as they were (nesting is safe).
class CriticalSection {
 public:
  CriticalSection() {
    asm volatile("mrs %0, primask" : "=r"(primask_)::"memory");
    disableInterrupts();
  }
  ~CriticalSection() { asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  std::uint32_t primask_ = 0;
};

}  // namespace cranelab::firmware::stm32f4
