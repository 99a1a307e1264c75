#include "factory/backend_factory.h"

#include <algorithm>
#include <cstdio>

#include "factory/backend_uri.h"
#include "serial/serial_backend.h"
#include "sim/simulator_backend.h"

namespace cranelab::hal {

std::unique_ptr<HardwareInterface> makeBackend(const std::string& uri,
                                               const BackendContext& context, std::string* error) {
  const std::optional<BackendUri> parsed = parseBackendUri(uri, error);
  if (!parsed) return nullptr;
  switch (parsed->kind) {
    case BackendUri::Kind::kSimulator: {
      SimulatorConfig config;
      static_cast<SimulatedCraneConfig&>(config) = context.simulator;
      return std::make_unique<SimulatorBackend>(config);
    }
    case BackendUri::Kind::kSerial: {
      SerialBackendConfig config;
      config.port = parsed->path;
      config.realtime_priority = context.io_realtime_priority;
      config.stale_timeout_s = std::max(config.stale_timeout_s, context.sensor_timeout_s);
      return std::make_unique<SerialBackend>(config);
    }
  }
  return nullptr;
}

std::string linkDescription(const HardwareInterface& backend) {
  const auto* serial = dynamic_cast<const SerialBackend*>(&backend);
  if (serial == nullptr) return {};
  return serial->linkReason() + (serial->portThreadRealtime() ? "; port thread SCHED_FIFO"
                                                              : "; port thread normal priority");
}

std::string linkTimingText(const HardwareInterface& backend) {
  const auto* serial = dynamic_cast<const SerialBackend*>(&backend);
  if (serial == nullptr) return {};
  const DurationSummary gaps = serial->commandWriteGaps();
  char text[200];
  std::snprintf(text, sizeof text,
                "%llu commands written by the loop's thread, gaps p50 %.0f us, p99 %.0f us, "
                "max %.0f us; %llu dropped",
                static_cast<unsigned long long>(serial->commandsWrittenByLoop()), gaps.p50_us,
                gaps.p99_us, gaps.max_us,
                static_cast<unsigned long long>(serial->commandsDropped()));
  return text;
}

}  // namespace cranelab::hal
