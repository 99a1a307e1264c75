// The device core against a fake board: the cases of tests/hal/emulator_test.cpp
// (handshake, commands, repeats, a Hello forgetting the sequence, the watchdog, faults
// before a handshake and after a mismatch), plus what only a firmware has: wall time, the
// limit-switch cut, duty -> PWM, the fault inputs, corrupted frames, a full transmit buffer.
#include <gtest/gtest.h>

#include <variant>

#include "device.h"
#include "fake_board.h"
#include "protocol/cobs.h"
#include "protocol/crc.h"
#include "runtime/hardware_interface.h"

namespace cranelab::firmware {
namespace {

using protocol::CommandFrame;
using protocol::FaultCode;
using protocol::FaultFrame;
using protocol::Frame;
using protocol::HelloFrame;
using protocol::SensorDataFrame;

static_assert(kFlagLimitXMin == cranelab::kLimitXMin);
static_assert(kFlagLimitXMax == cranelab::kLimitXMax);
static_assert(kFlagLimitThetaMin == cranelab::kLimitThetaMin);
static_assert(kFlagLimitThetaMax == cranelab::kLimitThetaMax);
static_assert(kFlagDeviceFault == cranelab::kDeviceFault);
static_assert(kFlagDeviceWatchdog == cranelab::kDeviceWatchdog);

template <class F>
std::vector<F> only(const std::vector<Frame>& frames) {
  std::vector<F> out;
  for (const Frame& f : frames)
    if (const auto* x = std::get_if<F>(&f)) out.push_back(*x);
  return out;
}

class DeviceTest : public ::testing::Test {
 protected:
  DeviceTest() { device_.start(); }

  /// Advances the clock by dt_us and polls.
  void step(std::uint64_t dt_us = 1000) {
    board_.now_us += dt_us;
    device_.poll();
  }
  /// The host sends a frame; the device polls without time passing.
  void receive(const Frame& f) {
    board_.hostSends(f);
    device_.poll();
  }
  std::vector<SensorDataFrame> sensors() { return only<SensorDataFrame>(board_.sent()); }
  /// One tick, and its sensor frame.
  SensorDataFrame tick() {
    step();
    const auto s = sensors();
    EXPECT_EQ(s.size(), 1u);
    return s.empty() ? SensorDataFrame{} : s.back();
  }
  void link() {
    receive(HelloFrame{});
    board_.sent();
  }

  testing::FakeBoard board_;
  Device device_{board_, DeviceConfig{.device_id = 0x42, .firmware_text = "crane-fw test"}};
};

TEST_F(DeviceTest, BootsSilentWithTheDrivesOff) {
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  for (int k = 0; k < 100; ++k) step();
  EXPECT_TRUE(board_.sent().empty());
  EXPECT_FALSE(device_.linked());
  receive(protocol::HeartbeatFrame{3, 4});
  EXPECT_TRUE(board_.sent().empty()) << "a host heartbeat gets no answer before a Hello";
}

TEST_F(DeviceTest, HandshakeAnswersWithHelloAckThenStreamsFromSequenceZero) {
  receive(HelloFrame{});
  const auto frames = board_.sent();
  ASSERT_GE(frames.size(), 2u);
  const auto& ack = std::get<protocol::HelloAckFrame>(frames[0]);
  EXPECT_EQ(ack.protocol_version, protocol::kProtocolVersion);
  EXPECT_EQ(ack.device_id, 0x42u);
  EXPECT_EQ(ack.firmwareText(), "crane-fw test");
  const auto first = std::get<SensorDataFrame>(frames[1]);
  EXPECT_EQ(first.sequence, 0u) << "sensor frame 0 right after the HelloAck";
  EXPECT_EQ(first.device_time_us, board_.now_us);
  EXPECT_NE(first.flags & kFlagDeviceWatchdog, 0u) << "tripped until the first command";
  EXPECT_TRUE(device_.linked());
  EXPECT_EQ(tick().sequence, 1u);
  EXPECT_EQ(tick().sequence, 2u);
  // Exactly one frame per ms of the device clock.
  for (int k = 0; k < 10; ++k) step(100);
  EXPECT_EQ(sensors().size(), 1u);
  receive(HelloFrame{});  // a reconnecting host: the sequence restarts
  EXPECT_EQ(only<SensorDataFrame>(board_.sent()).at(0).sequence, 0u);
}

TEST_F(DeviceTest, FirmwareTextIsSentAsPrintableAsciiOnly) {
  testing::FakeBoard board;
  Device device(board, DeviceConfig{.firmware_text = "fw\x1b[2J\r\n\x7f\xc3\xa9ok"});
  device.start();
  board.hostSends(HelloFrame{});
  device.poll();
  EXPECT_EQ(std::get<protocol::HelloAckFrame>(board.sent().at(0)).firmwareText(), "fw?[2J?????ok");
}

TEST_F(DeviceTest, WrongVersionGetsAnAckAndAFaultButNoStreamAndNoCommand) {
  receive(HelloFrame{99});
  auto frames = board_.sent();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(std::get<protocol::HelloAckFrame>(frames[0]).protocol_version, 1u);
  EXPECT_EQ(std::get<FaultFrame>(frames[1]), (FaultFrame{FaultCode::kVersionMismatch, 99}));
  for (int k = 0; k < 5; ++k) step();
  EXPECT_TRUE(board_.sent().empty());
  receive(CommandFrame{5, {32767, 0}});
  receive(protocol::HeartbeatFrame{1, 2});
  frames = board_.sent();
  ASSERT_EQ(frames.size(), 1u) << "the command answered as before a handshake, no echo";
  EXPECT_EQ(std::get<FaultFrame>(frames[0]), (FaultFrame{FaultCode::kCommandBeforeHandshake, 5}));
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  EXPECT_EQ(device_.counters().commands_applied, 0u);
}

TEST_F(DeviceTest, CommandIsAppliedToPwmAndDirectionAtOnce) {
  link();
  receive(CommandFrame{0, {16384, -8192}});
  EXPECT_EQ(board_.drives[0], (DriveOutput{2250, false}));  // 16384/32767 of 4500
  EXPECT_EQ(board_.drives[1], (DriveOutput{1125, true}));
  EXPECT_EQ(device_.dutyActing(), (std::array<std::int16_t, 2>{16384, -8192}));
  EXPECT_EQ(tick().flags & kFlagDeviceWatchdog, 0u);
  receive(CommandFrame{1, {32767, -32768}});
  EXPECT_EQ(board_.drives[0], (DriveOutput{4500, false})) << "full forward";
  EXPECT_EQ(board_.drives[1], (DriveOutput{4500, true})) << "-32768 is -1.0, saturated";
  receive(CommandFrame{2, {0, 0}});
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
}

TEST_F(DeviceTest, RepeatedCommandsAreIgnoredAndGapsCounted) {
  link();
  receive(CommandFrame{5, {1000, 0}});
  receive(CommandFrame{5, {2000, 0}});
  EXPECT_EQ(device_.dutyCommanded()[0], 1000);
  receive(CommandFrame{4, {2500, 0}});
  EXPECT_EQ(device_.dutyCommanded()[0], 1000) << "behind the last applied: a repeat";
  receive(CommandFrame{8, {3000, 0}});
  EXPECT_EQ(device_.dutyCommanded()[0], 3000);
  EXPECT_EQ(device_.counters().commands_repeated, 2u);
  EXPECT_EQ(device_.counters().commands_lost, 2u);
  // The wrap at 2^32 is an ordinary step.
  link();
  receive(CommandFrame{0xFFFFFFFFu, {100, 0}});
  receive(CommandFrame{0, {200, 0}});
  EXPECT_EQ(device_.dutyCommanded()[0], 200);
}

TEST_F(DeviceTest, AHelloForgetsTheLastAppliedCommandSequence) {
  link();
  for (std::uint32_t k = 0; k < 500; ++k) receive(CommandFrame{k, {1000, 0}});
  receive(HelloFrame{});  // a second host: its commands start at 0 again
  EXPECT_EQ(board_.drives, (DriveOutputs{})) << "a Hello zeroes the PWM";
  receive(CommandFrame{0, {2000, 0}});
  EXPECT_EQ(device_.dutyActing()[0], 2000) << "the first command after a Hello";
  board_.sent();
  EXPECT_EQ(tick().flags & kFlagDeviceWatchdog, 0u);
  receive(CommandFrame{1, {3000, 0}});
  EXPECT_EQ(device_.dutyActing()[0], 3000);
  EXPECT_EQ(device_.counters().commands_repeated, 0u);
  EXPECT_EQ(device_.counters().commands_applied, 502u);
  EXPECT_EQ(device_.counters().commands_lost, 0u) << "a new sequence is no gap";
}

TEST_F(DeviceTest, WatchdogZeroesThePwmAfter50msOfWallTime) {
  link();
  receive(CommandFrame{7, {16384, -16384}});
  const std::uint64_t t_command = board_.now_us;
  board_.sent();
  for (int k = 0; k < 49; ++k) ASSERT_EQ(tick().flags & kFlagDeviceWatchdog, 0u) << k;
  step(999);  // 49.999 ms
  EXPECT_FALSE(device_.watchdogTripped());
  EXPECT_EQ(board_.drives[0].compare, 2250u);
  step(1);  // 50 ms after the command, between two ticks
  EXPECT_TRUE(device_.watchdogTripped());
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  auto frames = board_.sent();
  ASSERT_EQ(only<FaultFrame>(frames).size(), 1u);
  EXPECT_EQ(only<FaultFrame>(frames)[0], (FaultFrame{FaultCode::kWatchdogExpired, 7}));
  const auto& log = board_.events.back();
  EXPECT_EQ(log.kind, LogKind::kWatchdogExpired);
  EXPECT_EQ(log.t_us - log.since_us, 50000u);
  EXPECT_EQ(log.since_us, t_command);
  EXPECT_EQ(log.previous_check_us - log.since_us, 49999u) << "the check before found 49.999 ms";
  EXPECT_EQ(tick().flags & kFlagDeviceWatchdog, kFlagDeviceWatchdog);
  // Once per expiry: no further Fault however long no command comes.
  for (int k = 0; k < 300; ++k) step();
  EXPECT_TRUE(only<FaultFrame>(board_.sent()).empty());
  receive(CommandFrame{8, {100, 0}});
  EXPECT_FALSE(device_.watchdogTripped()) << "the next applied command clears it";
  EXPECT_EQ(board_.drives[0].compare, 14u);
  EXPECT_EQ(device_.counters().watchdog_trips, 1u);
}

TEST_F(DeviceTest, WatchdogMeasuresWallTimeNotTicks) {
  link();
  receive(CommandFrame{0, {16384, 0}});
  step(1000);
  ASSERT_FALSE(device_.watchdogTripped());
  step(60000);  // the main loop did not run for 60 ms: one poll 60 ms later
  EXPECT_TRUE(device_.watchdogTripped());
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
}

TEST_F(DeviceTest, HeartbeatsAndRepeatsDoNotFeedTheWatchdog) {
  link();
  receive(CommandFrame{10, {16384, 0}});
  for (int k = 0; k < 49; ++k) {
    step();
    receive(CommandFrame{10, {16384, 0}});  // the same frame again, every ms
    receive(protocol::HeartbeatFrame{static_cast<std::uint32_t>(k), 0});
  }
  EXPECT_FALSE(device_.watchdogTripped());
  step();  // 50 ms after the one applied command
  EXPECT_TRUE(device_.watchdogTripped());
  EXPECT_EQ(device_.counters().commands_repeated, 49u);
  EXPECT_EQ(device_.counters().heartbeats_echoed, 49u);
}

TEST_F(DeviceTest, AHelloTripsTheWatchdogWithoutAFault) {
  link();
  receive(CommandFrame{900, {16384, 0}});
  EXPECT_EQ(tick().flags & kFlagDeviceWatchdog, 0u);
  receive(HelloFrame{});
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  for (int k = 0; k < 200; ++k) step();
  const auto frames = board_.sent();
  EXPECT_TRUE(only<FaultFrame>(frames).empty()) << "a Hello-induced trip sends no Fault";
  EXPECT_NE(only<SensorDataFrame>(frames).back().flags & kFlagDeviceWatchdog, 0u);
  EXPECT_EQ(device_.counters().watchdog_trips, 0u);
  receive(CommandFrame{3, {16384, 0}});  // behind 900: applied all the same
  for (int k = 0; k < 50; ++k) step();
  const auto faults = only<FaultFrame>(board_.sent());
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0], (FaultFrame{FaultCode::kWatchdogExpired, 3}));
}

TEST_F(DeviceTest, BeforeAHelloOnlyFaultsAnswerCommandsAndUnknownTypesAtMostTenPerSecond) {
  receive(CommandFrame{77, {32767, 0}});
  // A frame with a valid CRC and an unknown type 0x7E: raw 7E | crc.
  std::array<std::uint8_t, 5> raw{0x7E};
  const std::uint32_t crc = protocol::crc32(std::span(raw.data(), 1));
  for (int i = 0; i < 4; ++i) raw[1 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  std::array<std::uint8_t, 8> wire{};
  const std::size_t n = *protocol::cobsEncode(raw, wire);
  std::vector<std::uint8_t> bytes(wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n));
  bytes.push_back(0);
  board_.hostSendsBytes(bytes);
  device_.poll();
  auto frames = board_.sent();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(std::get<FaultFrame>(frames[0]), (FaultFrame{FaultCode::kCommandBeforeHandshake, 77}));
  EXPECT_EQ(std::get<FaultFrame>(frames[1]), (FaultFrame{FaultCode::kUnknownFrameType, 0x7E}));
  EXPECT_EQ(device_.framesCorrupted(), 0u) << "an unknown type is not corrupted";
  EXPECT_EQ(device_.receiveStats().unknown_types, 1u);
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  receive(CommandFrame{78, {32767, 0}});
  EXPECT_TRUE(board_.sent().empty()) << "the same code within 100 ms";
  step(100000);
  receive(CommandFrame{79, {32767, 0}});
  const auto faults = only<FaultFrame>(board_.sent());
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].detail, 79u);
}

TEST_F(DeviceTest, LimitSwitchZeroesTheDutyTowardsTheSwitchOnly) {
  link();
  receive(CommandFrame{0, {20000, 20000}});
  ASSERT_EQ(board_.drives[0].compare, 2747u);
  // The trolley reaches its outer switch: the outward duty is cut at the next poll...
  board_.switches = kFlagLimitXMax;
  step();
  EXPECT_EQ(board_.drives[0], (DriveOutput{0, false}));
  EXPECT_EQ(board_.drives[1].compare, 2747u) << "the other axis keeps its duty";
  const SensorDataFrame s = sensors().back();
  EXPECT_EQ(s.flags & kLimitSwitchFlags, kFlagLimitXMax);
  // ... a command outwards stays cut, one inwards (off the switch) acts.
  receive(CommandFrame{1, {30000, 20000}});
  EXPECT_EQ(board_.drives[0].compare, 0u);
  EXPECT_EQ(device_.counters().limit_cuts, 1u);
  int cut_logs = 0;
  for (const LogEvent& e : board_.events) cut_logs += e.kind == LogKind::kLimitCut;
  EXPECT_EQ(cut_logs, 1) << "logged once when the cut starts, not per command";
  receive(CommandFrame{2, {-10000, 20000}});
  EXPECT_EQ(board_.drives[0], (DriveOutput{1373, true}));
  // The inner switch and the jib's switches likewise.
  board_.switches = kFlagLimitXMin | kFlagLimitThetaMax;
  receive(CommandFrame{3, {-10000, 20000}});
  EXPECT_EQ(board_.drives, (DriveOutputs{}));
  receive(CommandFrame{4, {10000, -20000}});
  EXPECT_EQ(board_.drives[0], (DriveOutput{1373, false}));
  EXPECT_EQ(board_.drives[1], (DriveOutput{2747, true}));
  board_.switches = kFlagLimitThetaMin;
  receive(CommandFrame{5, {10000, -20000}});
  EXPECT_EQ(board_.drives[1].compare, 0u);
}

TEST_F(DeviceTest, LimitSwitchInterruptCutsTheDutyWithoutAPoll) {
  link();
  receive(CommandFrame{0, {-20000, 5000}});
  const int writes = board_.drive_writes;
  board_.switches = kFlagLimitXMin;
  device_.limitSwitchesChanged();  // from the EXTI interrupt, no time passed
  EXPECT_EQ(board_.drive_writes, writes + 1);
  EXPECT_EQ(board_.drives[0].compare, 0u);
  EXPECT_EQ(board_.drives[1].compare, 687u);
  board_.switches = kFlagLimitXMax;  // a switch away from the motion: nothing to cut
  receive(CommandFrame{1, {-20000, 5000}});
  const int writes2 = board_.drive_writes;
  device_.limitSwitchesChanged();
  EXPECT_EQ(board_.drive_writes, writes2);
}

TEST_F(DeviceTest, CorruptedFramesAreCountedAndDroppedWithoutAnAnswer) {
  link();
  receive(CommandFrame{0, {1000, 0}});
  protocol::WireBuffer wire{};
  const std::size_t n = protocol::encodeFrame(CommandFrame{1, {9000, 0}}, wire);
  std::vector<std::uint8_t> bad(wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(n));
  bad[6] ^= 0x01;  // a flipped bit: CRC mismatch
  board_.hostSendsBytes(bad);
  std::vector<std::uint8_t> torn(wire.begin() + 3, wire.begin() + static_cast<std::ptrdiff_t>(n));
  board_.hostSendsBytes(torn);                                  // joined mid-frame
  board_.hostSendsBytes(std::vector<std::uint8_t>(100, 0x55));  // overlong garbage
  board_.hostSendsBytes({0x00});
  board_.hostSendsBytes({0x00, 0x00});  // idle delimiters are no error
  device_.poll();
  EXPECT_EQ(device_.framesCorrupted(), 3u);
  EXPECT_EQ(device_.dutyCommanded()[0], 1000) << "no corrupted command applied";
  EXPECT_TRUE(only<FaultFrame>(board_.sent()).empty()) << "the sender is not told";
  receive(CommandFrame{2, {2000, 0}});  // resynchronised at the delimiter
  EXPECT_EQ(device_.dutyCommanded()[0], 2000);
  EXPECT_EQ(device_.counters().commands_lost, 1u) << "the dropped command shows as a gap";
}

TEST_F(DeviceTest, EncodersAreLatchedAtTheTickAndScaled) {
  testing::FakeBoard board;
  DeviceConfig config;
  // A 2000-line quadrature encoder (8000 counts/rev) on a 25 mm/rev trolley drive:
  // 100 000 counts per m = 8000 raw per 25 mm -> 5/16 protocol counts per raw count.
  config.encoder_scaling[0] = AxisScale{5, 16, 2000};  // referenced: raw 0 at x = 0.02 m
  config.encoder_scaling[1] = AxisScale{2, 1, 0};      // 8192 raw counts per jib revolution
  Device device(board, config);
  device.start();
  board.encoders = {8, -3, 17, -17};
  board.hostSends(HelloFrame{});
  device.poll();
  const auto s = only<SensorDataFrame>(board.sent()).at(0);
  EXPECT_EQ(s.counts, (std::array<std::int32_t, 4>{2003, -6, 17, -17}));  // 8*5/16 = 2.5 -> 3
}

TEST_F(DeviceTest, HeartbeatIsEchoedAtOnceWithTheDeviceTime) {
  link();
  step(300);
  receive(protocol::HeartbeatFrame{41, 123});
  const auto echoes = only<protocol::HeartbeatFrame>(board_.sent());
  ASSERT_EQ(echoes.size(), 1u);
  EXPECT_EQ(echoes[0], (protocol::HeartbeatFrame{41, board_.now_us}));
}

TEST_F(DeviceTest, AmplifierFaultTurnsTheDrivesOffAndIsReportedOnce) {
  link();
  receive(CommandFrame{0, {16384, 16384}});
  board_.faults = FaultInputs{.amplifier = true, .amplifier_detail = 2};
  board_.sent();
  for (int k = 0; k < 3; ++k) {
    step();
    receive(CommandFrame{static_cast<std::uint32_t>(k + 1), {16384, 16384}});
  }
  EXPECT_EQ(board_.drives, (DriveOutputs{})) << "drives off while the fault lasts";
  auto frames = board_.sent();
  ASSERT_EQ(only<FaultFrame>(frames).size(), 1u);
  EXPECT_EQ(only<FaultFrame>(frames)[0], (FaultFrame{FaultCode::kAmplifierFault, 2}));
  for (const auto& s : only<SensorDataFrame>(frames)) EXPECT_NE(s.flags & kFlagDeviceFault, 0u);
  board_.faults.encoder_lost_mask = 1u << 2;  // and then the alpha encoder
  step();
  EXPECT_EQ(only<FaultFrame>(board_.sent()).at(0), (FaultFrame{FaultCode::kEncoderFault, 2}));
  board_.faults = {};
  step();
  receive(CommandFrame{9, {16384, 0}});
  EXPECT_EQ(board_.drives[0].compare, 2250u) << "cleared: the next command acts";
  EXPECT_EQ(only<SensorDataFrame>(board_.sent()).back().flags & kFlagDeviceFault, 0u);
}

TEST_F(DeviceTest, AFullTransmitBufferDropsWholeSensorFrames) {
  link();
  board_.tx_capacity = 39 + 20;  // room for one sensor frame, not two
  step();
  step();
  EXPECT_EQ(board_.tx_bytes.size(), 39u) << "the second frame dropped whole, not torn";
  EXPECT_EQ(device_.counters().sensor_dropped, 1u);
  const auto s = sensors();
  ASSERT_EQ(s.size(), 1u);
  step();
  EXPECT_EQ(sensors().at(0).sequence, s[0].sequence + 2) << "the host sees the drop as a gap";
  EXPECT_EQ(board_.host_decoder.stats().corruptedFrames(), 0u);
}

TEST_F(DeviceTest, TheScheduleSkipsAfterAStallInsteadOfBursting) {
  link();
  step(30000);  // 30 ms without a poll
  EXPECT_EQ(sensors().size(), 1u);
  step(1000);
  EXPECT_EQ(sensors().size(), 1u);
  EXPECT_EQ(device_.counters().schedule_restarts, 1u);
}

}  // namespace
}  // namespace cranelab::firmware
