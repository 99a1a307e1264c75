#pragma once
// Creates the backend a URI names (backend_uri.h), so that the code that runs a backend
// (app/session/runtime_session) never names a backend class: a new backend is added in
// hal/ alone. What a simulated backend offers beyond the hardware interface is found on
// the result with simulatedHardware() (core/runtime/simulated_hardware.h).
#include <memory>
#include <string>

#include "runtime/hardware_interface.h"
#include "sim/simulated_crane.h"

namespace cranelab::hal {

/// What a backend may need besides its URI. Each backend takes what applies to it.
struct BackendContext {
  /// "sim": the simulated crane (parameters, start state, model mismatch, encoders).
  SimulatedCraneConfig simulator;
  /// "serial:": SCHED_FIFO priority of the port thread, 0 = normal. The session passes the
  /// loop's, so that the command stream is as timely as the loop that produces it.
  int io_realtime_priority = 0;
  /// The loop's sensor timeout (SafetyLimits::sensor_timeout_s) at connect: the serial
  /// backend's stale-frame error comes no earlier than that (nor than its own 100 ms), so
  /// that `--sensor-timeout-ms 250` means 250 ms.
  double sensor_timeout_s = 0.0;
};

/// The backend `uri` names, not yet configured; nullptr on a bad URI, with *error naming
/// the URI and the expected forms.
std::unique_ptr<HardwareInterface> makeBackend(const std::string& uri,
                                               const BackendContext& context, std::string* error);

/// A line about the link once configured (the serial backend: "connected: device 'NAME'
/// (id 0x...); port thread SCHED_FIFO" or "...; port thread normal priority", the device's
/// text escaped); empty for backends without one.
std::string linkDescription(const HardwareInterface& backend);

/// A line about the command stream's timing (the serial backend: "59998 commands written
/// by the loop's thread, gaps p50 1000 us, p99 1019 us, max 2371 us; 0 dropped"); empty for
/// backends without a stream of their own.
std::string linkTimingText(const HardwareInterface& backend);

}  // namespace cranelab::hal
