// The CraneLab firmware on a Nucleo-F446RE (STM32F446RE), the reference board of
// docs/firmware.md: the pin map is there and in the constants below.
//
//   clock     HSI 16 MHz -> PLL 168 MHz (AHB 168, APB1 42, APB2 84; timers 84 / 168 MHz)
//   USART2    PA2 TX, PA3 RX (AF7): the ST-LINK's virtual COM port, 921 600 baud 8N1
//   encoders  x: TIM2 (32 bit) PA15/PB3, theta: TIM5 (32 bit) PA0/PA1,
//             alpha: TIM3 (16 bit) PA6/PA7, beta: TIM4 (16 bit) PB6/PB7; quadrature x4
//   PWM       TIM1 CH1 PA8 (x), CH2 PA9 (theta), 20 kHz; direction PB4 (x), PB5 (theta)
//   switches  PC0 x min, PC1 x max, PC2 theta min, PC3 theta max: normally closed to GND,
//             pulled up, so an open switch or a broken wire reads as "at the limit"; EXTI0-3
//             on both edges cut the duty towards a switch from the interrupt
//   faults    PC4 / PC5: the x / theta amplifier's fault output, active low
//   LED       PA5 (LD2): on while a host is linked
//   IWDG      20 ms: a main loop that stops resets the chip (the drives' pins float then:
//             the amplifiers' PWM inputs need pull-downs, docs/firmware.md)
#include <array>
#include <cstdint>

#include "device.h"
#include "encoder.h"
#include "registers.h"
#include "systick_clock.h"
#include "uart.h"

extern "C" void firmwareSafeState();

namespace cranelab::firmware::stm32f4 {
namespace {

constexpr std::uint32_t kCpuHz = 168'000'000;
constexpr std::uint32_t kApb1Hz = kCpuHz / 4;
constexpr std::uint32_t kBaud = 921'600;
constexpr std::uint32_t kPwmPeriod = 8400;  // TIM1 at 168 MHz: 20 kHz
constexpr Timer kPwmTimer{kTim1};
constexpr Timer kEncoderX{kTim2};
constexpr Timer kEncoderTheta{kTim5};
constexpr Timer kEncoderAlpha{kTim3};
constexpr Timer kEncoderBeta{kTim4};
constexpr int kDirX = 4;      // PB4
constexpr int kDirTheta = 5;  // PB5
constexpr int kLed = 5;       // PA5
constexpr std::uintptr_t kIwdg = 0x40003000;
constexpr std::uintptr_t kUid = 0x1FFF7A10;

// Interrupt priorities (lower is more urgent): switches, then the UART, then SysTick.
constexpr std::uint8_t kPrioSwitch = 0x00;
constexpr std::uint8_t kPrioUart = 0x40;
constexpr std::uint8_t kPrioTick = 0x80;

void startClocks() {
  reg(rcc::APB1ENR) = reg(rcc::APB1ENR) | (1u << 28);                // PWREN
  reg(kPwr + 0x00) = (reg(kPwr + 0x00) & ~(3u << 14)) | (3u << 14);  // VOS scale 1
  reg(flash::ACR) = 5u | (1u << 8) | (1u << 9) | (1u << 10);         // 5 WS, caches
  reg(rcc::CR) = reg(rcc::CR) | 1u;                                  // HSION
  while ((reg(rcc::CR) & (1u << 1)) == 0) {
  }
  // PLL from HSI: M 16 (1 MHz), N 336, P 2 (168 MHz), Q 7 (48 MHz), R 2.
  reg(rcc::PLLCFGR) = 16u | (336u << 6) | (0u << 16) | (0u << 22) | (7u << 24) | (2u << 28);
  reg(rcc::CR) = reg(rcc::CR) | (1u << 24);  // PLLON
  while ((reg(rcc::CR) & (1u << 25)) == 0) {
  }
  // AHB /1, APB1 /4 (42 MHz), APB2 /2 (84 MHz), then switch to the PLL.
  reg(rcc::CFGR) = (5u << 10) | (4u << 13) | 2u;
  while (((reg(rcc::CFGR) >> 2) & 3u) != 2u) {
  }
}

void startEncoder(const Timer& t, std::uint32_t arr) {
  t.CR1() = 0;
  t.PSC() = 0;
  t.ARR() = arr;
  t.CCMR1() = (1u << 0) | (3u << 4) | (1u << 8) | (3u << 12);  // IC1 <- TI1, IC2 <- TI2, filter 3
  t.CCER() = 0;                                                // both rising: no inversion
  t.SMCR() = 3u;                                               // encoder mode 3: x4
  t.CNT() = 0;
  t.CR1() = 1u;  // CEN
}

class NucleoBoard final : public Board {
 public:
  void start() {
    reg(rcc::AHB1ENR) = reg(rcc::AHB1ENR) | 0x7u;                    // GPIOA-C
    reg(rcc::APB1ENR) = reg(rcc::APB1ENR) | 0xFu | (1u << 17);       // TIM2-5, USART2
    reg(rcc::APB2ENR) = reg(rcc::APB2ENR) | (1u << 0) | (1u << 14);  // TIM1, SYSCFG
    asm volatile("dsb" ::: "memory");
    startPwm();
    // Encoders.
    kPortA.alternate(15, 1);
    kPortB.alternate(3, 1);
    kPortA.alternate(0, 2);
    kPortA.alternate(1, 2);
    kPortA.alternate(6, 2);
    kPortA.alternate(7, 2);
    kPortB.alternate(6, 2);
    kPortB.alternate(7, 2);
    startEncoder(kEncoderX, 0xFFFFFFFFu);
    startEncoder(kEncoderTheta, 0xFFFFFFFFu);
    startEncoder(kEncoderAlpha, 0xFFFFu);
    startEncoder(kEncoderBeta, 0xFFFFu);
    alpha_ = EncoderExtender16(static_cast<std::uint16_t>(kEncoderAlpha.CNT()));
    beta_ = EncoderExtender16(static_cast<std::uint16_t>(kEncoderBeta.CNT()));
    // Switches and fault inputs, pulled up.
    for (int pin = 0; pin <= 5; ++pin) {
      kPortC.mode(pin, Gpio::kInput);
      kPortC.pull(pin, Gpio::kPullUp);
    }
    kPortA.mode(kLed, Gpio::kOutput);
    // USART2 on PA2/PA3.
    kPortA.alternate(2, 7);
    kPortA.alternate(3, 7);
    kPortA.pull(3, Gpio::kPullUp);
    uart_.start(InterruptUart::brrFor(kApb1Hz, kBaud), kIrqUsart2, kPrioUart);
    clock_.start(kCpuHz, kPrioTick);
  }

  void startSwitchInterrupts() {
    reg(syscfg::EXTICR1) = 0x2222u;  // EXTI0-3 <- PC0-PC3
    reg(exti::RTSR) = reg(exti::RTSR) | 0xFu;
    reg(exti::FTSR) = reg(exti::FTSR) | 0xFu;
    reg(exti::PR) = 0xFu;
    reg(exti::IMR) = reg(exti::IMR) | 0xFu;
    for (int irq : {kIrqExti0, kIrqExti1, kIrqExti2, kIrqExti3}) {
      nvic::priority(irq, kPrioSwitch);
      nvic::enable(irq);
    }
  }

  static void startIndependentWatchdog() {
    reg(kIwdg + 0x00) = 0xCCCCu;  // start (LSI on)
    reg(kIwdg + 0x00) = 0x5555u;  // unlock PR, RLR
    reg(kIwdg + 0x04) = 0u;       // /4: 8 kHz
    reg(kIwdg + 0x08) = 160u;     // 20 ms
    reg(kIwdg + 0x00) = 0xAAAAu;
  }
  static void feedIndependentWatchdog() { reg(kIwdg + 0x00) = 0xAAAAu; }

  static std::uint32_t deviceId() { return reg(kUid) ^ reg(kUid + 4) ^ reg(kUid + 8); }

  // ---- Board ----
  std::uint64_t nowUs() override { return clock_.nowUs(); }
  std::size_t uartRead(std::uint8_t* out, std::size_t capacity) override {
    return uart_.read(out, capacity);
  }
  bool uartSend(const std::uint8_t* bytes, std::size_t n) override { return uart_.send(bytes, n); }
  std::array<std::int32_t, 4> readEncoders() override {
    CriticalSection lock;  // the same instant for all four, and not torn by the tick's update
    return {static_cast<std::int32_t>(kEncoderX.CNT()),
            static_cast<std::int32_t>(kEncoderTheta.CNT()),
            alpha_.update(static_cast<std::uint16_t>(kEncoderAlpha.CNT())),
            beta_.update(static_cast<std::uint16_t>(kEncoderBeta.CNT()))};
  }
  std::uint32_t pwmPeriod() const override { return kPwmPeriod; }
  void setDrives(const DriveOutputs& out) override {
    // The hardware gate: whatever the core computed, a channel that drives towards a
    // switch closed now is not switched on (the EXTI may have fired since the core read).
    CriticalSection lock;
    const std::uint32_t closed = limitSwitches();
    setChannel(0, kDirX, out[0], closed & kFlagLimitXMin, closed & kFlagLimitXMax);
    setChannel(1, kDirTheta, out[1], closed & kFlagLimitThetaMin, closed & kFlagLimitThetaMax);
  }
  std::uint32_t limitSwitches() override {
    const std::uint32_t idr = kPortC.IDR();
    return idr & kLimitSwitchFlags;  // PC0..PC3 high (open) = bits 0..3 = kFlagLimit*
  }
  FaultInputs faultInputs() override {
    const std::uint32_t idr = kPortC.IDR();
    FaultInputs f;
    f.amplifier = (idr & ((1u << 4) | (1u << 5))) != ((1u << 4) | (1u << 5));
    f.amplifier_detail = ((idr >> 4) & 1u ? 0u : 1u) | ((idr >> 5) & 1u ? 0u : 2u);
    return f;
  }

  void onTick() {
    clock_.onTick();
    alpha_.update(static_cast<std::uint16_t>(kEncoderAlpha.CNT()));
    beta_.update(static_cast<std::uint16_t>(kEncoderBeta.CNT()));
  }
  void onUart() { uart_.onInterrupt(); }
  void showLinked(bool linked) { kPortA.set(kLed, linked); }

  static void safeState() {
    kPwmTimer.CCR(0) = 0;
    kPwmTimer.CCR(1) = 0;
    // And the pins themselves low, in case the timer is what failed.
    kPortA.BSRR() = (1u << (8 + 16)) | (1u << (9 + 16));
    kPortA.mode(8, Gpio::kOutput);
    kPortA.mode(9, Gpio::kOutput);
  }

 private:
  void startPwm() {
    kPortA.BSRR() = (1u << (8 + 16)) | (1u << (9 + 16));
    kPortB.BSRR() = (1u << (kDirX + 16)) | (1u << (kDirTheta + 16));
    kPortB.mode(kDirX, Gpio::kOutput);
    kPortB.mode(kDirTheta, Gpio::kOutput);
    const Timer& t = kPwmTimer;
    t.CR1() = 0;
    t.PSC() = 0;
    t.ARR() = kPwmPeriod - 1;
    t.CCR(0) = 0;
    t.CCR(1) = 0;
    t.CCMR1() = (6u << 4) | (1u << 3) | (6u << 12) | (1u << 11);  // PWM mode 1, preload
    t.CCER() = (1u << 0) | (1u << 4);                             // CC1E, CC2E
    t.BDTR() = 1u << 15;                                          // MOE
    t.EGR() = 1u;                                                 // load the registers
    t.CR1() = (1u << 7) | 1u;                                     // ARPE, CEN
    kPortA.alternate(8, 1);
    kPortA.alternate(9, 1);
    kPortA.fast(8);
    kPortA.fast(9);
  }

  static void setChannel(int ch, int dir_pin, const DriveOutput& out, bool min_closed,
                         bool max_closed) {
    const bool blocked = out.reverse ? min_closed : max_closed;
    const std::uint32_t compare =
        blocked ? 0u : (out.compare > kPwmPeriod ? kPwmPeriod : out.compare);
    const bool dir_now = (kPortB.ODR() >> dir_pin) & 1u;
    if (dir_now != out.reverse) {
      kPwmTimer.CCR(ch) = 0;  // never drive the old direction with the new duty
      kPortB.set(dir_pin, out.reverse);
    }
    kPwmTimer.CCR(ch) = compare;
  }

  SysTickClock clock_;
  InterruptUart uart_{kUsart2};
  EncoderExtender16 alpha_;
  EncoderExtender16 beta_;
};

NucleoBoard g_board;
Device* g_device = nullptr;

}  // namespace
}  // namespace cranelab::firmware::stm32f4

using cranelab::firmware::stm32f4::g_board;
using cranelab::firmware::stm32f4::g_device;

extern "C" {
void firmwareSafeState() {
  cranelab::firmware::stm32f4::NucleoBoard::safeState();
}
void SysTick_Handler() {
  g_board.onTick();
}
void USART2_IRQHandler() {
  g_board.onUart();
}
void limitSwitchInterrupt(std::uint32_t line) {
  cranelab::firmware::stm32f4::reg(cranelab::firmware::stm32f4::exti::PR) = 1u << line;
  if (g_device != nullptr) g_device->limitSwitchesChanged();
}
void EXTI0_IRQHandler() {
  limitSwitchInterrupt(0);
}
void EXTI1_IRQHandler() {
  limitSwitchInterrupt(1);
}
void EXTI2_IRQHandler() {
  limitSwitchInterrupt(2);
}
void EXTI3_IRQHandler() {
  limitSwitchInterrupt(3);
}
}

extern "C" void firmwareMain() {
  using namespace cranelab::firmware;
  stm32f4::startClocks();
  g_board.start();
  DeviceConfig config;
  config.device_id = stm32f4::NucleoBoard::deviceId();
  config.firmware_text = "cranelab-fw 0.1.0 nucleo-f446re";
  // The crane's encoders -> the protocol's counts (docs/firmware.md, "Encoder scaling"):
  // identity, counted from where the crane was at power-on (the home pose).
  static Device device(g_board, config);
  device.start();
  g_device = &device;
  g_board.startSwitchInterrupts();
  stm32f4::NucleoBoard::startIndependentWatchdog();
  stm32f4::enableInterrupts();
  for (;;) {
    device.poll();
    g_board.showLinked(device.linked());
    stm32f4::NucleoBoard::feedIndependentWatchdog();
  }
}
