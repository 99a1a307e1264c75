#pragma once
// Why the loop stopped driving the crane. A fixed set, each with a static
// message, so that raising a fault inside the loop never allocates.
#include <cstdint>

namespace cranelab {

enum class FaultCode : std::uint8_t {
  kNone,
  kEmergencyStop,           ///< an operator's emergency stop (LoopState::kEstopped)
  kSensorTimeout,           ///< no fresh sensor frame for longer than the timeout
  kBackendReadError,        ///< HardwareInterface::read() failed
  kBackendWriteError,       ///< HardwareInterface::write() failed
  kBackendActivateError,    ///< HardwareInterface::activate() failed on start
  kBackendDeactivateError,  ///< HardwareInterface::deactivate() failed after a stop
  kDeviceFault,             ///< the device reports a fault (SensorFlag::kDeviceFault)
  kDeviceWatchdog,          ///< the device's command watchdog zeroed the PWM
  kLimitSwitch,             ///< a hardware limit switch is pressed
  kSwingLimit,              ///< |alpha| or |beta| beyond the swing limit
  kNonFiniteMeasurement,    ///< a position read back as NaN or infinity
  kNonFiniteCommand,        ///< the duty demand became NaN or infinity
  kControlLawError,         ///< the sliding-mode law failed (singular model or decoupling)
};

/// Static, human-readable text for a fault code (never null).
const char* faultMessage(FaultCode code);

}  // namespace cranelab
