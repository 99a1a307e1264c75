// The CraneLab firmware on QEMU's netduinoplus2 (STM32F405): the same device core, SysTick
// clock and USART driver as the Nucleo-F446RE image, with the encoders, the PWM drives and
// the limit switches replaced by the crane simulated on the chip (core/sim/
// simulated_crane.h, the simulator of cranelab-emulator and of the host's simulator
// backend, compiled for the Cortex-M4).
//
//   USART2  the protocol (as on the board): QEMU's second -serial, e.g. -serial pty
//   USART1  the firmware's own log, one line per event: QEMU's first -serial
//   SysTick 1 kHz on the 168 MHz processor clock QEMU gives the STM32F405
//
// QEMU models no RCC for this chip (the clock is fixed) and no timer encoder mode, so
// there is no clock set-up and no timer here. The chip simulation allocates once, at
// start-up (the plant, the encoders' delay line); the heap is closed before the loop
// starts, and the device core never allocates.
#include <array>
#include <cmath>
#include <cstdint>
#include <new>

#include "device.h"
#include "protocol/encoder_scale.h"
#include "registers.h"
#include "sim/simulated_crane.h"
#include "sim/simulated_crane_defaults.h"
#include "systick_clock.h"
#include "uart.h"

extern "C" void firmwareSafeState();
extern "C" void firmwareCloseHeap();

namespace cranelab::firmware::qemu {
namespace {

using namespace stm32f4;

constexpr std::uint32_t kCpuHz = 168'000'000;
constexpr std::uint32_t kPwmPeriod = 8400;  // as the board's TIM1 (the simulation is exact)
constexpr std::uint64_t kSimStepUs = 1000;
/// The longest step the simulation takes to catch up with the device clock. One RK4 step of
/// the moving crane costs about 1 ms of an emulated Cortex-M4 (doubles in software): in 1 ms
/// steps it falls behind, so it steps by the time it is behind, up to this (RK4 is stable
/// and accurate at 5 ms against the drives' 16 ms time constant and the 2 s swing).
constexpr std::uint64_t kSimMaxStepUs = 5000;
/// A simulation further behind than this skips ahead rather than catching up in a burst.
constexpr std::uint64_t kSimMaxLagUs = 20000;

/// A line of text without printf (no heap, no locale): the log's formatter.
class Line {
 public:
  Line& text(const char* s) {
    while (*s != '\0' && n_ + 1 < sizeof buf_) buf_[n_++] = *s++;
    return *this;
  }
  Line& num(std::int64_t v) {
    if (v < 0) {
      text("-");
      return num(static_cast<std::uint64_t>(-(v + 1)) + 1u);
    }
    return num(static_cast<std::uint64_t>(v));
  }
  Line& num(std::uint64_t v) {
    char digits[21];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (k > 0 && n_ + 1 < sizeof buf_) buf_[n_++] = digits[--k];
    return *this;
  }
  Line& num(std::uint32_t v) { return num(static_cast<std::uint64_t>(v)); }
  Line& num(std::int32_t v) { return num(static_cast<std::int64_t>(v)); }
  const char* done() {
    buf_[n_++] = '\n';
    buf_[n_] = '\0';
    return buf_;
  }

 private:
  char buf_[400];
  std::size_t n_ = 0;
};

SimulatedCraneConfig craneConfig() {
  SimulatedCraneConfig config;
  config.initial.q[kX] = sim_defaults::kSessionStartX_m;
  config.max_step_s = kSimMaxStepUs * 1e-6;
  return config;
}

// Two contexts, as a firmware with a heavy background task would have them:
// - interrupt level (SysTick, and PendSV, which the USART2 receive interrupt pends when a
//   frame delimiter arrives; one priority, so neither preempts the other): the device
//   core. poll() runs every 1 ms tick and whenever a frame is complete, so the protocol and the
//   watchdog keep their timing whatever the simulation costs (soft-float doubles on a Cortex-M4F:
//   up to several ms a step in QEMU);
// - thread mode: the simulated crane, 1 ms steps behind the device clock.
// They share only the "pins" below, each copied under a critical section: the duty the
// drives hold (written by the core), the encoder counts and switches of the last step
// (written by the simulation).
class SimulatedCraneBoard final : public Board {
 public:
  SimulatedCraneBoard() : crane_(craneConfig()) {
    crane_.setDrivesEnabled(true);
    publish();
  }

  void start() {
    log_.start(InterruptUart::brrFor(kCpuHz / 2, 115200), kIrqUsart1, kPrioDevice);
    uart_.start(InterruptUart::brrFor(kCpuHz / 4, 921600), kIrqUsart2, kPrioReceive);
    clock_.start(kCpuHz, kPrioDevice);
    reg(kShpr3) = (reg(kShpr3) & 0xFF00FFFFu) | (std::uint32_t{kPrioDevice} << 16);  // PendSV
  }

  /// Thread mode: advances the crane to the device time in 1 ms steps under the duty the
  /// drives hold at the start of each step.
  void advanceCrane() {
    const std::uint64_t now = clock_.nowUs();
    if (sim_us_ == 0) sim_us_ = now;
    if (now - sim_us_ > kSimMaxLagUs) {
      CriticalSection lock;
      ++sim_skips_;
      sim_us_ = now - kSimStepUs;
    }
    while (now - sim_us_ >= kSimStepUs) {
      Vec2 duty;
      {
        CriticalSection lock;
        duty = Vec2(duty_[0], duty_[1]);
      }
      // Whole milliseconds, at most kSimMaxStepUs: the time the simulation is behind.
      std::uint64_t step = (now - sim_us_) / kSimStepUs * kSimStepUs;
      if (step > kSimMaxStepUs) step = kSimMaxStepUs;
      crane_.setDuty(duty);
      const std::uint64_t t0 = clock_.nowUs();
      crane_.advance(static_cast<double>(step) * 1e-6);
      const std::uint64_t busy = clock_.nowUs() - t0;
      sim_us_ += step;
      publish(busy, step);
    }
  }

  // ---- Board (interrupt level) ----
  std::uint64_t nowUs() override { return clock_.nowUs(); }
  std::size_t uartRead(std::uint8_t* out, std::size_t capacity) override {
    return uart_.read(out, capacity);
  }
  bool uartSend(const std::uint8_t* bytes, std::size_t n) override { return uart_.send(bytes, n); }
  std::array<std::int32_t, 4> readEncoders() override {
    CriticalSection lock;
    return counts_;
  }
  std::uint32_t pwmPeriod() const override { return kPwmPeriod; }
  void setDrives(const DriveOutputs& out) override {
    std::array<double, 2> duty{};
    for (int i = 0; i < 2; ++i) {
      const std::uint32_t c = out[i].compare > kPwmPeriod ? kPwmPeriod : out[i].compare;
      const double magnitude = static_cast<double>(c) / kPwmPeriod;
      duty[i] = out[i].reverse ? -magnitude : magnitude;
    }
    CriticalSection lock;
    duty_ = duty;
    pwm_ = out;
  }
  std::uint32_t limitSwitches() override {
    CriticalSection lock;
    return switches_;
  }
  FaultInputs faultInputs() override {
    // A diverged simulation stands for a lost encoder signal: drives off, Fault 6.
    FaultInputs f;
    CriticalSection lock;
    if (!finite_) f.encoder_lost_mask = 0x1;
    return f;
  }
  void log(const LogEvent& e) override {
    static constexpr const char* kNames[] = {
        "boot",      "hello", "first_command", "watchdog_expired",
        "limit_cut", "fault", "fault_cleared"};
    Line line;
    line.text("fw t_us=").num(e.t_us).text(" event=").text(kNames[static_cast<int>(e.kind)]);
    switch (e.kind) {
      case LogKind::kHello:
        line.text(" version=").num(e.value).text(" linked=").num(std::uint32_t{e.flag});
        break;
      case LogKind::kFirstCommand:
        line.text(" seq=").num(e.value);
        break;
      case LogKind::kWatchdogExpired:
        line.text(" last_seq=")
            .num(e.value)
            .text(" last_command_us=")
            .num(e.since_us)
            .text(" gap_us=")
            .num(e.t_us - e.since_us)
            .text(" previous_check_gap_us=")
            // 0: no check between the command and the expiry (the guest was not run).
            .num(e.previous_check_us > e.since_us ? e.previous_check_us - e.since_us : 0);
        break;
      case LogKind::kLimitCut:
        line.text(" switches=").num(e.value);
        break;
      default:
        break;
    }
    line.text(" duty=").num(std::int32_t{e.duty[0]}).text(",").num(std::int32_t{e.duty[1]});
    line.text(" pwm=").num(pwm_[0].compare).text(",").num(pwm_[1].compare);
    log_.write(line.done());
  }

  /// Interrupt level: one status line (once a second).
  void status(const Device& device) {
    const DeviceCounters& c = device.counters();
    const auto counts = readEncoders();
    Line line;
    line.text("fw t_us=")
        .num(clock_.nowUs())
        .text(" event=status linked=")
        .num(std::uint32_t{device.linked()})
        .text(" tripped=")
        .num(std::uint32_t{device.watchdogTripped()})
        .text(" applied=")
        .num(c.commands_applied)
        .text(" repeated=")
        .num(c.commands_repeated)
        .text(" lost=")
        .num(c.commands_lost)
        .text(" sent=")
        .num(c.sensor_sent)
        .text(" dropped=")
        .num(c.sensor_dropped)
        .text(" corrupted=")
        .num(device.framesCorrupted())
        .text(" rx_bytes=")
        .num(device.receiveStats().bytes)
        .text(" rx_overflows=")
        .num(uart_.rxOverflows())
        .text(" sim_steps=")
        .num(sim_steps_)
        .text(" sim_ms=")
        .num(sim_ms_)
        .text(" sim_busy_us=")
        .num(sim_busy_us_)
        .text(" sim_skips=")
        .num(sim_skips_)
        .text(" counts=")
        .num(counts[0])
        .text(",")
        .num(counts[1])
        .text(",")
        .num(counts[2])
        .text(",")
        .num(counts[3])
        .text(" pwm=")
        .num(pwm_[0].compare)
        .text(",")
        .num(pwm_[1].compare);
    log_.write(line.done());
  }

  void onTick() { clock_.onTick(); }
  /// The USART2 interrupt: true when a frame delimiter arrived (time to poll).
  bool onUart() { return uart_.onInterrupt(); }
  void onLogUart() { log_.onInterrupt(); }
  std::uint64_t nowMs() const { return clock_.nowMs(); }

 private:
  /// Thread mode, after a step: the encoders, switches and health the core will read.
  void publish(std::uint64_t busy_us = 0, std::uint64_t step_us = kSimStepUs) {
    const Vec4& q = crane_.measuredPositions();
    const auto counts = protocol::kEncoderScaleV1.toCounts({q[kX], q[kTheta], q[kAlpha], q[kBeta]});
    const std::uint32_t switches = crane_.limitSwitchFlags() & kLimitSwitchFlags;
    const bool finite = crane_.finite();
    CriticalSection lock;
    counts_ = counts;
    switches_ = switches;
    finite_ = finite;
    ++sim_steps_;
    sim_ms_ += step_us / 1000;
    sim_busy_us_ += busy_us;
  }

  /// The receive interrupt preempts everything (QEMU's USART holds one byte: the sooner
  /// it is read, the sooner QEMU delivers the next); the device core (SysTick, PendSV)
  /// runs below it, at one priority, so that its two entries never preempt each other.
  static constexpr std::uint8_t kPrioReceive = 0x00;
  static constexpr std::uint8_t kPrioDevice = 0x40;
  static constexpr std::uintptr_t kShpr3 = 0xE000ED20;

  SysTickClock clock_;
  InterruptUart uart_{kUsart2, false};
  InterruptUart log_{kUsart1, false};
  SimulatedCrane crane_;
  // The pins, shared between the two contexts (critical sections).
  std::array<double, 2> duty_{};
  DriveOutputs pwm_{};
  std::array<std::int32_t, 4> counts_{};
  std::uint32_t switches_ = 0;
  bool finite_ = true;
  // Thread mode only (read for the status line).
  std::uint64_t sim_us_ = 0;
  std::uint64_t sim_steps_ = 0;
  std::uint64_t sim_skips_ = 0;
  std::uint64_t sim_ms_ = 0;       ///< simulated time
  std::uint64_t sim_busy_us_ = 0;  ///< device time spent simulating
};

// Constructed in firmwareMain() (the heap is open until then), kept for ever.
alignas(SimulatedCraneBoard) std::uint8_t g_board_storage[sizeof(SimulatedCraneBoard)];
SimulatedCraneBoard* g_board = nullptr;
Device* g_device = nullptr;
std::uint64_t g_next_status_ms = 1000;

/// Interrupt level only.
void runDevice() {
  if (g_device == nullptr) return;
  g_device->poll();
  if (g_board->nowMs() >= g_next_status_ms) {
    g_next_status_ms += 1000;
    g_board->status(*g_device);
  }
}

}  // namespace
}  // namespace cranelab::firmware::qemu

using cranelab::firmware::qemu::g_board;

extern "C" {
void firmwareSafeState() {
  // The simulated drives have no pins: the duty the simulation holds goes to zero.
  if (g_board != nullptr) g_board->setDrives({});
}
void SysTick_Handler() {
  if (g_board == nullptr) return;
  g_board->onTick();
  cranelab::firmware::qemu::runDevice();
}
void USART2_IRQHandler() {
  // A frame is complete: PendSV runs the device at its own priority.
  if (g_board != nullptr && g_board->onUart())
    cranelab::firmware::stm32f4::reg(0xE000ED04) = 1u << 28;  // ICSR.PENDSVSET
}
void PendSV_Handler() {
  cranelab::firmware::qemu::runDevice();
}
void USART1_IRQHandler() {
  if (g_board != nullptr) g_board->onLogUart();
}
}

extern "C" void firmwareMain() {
  using namespace cranelab::firmware;
  g_board = new (qemu::g_board_storage) qemu::SimulatedCraneBoard();
  firmwareCloseHeap();  // from here on nothing allocates
  DeviceConfig config;
  config.device_id = 0x51454D55u;  // "UMEQ"
  config.firmware_text = "cranelab-fw 0.1.0 qemu-stm32f405";
  static Device device(*g_board, config);
  device.start();
  g_board->start();
  qemu::g_device = &device;  // from here on the interrupts run the device
  stm32f4::enableInterrupts();
  for (;;) {
    g_board->advanceCrane();
    // Sleep until the next interrupt (SysTick every ms, a received byte): in QEMU this
    // gives the host's CPU to QEMU's I/O thread, which delivers received bytes one by one.
    asm volatile("wfi");
  }
}
