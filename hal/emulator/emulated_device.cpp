#include "emulated_device.h"

#include <algorithm>

#include <type_traits>

#include "protocol/encoder_scale.h"
#include "runtime/hardware_interface.h"

namespace cranelab::emulator {

using protocol::FaultCode;

EmulatedDevice::EmulatedDevice(const DeviceConfig& config)
    : config_(config), crane_(config.crane) {}

void EmulatedDevice::receive(const protocol::Frame& frame, std::uint64_t now_us,
                             std::vector<protocol::Frame>* replies) {
  std::visit(
      [&](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, protocol::HelloFrame>) onHello(f, now_us, replies);
        if constexpr (std::is_same_v<F, protocol::CommandFrame>) onCommand(f, now_us, replies);
        if constexpr (std::is_same_v<F, protocol::HeartbeatFrame>) onHeartbeat(f, now_us, replies);
        // A device ignores the frames only it sends (HelloAck, Sensor, Fault).
      },
      frame);
}

void EmulatedDevice::receiveUnknownType(std::uint8_t type, std::uint64_t now_us,
                                        std::vector<protocol::Frame>* replies) {
  fault(FaultCode::kUnknownFrameType, type, now_us, replies);
}

void EmulatedDevice::onHello(const protocol::HelloFrame& hello, std::uint64_t now_us,
                             std::vector<protocol::Frame>* replies) {
  ++counters_.hellos;
  protocol::HelloAckFrame ack;
  ack.protocol_version = config_.protocol_version;
  ack.device_id = config_.device_id;
  ack.setFirmwareText(config_.firmware);
  replies->push_back(ack);
  // A (re)handshake restarts the stream and stops the drives until a command. The trip
  // it causes sends no Fault WatchdogExpired (the host asked for it; a Fault arriving
  // just after the HelloAck would stop the new host's run). The last applied command
  // sequence is forgotten: the next command is applied whatever its number (a host that
  // restarts counts from anywhere, usually from 0 again).
  linked_ = hello.protocol_version == config_.protocol_version;
  sensor_sequence_ = 0;
  tripped_ = true;
  crane_.setDrivesEnabled(false);
  commands_.restart();
  if (!linked_) fault(FaultCode::kVersionMismatch, hello.protocol_version, now_us, replies);
}

void EmulatedDevice::onCommand(const protocol::CommandFrame& command, std::uint64_t now_us,
                               std::vector<protocol::Frame>* replies) {
  if (!linked_) {
    fault(FaultCode::kCommandBeforeHandshake, command.sequence, now_us, replies);
    return;
  }
  const std::uint64_t lost_before = commands_.lost();
  if (commands_.accept(command.sequence) == protocol::SequenceVerdict::kRepeated) {
    ++counters_.commands_repeated;
    return;  // not applied, and it does not feed the watchdog
  }
  counters_.commands_lost += commands_.lost() - lost_before;
  ++counters_.commands_applied;
  crane_.setDrivesEnabled(true);
  crane_.setDuty(
      {protocol::dutyFromWire(command.duty[0]), protocol::dutyFromWire(command.duty[1])});
  last_command_us_ = now_us;
  since_command_us_ = 0;
  tripped_ = false;
}

void EmulatedDevice::onHeartbeat(const protocol::HeartbeatFrame& heartbeat, std::uint64_t now_us,
                                 std::vector<protocol::Frame>* replies) {
  ++counters_.heartbeats;
  // The link probe (docs/serial-protocol.md 4.5): the host's sequence comes back so it
  // can match the echo to its probe, with this device's time of arrival. Only when
  // linked: a device sends nothing before a handshake or after a version mismatch.
  if (!linked_) return;
  ++counters_.heartbeats_echoed;
  replies->push_back(protocol::HeartbeatFrame{heartbeat.sequence, now_us});
}

void EmulatedDevice::runWatchdog(std::uint64_t now_us, std::vector<protocol::Frame>* replies) {
  if (tripped_ || since_command_us_ < config_.watchdog_us) return;
  tripped_ = true;
  crane_.setDrivesEnabled(false);
  ++counters_.watchdog_trips;
  fault(FaultCode::kWatchdogExpired, commands_.last(), now_us, replies);
}

std::optional<protocol::SensorDataFrame> EmulatedDevice::tick(
    std::uint64_t now_us, double dt_s, std::vector<protocol::Frame>* replies) {
  if (config_.watchdog_clock == WatchdogClock::kWall) {
    // Wall time on the device, as a firmware's timer measures it (docs/serial-protocol.md
    // 7). A command read after this tick's time was taken counts as just now.
    since_command_us_ = now_us > last_command_us_ ? now_us - last_command_us_ : 0;
  } else {
    // Executed ticks of at most 1 ms: a firmware's timer does not stall, but this
    // emulator's process may (a descheduled VM), and then the host was usually stalled
    // too; wall time would trip the watchdog for a silence nobody caused.
    since_command_us_ +=
        std::min<std::uint64_t>(static_cast<std::uint64_t>(dt_s * 1e6 + 0.5), 1000);
  }
  runWatchdog(now_us, replies);
  // Latch the encoders at the start of the tick, then let the crane move.
  protocol::SensorDataFrame frame;
  frame.sequence = sensor_sequence_;
  frame.device_time_us = now_us;
  const Vec4& q = crane_.measuredPositions();
  frame.counts = protocol::kEncoderScaleV1.toCounts({q[kX], q[kTheta], q[kAlpha], q[kBeta]});
  frame.flags = flags();
  crane_.advance(dt_s);
  if (!linked_) return std::nullopt;
  ++sensor_sequence_;
  return frame;
}

std::uint32_t EmulatedDevice::flags() const {
  return (tripped_ ? kDeviceWatchdog : 0u) | crane_.limitSwitchFlags();
}

void EmulatedDevice::fault(FaultCode code, std::uint32_t detail, std::uint64_t now_us,
                           std::vector<protocol::Frame>* replies) {
  auto& last = last_fault_us_.at(static_cast<std::size_t>(code) % last_fault_us_.size());
  if (last && now_us - *last < 100000) return;  // at most 10 per second per code
  last = now_us;
  ++counters_.faults_sent;
  replies->push_back(protocol::FaultFrame{code, detail});
}

}  // namespace cranelab::emulator
