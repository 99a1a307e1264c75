#pragma once
// What the device core (device.h) needs from a board: a clock, a UART, the encoders, the
// two PWM drives with their direction pins, the limit switches and the fault inputs.
// A port (hal/firmware/stm32f4/, the QEMU crane of hal/firmware/qemu/) implements it on
// registers; the host tests implement it in memory (tests/firmware/fake_board.h).
//
// Rules for an implementation: no call blocks; uartSend() sends a whole frame or nothing
// (docs/serial-protocol.md 8: a torn frame would cost two); setDrives() takes effect at
// once. No heap, no exceptions, no RTTI: the interface is a plain table of virtual calls
// and its destructor is protected and not virtual (nothing is ever deleted through it).
#include <array>
#include <cstddef>
#include <cstdint>

namespace cranelab::firmware {

/// The sensor flag bits of docs/serial-protocol.md 4.3 (core/runtime/hardware_interface.h's
/// SensorFlag, which the host tests check these against; that header needs Eigen).
inline constexpr std::uint32_t kFlagLimitXMin = 1u << 0;
inline constexpr std::uint32_t kFlagLimitXMax = 1u << 1;
inline constexpr std::uint32_t kFlagLimitThetaMin = 1u << 2;
inline constexpr std::uint32_t kFlagLimitThetaMax = 1u << 3;
inline constexpr std::uint32_t kFlagDeviceFault = 1u << 4;
inline constexpr std::uint32_t kFlagDeviceWatchdog = 1u << 5;
inline constexpr std::uint32_t kLimitSwitchFlags =
    kFlagLimitXMin | kFlagLimitXMax | kFlagLimitThetaMin | kFlagLimitThetaMax;

/// One drive's output: the timer's compare value (0 = off, pwm_period = always on) and the
/// direction pin (true: towards decreasing counts).
struct DriveOutput {
  std::uint32_t compare = 0;
  bool reverse = false;
  friend bool operator==(const DriveOutput&, const DriveOutput&) = default;
};

/// The drives [x, theta].
using DriveOutputs = std::array<DriveOutput, 2>;

/// The fault inputs of the board: an amplifier's fault line, an encoder's signal-loss line.
struct FaultInputs {
  bool amplifier = false;              ///< a drive amplifier reports a fault
  std::uint32_t amplifier_detail = 0;  ///< vendor specific (e.g. which amplifier)
  std::uint8_t encoder_lost_mask = 0;  ///< bit i: encoder of axis i (0 x, 1 theta, 2 alpha, 3 beta)
  bool any() const { return amplifier || encoder_lost_mask != 0; }
};

/// Something the device's own log should show (a second UART, semihosting; optional).
enum class LogKind : std::uint8_t {
  kBoot,
  kHello,            ///< value: the host's protocol version; flag: linked
  kFirstCommand,     ///< the first command applied after a Hello; value: its sequence
  kWatchdogExpired,  ///< value: last applied sequence; since_us: the time of that command
  kLimitCut,         ///< a duty towards a closed limit switch was cut; value: the flags
  kFault,            ///< value: the fault code (5, 6); since_us: its detail
  kFaultCleared,
};

struct LogEvent {
  LogKind kind = LogKind::kBoot;
  std::uint64_t t_us = 0;  ///< device time of the event
  std::uint32_t value = 0;
  std::uint64_t since_us = 0;
  bool flag = false;
  std::array<std::int16_t, 2> duty{};  ///< the duty acting after the event
  /// kWatchdogExpired: the device time of the watchdog's previous check (it found less
  /// than the watchdog time then, so this is the first check from the watchdog time on).
  std::uint64_t previous_check_us = 0;
};

class Board {
 public:
  /// Monotonic device time in microseconds (any origin), e.g. SysTick-based.
  virtual std::uint64_t nowUs() = 0;
  /// Copies up to `capacity` received bytes into `out`; returns how many (0: none). Never
  /// waits.
  virtual std::size_t uartRead(std::uint8_t* out, std::size_t capacity) = 0;
  /// Queues the n bytes for transmission if they all fit, else queues nothing and returns
  /// false. Never waits.
  virtual bool uartSend(const std::uint8_t* bytes, std::size_t n) = 0;
  /// Latches the four encoders [x, theta, alpha, beta] now, in the board's raw counts
  /// extended to 32 bits (EncoderExtender16 for 16-bit timers); encoder.h scales them.
  virtual std::array<std::int32_t, 4> readEncoders() = 0;
  /// The timer period of the PWM: a compare value of pwmPeriod() is 100 % duty.
  virtual std::uint32_t pwmPeriod() const = 0;
  /// Sets both drives at once. A board with hardware limit gating may zero a channel
  /// further; it must never drive a channel harder than asked.
  virtual void setDrives(const DriveOutputs& outputs) = 0;
  /// kFlagLimit* bits of the switches closed now.
  virtual std::uint32_t limitSwitches() = 0;
  virtual FaultInputs faultInputs() = 0;
  /// The device's own log; the default drops it.
  virtual void log(const LogEvent& event) { (void)event; }

 protected:
  Board() = default;
  ~Board() = default;
  Board(const Board&) = default;
  Board& operator=(const Board&) = default;
};

}  // namespace cranelab::firmware
