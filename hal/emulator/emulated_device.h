#pragma once
// The device side of the serial protocol (docs/serial-protocol.md): handshake,
// command application, the 50 ms command watchdog, fault reports, the heartbeat
// echo (link probe), and the simulated crane behind it (core/sim/simulated_crane.h, the
// same one as the simulator backend's): its drives are on while a command is in force and
// off (zero duty, back-EMF braking) before the first command, after a (re)handshake and
// while the watchdog is tripped. The encoders are the crane's (quantised to the
// protocol's counts by default), latched at the start of each tick.
// Pure logic: the caller moves the bytes and keeps the time.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocol/frames.h"
#include "protocol/link_statistics.h"
#include "sim/simulated_crane.h"

namespace cranelab::emulator {

/// What the command watchdog measures (cranelab-emulator --watchdog).
enum class WatchdogClock {
  /// Executed device ticks, each counted as at most 1 ms (the default): a stall of the
  /// emulator process itself (on one machine the host usually stalls with it) does not
  /// trip it.
  kTicks,
  /// Device wall time since the last applied command, as the protocol specifies and a
  /// firmware's timer measures it: any gap of the command stream trips it, whoever stalled.
  kWall,
};

struct DeviceConfig {
  SimulatedCraneConfig crane;  ///< the crane behind the device (its defaults: core/sim)
  std::uint16_t protocol_version = protocol::kProtocolVersion;
  std::uint32_t device_id = 0x454D5501u;  // "\x01UME": emulator, unit 1
  std::string firmware = "cranelab-emulator 0.1.0";
  std::uint64_t watchdog_us = 50000;
  WatchdogClock watchdog_clock = WatchdogClock::kTicks;
};

struct DeviceCounters {
  std::uint64_t hellos = 0;
  std::uint64_t commands_applied = 0;
  std::uint64_t commands_lost = 0;      ///< gaps in the command sequence
  std::uint64_t commands_repeated = 0;  ///< ignored repeats
  std::uint64_t heartbeats = 0;
  std::uint64_t heartbeats_echoed = 0;  ///< link probes answered (docs/serial-protocol.md 4.5)
  std::uint64_t watchdog_trips = 0;
  std::uint64_t faults_sent = 0;
};

class EmulatedDevice {
 public:
  explicit EmulatedDevice(const DeviceConfig& config);

  /// Handles one frame from the host at device time now_us; answers are appended.
  void receive(const protocol::Frame& frame, std::uint64_t now_us,
               std::vector<protocol::Frame>* replies);
  /// A frame with a valid CRC but a type this device does not know arrived.
  void receiveUnknownType(std::uint8_t type, std::uint64_t now_us,
                          std::vector<protocol::Frame>* replies);
  /// Runs the watchdog, advances the crane by dt_s, and returns the sensor frame of
  /// this tick (none before a successful handshake). Faults are appended.
  std::optional<protocol::SensorDataFrame> tick(std::uint64_t now_us, double dt_s,
                                                std::vector<protocol::Frame>* replies);

  bool linked() const { return linked_; }
  bool watchdogTripped() const { return tripped_; }
  const CraneState& state() const { return crane_.state(); }
  /// The duty acting on the crane now (zero while the watchdog is tripped).
  const Vec2& duty() const { return crane_.duty(); }
  const DeviceCounters& counters() const { return counters_; }

 private:
  void onHello(const protocol::HelloFrame& hello, std::uint64_t now_us,
               std::vector<protocol::Frame>* replies);
  void onCommand(const protocol::CommandFrame& command, std::uint64_t now_us,
                 std::vector<protocol::Frame>* replies);
  void onHeartbeat(const protocol::HeartbeatFrame& heartbeat, std::uint64_t now_us,
                   std::vector<protocol::Frame>* replies);
  std::uint32_t flags() const;
  void runWatchdog(std::uint64_t now_us, std::vector<protocol::Frame>* replies);
  /// Appends a fault unless the same code was sent less than 100 ms ago.
  void fault(protocol::FaultCode code, std::uint32_t detail, std::uint64_t now_us,
             std::vector<protocol::Frame>* replies);

  DeviceConfig config_;
  SimulatedCrane crane_;
  bool linked_ = false;
  bool tripped_ = true;  // PWM zero until the first command
  std::uint64_t last_command_us_ = 0;
  std::uint64_t since_command_us_ = 0;  ///< device time since the last applied command
  std::uint32_t sensor_sequence_ = 0;
  protocol::LinkStatistics commands_;
  std::array<std::optional<std::uint64_t>, 8> last_fault_us_{};
  DeviceCounters counters_;
};

}  // namespace cranelab::emulator
