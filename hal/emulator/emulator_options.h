#pragma once
// Command line of cranelab-emulator.
#include <cstdint>
#include <optional>
#include <string>

#include "dynamics/plant_model.h"

namespace cranelab::emulator {

struct EmulatorOptions {
  double drop_fraction = 0.0;     ///< of sensor frames, not sent at all
  double corrupt_fraction = 0.0;  ///< of sensor frames, sent with one byte damaged
  int delay_ms = 0;               ///< added latency of everything the device sends
  int watchdog_ms = 50;           ///< the command watchdog (docs/serial-protocol.md 7)
  bool watchdog_wall = false;     ///< --watchdog wall: device wall time, not ticks
  /// SCHED_FIFO priority tried for the emulator (0 = normal scheduling). A device is not
  /// scheduled against the host: benchmarks of the host set it above the host's threads.
  int priority = 20;
  std::optional<double> disconnect_after_s;      ///< close the pty master and exit
  std::optional<double> stop_answering_after_s;  ///< keep the pty open, send nothing
  /// From this time on (0: from the start, --garbage-only) every frame the device
  /// would send goes out as as many random bytes: a link without one valid frame.
  std::optional<double> garbage_after_s;
  std::optional<double> duration_s;  ///< exit normally after this time
  std::uint64_t seed = 1;
  double x0_m = 0.0;
  ModelKind model = ModelKind::kPaper;
  std::uint16_t protocol_version = 0;        ///< 0: the protocol's own (a test hook for mismatches)
  std::optional<std::string> firmware_text;  ///< the HelloAck's text (raw bytes, at most 32)
  std::string link_path;                     ///< if set, a symlink to the pty slave
  bool help = false;
};

/// Parses argv. Returns an empty string on success, otherwise a message naming
/// the option and the expected form.
std::string parseEmulatorOptions(int argc, const char* const* argv, EmulatorOptions* out);

/// The --help text.
const char* emulatorUsage();

}  // namespace cranelab::emulator
