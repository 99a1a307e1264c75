#pragma once
// The crane's side of CraneLab serial protocol v1 (docs/serial-protocol.md), portable:
// the handshake, command application, the 50 ms wall-time command watchdog, the 1 ms
// sensor stream, the limit-switch cut, duty -> PWM and direction, the fault inputs and the
// Fault frames. The bytes, the clock and the pins are the Board's (board.h).
//
// No heap, no exceptions, no RTTI: all state is in this object (a static in a firmware),
// the frames are hal/protocol's (frames, COBS, CRC, stream decoder, sequence bookkeeping,
// compiled from those sources for the target).
//
// Call poll() as often as possible from the main loop (at least every 100 us at 921 600
// baud with a 64-byte receive buffer; the ports' receive interrupts buffer more). It reads
// what the UART received, answers it, runs the watchdog and, when a 1 ms period is due,
// latches the encoders and sends the sensor frame. A limit-switch interrupt may call
// limitSwitchesChanged() (from the interrupt: it only recomputes and sets the drives) so
// that a closed switch cuts its duty within microseconds rather than at the next poll().
#include <array>
#include <cstdint>
#include <optional>

#include "board.h"
#include "encoder.h"
#include "protocol/frames.h"
#include "protocol/link_statistics.h"
#include "protocol/stream_decoder.h"

namespace cranelab::firmware {

struct DeviceConfig {
  std::uint16_t protocol_version = protocol::kProtocolVersion;
  std::uint32_t device_id = 0;
  /// The HelloAck's firmware text, cut to 32 bytes; any byte outside printable ASCII
  /// (0x20-0x7E) is sent as '?' (docs/serial-protocol.md 4.2).
  const char* firmware_text = "cranelab-fw";
  std::uint32_t watchdog_us = 50000;  ///< docs/serial-protocol.md 7.1
  std::uint32_t period_us = 1000;     ///< the sensor stream's period
  EncoderScaling encoder_scaling{};   ///< board counts -> protocol counts
};

struct DeviceCounters {
  std::uint64_t hellos = 0;
  std::uint64_t commands_applied = 0;
  std::uint64_t commands_lost = 0;      ///< gaps in the command sequence
  std::uint64_t commands_repeated = 0;  ///< ignored repeats
  std::uint64_t commands_refused = 0;   ///< commands while not linked
  std::uint64_t heartbeats = 0;
  std::uint64_t heartbeats_echoed = 0;
  std::uint64_t watchdog_trips = 0;  ///< expiries (not the trips of a Hello)
  std::uint64_t faults_sent = 0;
  std::uint64_t sensor_sent = 0;
  std::uint64_t sensor_dropped = 0;  ///< the transmit buffer was full: the whole frame dropped
  std::uint64_t other_dropped = 0;   ///< a HelloAck, Fault or echo dropped for the same reason
  std::uint64_t limit_cuts = 0;      ///< applied commands whose duty a closed switch cut
  std::uint64_t ticks = 0;
  std::uint64_t schedule_restarts = 0;  ///< the 1 ms schedule was more than 20 ms late
};

class Device {
 public:
  Device(Board& board, const DeviceConfig& config);

  /// Boot: drives off (zero duty), silent until a Hello (docs/serial-protocol.md 6.1).
  void start();
  /// Reads and answers the host, runs the watchdog, sends a sensor frame when one is due.
  void poll();
  /// Recomputes the drive outputs from the limit switches and fault inputs now (safe to call
  /// from the switches' interrupt when poll() runs in thread mode: it only writes the
  /// drives, from state that poll() writes before it sets the drives itself).
  void limitSwitchesChanged();

  bool linked() const { return linked_; }
  bool watchdogTripped() const { return tripped_; }
  /// The duty the drives are set to now [x, theta] (after watchdog, fault and switch cut).
  const std::array<std::int16_t, 2>& dutyActing() const { return acting_; }
  /// The duty of the last applied command (before the cut).
  const std::array<std::int16_t, 2>& dutyCommanded() const { return commanded_; }
  const DeviceCounters& counters() const { return counters_; }
  const protocol::DecoderStats& receiveStats() const { return decoder_.stats(); }
  /// Frames from the host dropped as corrupted (docs/serial-protocol.md 8).
  std::uint64_t framesCorrupted() const { return decoder_.stats().corruptedFrames(); }
  std::uint64_t lastCommandUs() const { return last_command_us_; }

 private:
  void handle(const protocol::Frame& frame, std::uint64_t now_us);
  void onHello(const protocol::HelloFrame& hello, std::uint64_t now_us);
  void onCommand(const protocol::CommandFrame& command, std::uint64_t now_us);
  void onHeartbeat(const protocol::HeartbeatFrame& heartbeat, std::uint64_t now_us);
  void runWatchdog(std::uint64_t now_us);
  void runFaultInputs(std::uint64_t now_us);
  void tick(std::uint64_t now_us);
  void applyDrives(std::uint64_t now_us, bool log_cut);
  std::uint32_t flags() const;
  bool send(const protocol::Frame& frame);
  /// Sends a Fault unless one with the same code went out less than 100 ms ago.
  void fault(protocol::FaultCode code, std::uint32_t detail, std::uint64_t now_us);
  void log(LogKind kind, std::uint64_t now_us, std::uint32_t value, std::uint64_t since_us = 0,
           bool flag = false, std::uint64_t previous_check_us = 0);

  Board& board_;
  DeviceConfig config_;
  protocol::HelloAckFrame hello_ack_;
  protocol::StreamDecoder decoder_;
  protocol::LinkStatistics commands_;
  bool linked_ = false;
  bool tripped_ = true;  ///< PWM zero until the first command after a Hello
  bool first_command_pending_ = true;
  bool faulted_ = false;
  FaultInputs fault_inputs_{};
  std::uint32_t switches_ = 0;
  bool cutting_ = false;  ///< a closed switch cuts a duty now (logged when it starts)
  std::array<std::int16_t, 2> commanded_{};
  std::array<std::int16_t, 2> acting_{};
  std::uint64_t last_command_us_ = 0;
  std::uint64_t last_watchdog_check_us_ = 0;
  std::uint64_t next_tick_us_ = 0;
  std::uint32_t sensor_sequence_ = 0;
  std::array<std::optional<std::uint64_t>, 8> last_fault_us_{};
  DeviceCounters counters_;
};

}  // namespace cranelab::firmware
