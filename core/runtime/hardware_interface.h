#pragma once
// The hardware interface the control loop drives (defined here in core/, implemented
// in hal/): in the spirit of ros2_control's SystemInterface.
//
// Lifecycle: configure (open the port or create the plant; sensors readable, drives
// off) -> activate (drives on) -> cyclic read/write -> deactivate -> cleanup.
// Every call returns a status; an error carries a human-readable reason. The loop
// cannot tell which backend it drives. Hardware has one owner: not copyable.
#include <cstdint>
#include <string>

#include "dynamics/types.h"

namespace cranelab {

enum class HwStatus { kOk, kError, kDeactivate };

struct HwResult {
  HwStatus status = HwStatus::kOk;
  std::string reason;  ///< empty when ok (no allocation on the ok path)
  bool ok() const { return status == HwStatus::kOk; }
  static HwResult okay() { return {}; }
  static HwResult error(std::string why) { return {HwStatus::kError, std::move(why)}; }
};

/// Bits of SensorFrame::flags.
enum SensorFlag : std::uint32_t {
  kLimitXMin = 1u << 0,       ///< trolley at its inner limit switch
  kLimitXMax = 1u << 1,       ///< trolley at its outer limit switch
  kLimitThetaMin = 1u << 2,   ///< jib at its lower rotation limit switch
  kLimitThetaMax = 1u << 3,   ///< jib at its upper rotation limit switch
  kDeviceFault = 1u << 4,     ///< the device reports a fault (amplifier, watchdog, ...)
  kDeviceWatchdog = 1u << 5,  ///< the device's command watchdog has zeroed the PWM
};

/// What one read() yields. The real crane measures positions only.
struct SensorFrame {
  Vec4 q = Vec4::Zero();    ///< encoder positions [x m, theta rad, alpha rad, beta rad]
  std::uint32_t flags = 0;  ///< SensorFlag bits
  std::uint64_t device_time_us = 0;
  std::uint32_t sequence = 0;
  bool fresh = false;  ///< false when no new frame arrived since the last read
};

/// What one write() sends: PWM duties, each in [-1, 1] (the loop saturates).
struct ActuatorCommand {
  Vec2 duty = Vec2::Zero();  ///< [U_x, U_theta]
};

/// Link quality counters a backend may report (zero for the simulator).
struct LinkCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t frames_lost = 0;       ///< gaps in the sensor sequence numbers
  std::uint64_t frames_repeated = 0;   ///< a sequence number seen again
  std::uint64_t frames_corrupted = 0;  ///< CRC or framing failures
  std::uint64_t frames_resynced = 0;   ///< implausible sequence jumps taken as a new base
  std::uint64_t frames_sent = 0;
};

class HardwareInterface {
 public:
  HardwareInterface() = default;
  virtual ~HardwareInterface() = default;
  HardwareInterface(const HardwareInterface&) = delete;
  HardwareInterface& operator=(const HardwareInterface&) = delete;

  virtual HwResult configure() = 0;
  virtual HwResult activate() = 0;
  virtual HwResult deactivate() = 0;
  virtual HwResult cleanup() = 0;
  /// Latest sensor frame at loop time t (s); dt is the loop period (s). Never blocks.
  virtual HwResult read(double t, double dt, SensorFrame* out) = 0;
  /// Sends the duties for the coming period. Never blocks.
  virtual HwResult write(double t, double dt, const ActuatorCommand& command) = 0;
  /// Short name for logs and the UI, e.g. "simulator" or "serial:/dev/pts/3".
  virtual std::string name() const = 0;
  /// Thread-safe snapshot of the link counters.
  virtual LinkCounters counters() const { return {}; }
  /// One encoder count per axis [m, rad, rad, rad] of the positions read() reports;
  /// zero where unknown or exact. The state estimator uses it at low speed.
  virtual Vec4 encoderResolution() const { return Vec4::Zero(); }
};

}  // namespace cranelab
