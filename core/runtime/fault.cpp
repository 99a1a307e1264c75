#include "runtime/fault.h"

namespace cranelab {

const char* faultMessage(FaultCode code) {
  switch (code) {
    case FaultCode::kNone:
      return "no fault";
    case FaultCode::kEmergencyStop:
      return "emergency stop";
    case FaultCode::kSensorTimeout:
      return "no fresh sensor frame within the timeout";
    case FaultCode::kBackendReadError:
      return "hardware read failed";
    case FaultCode::kBackendWriteError:
      return "hardware write failed";
    case FaultCode::kBackendActivateError:
      return "activating the drives failed";
    case FaultCode::kBackendDeactivateError:
      return "deactivating the drives failed";
    case FaultCode::kDeviceFault:
      return "the device reports a fault";
    case FaultCode::kDeviceWatchdog:
      return "the device's command watchdog zeroed the PWM";
    case FaultCode::kLimitSwitch:
      return "a limit switch is pressed";
    case FaultCode::kSwingLimit:
      return "payload swing beyond the limit";
    case FaultCode::kNonFiniteMeasurement:
      return "a measured position is not finite";
    case FaultCode::kNonFiniteCommand:
      return "the duty demand is not finite";
    case FaultCode::kControlLawError:
      return "the control law failed (singular model or gains)";
  }
  return "unknown fault";
}

}  // namespace cranelab
