#include "device.h"

#include <type_traits>
#include <variant>

#include "drive.h"

namespace cranelab::firmware {

using protocol::FaultCode;

namespace {

/// How late the 1 ms schedule may fall before it restarts from now (no burst of frames).
constexpr std::uint64_t kMaxLateUs = 20000;
/// At most one Fault of a code per this (docs/serial-protocol.md 4.6).
constexpr std::uint64_t kFaultRepeatUs = 100000;

protocol::HelloAckFrame makeHelloAck(const DeviceConfig& config) {
  protocol::HelloAckFrame ack;
  ack.protocol_version = config.protocol_version;
  ack.device_id = config.device_id;
  const char* text = config.firmware_text != nullptr ? config.firmware_text : "";
  for (std::size_t i = 0; i < ack.firmware.size() && text[i] != '\0'; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    ack.firmware[i] = (c >= 0x20 && c <= 0x7E) ? static_cast<char>(c) : '?';
  }
  return ack;
}

}  // namespace

Device::Device(Board& board, const DeviceConfig& config)
    : board_(board), config_(config), hello_ack_(makeHelloAck(config)) {}

void Device::start() {
  linked_ = false;
  tripped_ = true;
  commanded_ = {0, 0};
  const std::uint64_t now = board_.nowUs();
  next_tick_us_ = now;
  applyDrives(now, false);
  log(LogKind::kBoot, now, config_.protocol_version);
}

void Device::poll() {
  std::uint8_t buffer[64];
  for (;;) {
    const std::size_t n = board_.uartRead(buffer, sizeof buffer);
    if (n == 0) break;
    // Stamped when read: the command watchdog counts from the command's arrival.
    const std::uint64_t now = board_.nowUs();
    std::span<const std::uint8_t> input(buffer, n);
    protocol::Frame frame;
    for (;;) {
      const std::uint64_t unknown_before = decoder_.stats().unknown_types;
      const bool complete = decoder_.next(input, &frame);
      if (decoder_.stats().unknown_types != unknown_before)
        fault(FaultCode::kUnknownFrameType, decoder_.stats().last_unknown_type, now);
      if (!complete) break;
      handle(frame, now);
    }
    if (n < sizeof buffer) break;
  }
  const std::uint64_t now = board_.nowUs();
  runWatchdog(now);
  if (static_cast<std::int64_t>(now - next_tick_us_) >= 0) {
    if (now - next_tick_us_ > kMaxLateUs) {
      next_tick_us_ = now;
      ++counters_.schedule_restarts;
    }
    next_tick_us_ += config_.period_us;
    tick(now);
  }
}

void Device::handle(const protocol::Frame& frame, std::uint64_t now_us) {
  std::visit(
      [&](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, protocol::HelloFrame>) onHello(f, now_us);
        if constexpr (std::is_same_v<F, protocol::CommandFrame>) onCommand(f, now_us);
        if constexpr (std::is_same_v<F, protocol::HeartbeatFrame>) onHeartbeat(f, now_us);
        // HelloAck, Sensor and Fault frames from the host are valid but unexpected: counted
        // by the decoder as received, otherwise ignored (docs/serial-protocol.md 8).
      },
      frame);
}

void Device::onHello(const protocol::HelloFrame& hello, std::uint64_t now_us) {
  ++counters_.hellos;
  if (!send(hello_ack_)) ++counters_.other_dropped;
  // docs/serial-protocol.md 6.3-6.4 and 7.1: the stream restarts at 0, the last applied
  // command sequence is forgotten, the watchdog trips (PWM zero) without a Fault.
  linked_ = hello.protocol_version == config_.protocol_version;
  sensor_sequence_ = 0;
  tripped_ = true;
  first_command_pending_ = true;
  commanded_ = {0, 0};
  commands_.restart();
  applyDrives(now_us, false);
  log(LogKind::kHello, now_us, hello.protocol_version, 0, linked_);
  if (!linked_) {
    fault(FaultCode::kVersionMismatch, hello.protocol_version, now_us);
    return;
  }
  next_tick_us_ = now_us;  // sensor frame 0 follows the HelloAck at once
  tick(now_us);
  next_tick_us_ = now_us + config_.period_us;
}

void Device::onCommand(const protocol::CommandFrame& command, std::uint64_t now_us) {
  if (!linked_) {
    ++counters_.commands_refused;
    fault(FaultCode::kCommandBeforeHandshake, command.sequence, now_us);
    return;
  }
  const std::uint64_t lost_before = commands_.lost();
  if (commands_.accept(command.sequence) == protocol::SequenceVerdict::kRepeated) {
    ++counters_.commands_repeated;
    return;  // not applied, and it does not feed the watchdog (7.1)
  }
  counters_.commands_lost += commands_.lost() - lost_before;
  ++counters_.commands_applied;
  commanded_ = command.duty;
  last_command_us_ = now_us;
  tripped_ = false;
  applyDrives(now_us, true);
  if (first_command_pending_) {
    first_command_pending_ = false;
    log(LogKind::kFirstCommand, now_us, command.sequence);
  }
}

void Device::onHeartbeat(const protocol::HeartbeatFrame& heartbeat, std::uint64_t now_us) {
  ++counters_.heartbeats;
  if (!linked_) return;  // no echo before a handshake or after a mismatch (4.5)
  ++(send(protocol::HeartbeatFrame{heartbeat.sequence, now_us}) ? counters_.heartbeats_echoed
                                                                : counters_.other_dropped);
}

void Device::runWatchdog(std::uint64_t now_us) {
  const std::uint64_t previous_check = last_watchdog_check_us_;
  last_watchdog_check_us_ = now_us;
  if (tripped_ || now_us - last_command_us_ < config_.watchdog_us) return;
  tripped_ = true;
  ++counters_.watchdog_trips;
  applyDrives(now_us, false);
  log(LogKind::kWatchdogExpired, now_us, commands_.last(), last_command_us_, false, previous_check);
  fault(FaultCode::kWatchdogExpired, commands_.last(), now_us);
}

void Device::runFaultInputs(std::uint64_t now_us) {
  const FaultInputs in = board_.faultInputs();
  const bool was = faulted_;
  faulted_ = in.any();
  // A new fault line (or one more encoder) is reported; a persistent one shows in
  // kDeviceFault of every sensor frame (4.6). Fault frames only while linked: the device
  // boots silent and sends no frame of its own before a Hello (6.1).
  const bool new_amplifier = in.amplifier && !fault_inputs_.amplifier;
  const auto new_encoders =
      static_cast<std::uint8_t>(in.encoder_lost_mask & ~fault_inputs_.encoder_lost_mask);
  fault_inputs_ = in;
  if (faulted_ != was) {
    applyDrives(now_us, false);
    log(faulted_ ? LogKind::kFault : LogKind::kFaultCleared, now_us, 0);
  }
  if (!linked_) return;
  if (new_amplifier) fault(FaultCode::kAmplifierFault, in.amplifier_detail, now_us);
  for (std::uint32_t axis = 0; axis < 4; ++axis)
    if (new_encoders & (1u << axis)) fault(FaultCode::kEncoderFault, axis, now_us);
}

void Device::tick(std::uint64_t now_us) {
  ++counters_.ticks;
  runFaultInputs(now_us);
  applyDrives(now_us, false);  // the switches may have changed since the last command
  if (!linked_) return;
  protocol::SensorDataFrame frame;
  frame.sequence = sensor_sequence_++;
  frame.device_time_us = now_us;
  frame.counts = scaleCounts(board_.readEncoders(), config_.encoder_scaling);
  frame.flags = flags();
  ++(send(frame) ? counters_.sensor_sent : counters_.sensor_dropped);
}

void Device::limitSwitchesChanged() {
  // Only ever lowers the drives: the next poll() recomputes them from the commanded duty.
  const std::array<std::int16_t, 2> duty =
      cutTowardsClosedSwitches(acting_, board_.limitSwitches());
  if (duty == acting_) return;
  const std::uint32_t period = board_.pwmPeriod();
  board_.setDrives(DriveOutputs{dutyToPwm(duty[0], period), dutyToPwm(duty[1], period)});
}

void Device::applyDrives(std::uint64_t now_us, bool log_cut) {
  switches_ = board_.limitSwitches() & kLimitSwitchFlags;
  std::array<std::int16_t, 2> duty = commanded_;
  if (tripped_ || faulted_ || !linked_) duty = {0, 0};
  const std::array<std::int16_t, 2> cut = cutTowardsClosedSwitches(duty, switches_);
  const bool cutting = cut != duty;
  if (cutting && log_cut) ++counters_.limit_cuts;
  acting_ = cut;
  if (cutting && !cutting_) log(LogKind::kLimitCut, now_us, switches_);  // once per cut
  cutting_ = cutting;
  const std::uint32_t period = board_.pwmPeriod();
  board_.setDrives(DriveOutputs{dutyToPwm(cut[0], period), dutyToPwm(cut[1], period)});
}

std::uint32_t Device::flags() const {
  return switches_ | (faulted_ ? kFlagDeviceFault : 0u) | (tripped_ ? kFlagDeviceWatchdog : 0u);
}

bool Device::send(const protocol::Frame& frame) {
  protocol::WireBuffer wire{};
  const std::size_t n = protocol::encodeFrame(frame, wire);
  return board_.uartSend(wire.data(), n);
}

void Device::fault(FaultCode code, std::uint32_t detail, std::uint64_t now_us) {
  auto& last = last_fault_us_[static_cast<std::size_t>(code) % last_fault_us_.size()];
  if (last && now_us - *last < kFaultRepeatUs) return;
  last = now_us;
  ++(send(protocol::FaultFrame{code, detail}) ? counters_.faults_sent : counters_.other_dropped);
}

void Device::log(LogKind kind, std::uint64_t now_us, std::uint32_t value, std::uint64_t since_us,
                 bool flag, std::uint64_t previous_check_us) {
  board_.log(LogEvent{kind, now_us, value, since_us, flag, acting_, previous_check_us});
}

}  // namespace cranelab::firmware
