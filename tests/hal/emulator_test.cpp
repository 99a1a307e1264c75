// Tests of the emulator's pieces without a pty: the command line, the device's
// handshake and watchdog, and the fault injector.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "delay_line.h"
#include "emulated_device.h"
#include "emulator_options.h"
#include "fault_injector.h"
#include "gap_histogram.h"
#include "protocol/stream_decoder.h"
#include "runtime/hardware_interface.h"

namespace cranelab::emulator {
namespace {

using protocol::Frame;

std::string parse(std::vector<const char*> args, EmulatorOptions* out) {
  args.insert(args.begin(), "cranelab-emulator");
  return parseEmulatorOptions(static_cast<int>(args.size()), args.data(), out);
}

// The command stream's gaps as the device sees them (tests/bench/link_load_bench.sh).
TEST(GapHistogram, QuantilesRoundUpToTheBinAndTheMaximumIsExact) {
  emulator::GapHistogram h;
  EXPECT_EQ(h.percentileUs(0.5), 0u);
  std::uint64_t t = 5'000'000;
  for (int i = 0; i < 1000; ++i) h.add(t += 1000);  // 999 gaps of exactly 1 ms
  h.add(t += 1050);                                 // one of 1.05 ms
  h.add(t += 1);                                    // and one of 1 us, in the lowest bin
  for (int i = 0; i < 8; ++i) h.add(t += 30'123);   // 8 stalls of 30.123 ms
  EXPECT_EQ(h.count(), 1009u);
  EXPECT_EQ(h.percentileUs(0.0005), 10u) << "1 us rounds up to the 10 us bin";
  EXPECT_EQ(h.percentileUs(0.5), 1000u) << "1 ms is reported as 1000 us, not the next bin";
  EXPECT_EQ(h.percentileUs(0.99), 1000u) << "1000 of 1009 gaps are at most 1 ms";
  EXPECT_EQ(h.percentileUs(0.992), 1050u) << "the 1000th gap: 1.05 ms";
  EXPECT_EQ(h.percentileUs(0.995), 30'123u) << "in the stalls: never above the largest gap";
  EXPECT_EQ(h.maxUs(), 30'123u);
  h.restart();
  h.add(t + 10'000'000);  // after a handshake: the 10 s across it is not a gap
  EXPECT_EQ(h.count(), 1009u);
  EXPECT_EQ(h.maxUs(), 30'123u);
  h.add(t + 10'000'000 + 5'000'000);  // a gap beyond the last bin still counts, exactly
  EXPECT_EQ(h.maxUs(), 5'000'000u);
  EXPECT_EQ(h.percentileUs(1.0), 5'000'000u);
}

TEST(EmulatorOptions, ParsesEveryOption) {
  EmulatorOptions o;
  ASSERT_EQ(parse({"--drop-fraction", "0.1", "--corrupt-fraction=0.2", "--delay-ms", "5",
                   "--disconnect-after", "2.5", "--stop-answering-after", "1", "--seed", "7",
                   "--x0", "-0.1", "--duration", "3", "--model", "lagrange", "--link", "/tmp/x"},
                  &o),
            "");
  EXPECT_DOUBLE_EQ(o.drop_fraction, 0.1);
  EXPECT_DOUBLE_EQ(o.corrupt_fraction, 0.2);
  EXPECT_EQ(o.delay_ms, 5);
  EXPECT_DOUBLE_EQ(*o.disconnect_after_s, 2.5);
  EXPECT_DOUBLE_EQ(*o.stop_answering_after_s, 1.0);
  EXPECT_EQ(o.seed, 7u);
  EXPECT_DOUBLE_EQ(o.x0_m, -0.1);
  EXPECT_DOUBLE_EQ(*o.duration_s, 3.0);
  EXPECT_EQ(o.model, ModelKind::kLagrange);
  EXPECT_EQ(o.link_path, "/tmp/x");
  EXPECT_FALSE(o.garbage_after_s);
  EXPECT_FALSE(o.firmware_text);
  EXPECT_EQ(o.priority, 20) << "the default";
}

TEST(EmulatorOptions, PriorityIsAnIntegerFrom0To99) {
  EmulatorOptions o;
  ASSERT_EQ(parse({"--priority", "60"}, &o), "");
  EXPECT_EQ(o.priority, 60);
  ASSERT_EQ(parse({"--priority", "0"}, &o), "");
  EXPECT_EQ(o.priority, 0);
  for (const char* bad : {"100", "-1", "fifty", "2.5"}) {
    const std::string error = parse({"--priority", bad}, &o);
    EXPECT_NE(error.find("--priority"), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("[0, 99]"), std::string::npos) << bad << ": " << error;
  }
}

TEST(EmulatorOptions, ParsesTheLinkGarbageAndFirmwareTextOptions) {
  EmulatorOptions o;
  ASSERT_EQ(parse({"--garbage-only", "--firmware-text", "\x1b[2J\r\nforged"}, &o), "");
  EXPECT_DOUBLE_EQ(*o.garbage_after_s, 0.0);
  EXPECT_EQ(*o.firmware_text, "\x1b[2J\r\nforged");
  EmulatorOptions later;
  ASSERT_EQ(parse({"--garbage-after=1.5", "--firmware-text="}, &later), "");
  EXPECT_DOUBLE_EQ(*later.garbage_after_s, 1.5);
  EXPECT_EQ(*later.firmware_text, "");
  EXPECT_EQ(
      parse({"--firmware-text", std::string(33, 'x').c_str()}, &o),
      "--firmware-text expects a text of at most 32 bytes, got '" + std::string(33, 'x') + "'");
  EXPECT_NE(std::string(emulatorUsage()).find("--garbage-only"), std::string::npos);
  EXPECT_NE(std::string(emulatorUsage()).find("--firmware-text TEXT"), std::string::npos);
}

TEST(EmulatorOptions, BadValuesNameTheOptionAndTheExpectedForm) {
  EmulatorOptions o;
  EXPECT_EQ(parse({"--drop-fraction", "1.5"}, &o),
            "--drop-fraction expects a number in [0, 1], got '1.5'");
  EXPECT_EQ(parse({"--delay-ms", "abc"}, &o),
            "--delay-ms expects an integer number of milliseconds in [0, 10000], got 'abc'");
  EXPECT_EQ(parse({"--duration", "-1"}, &o),
            "--duration expects a positive number of seconds, got '-1'");
  EXPECT_EQ(parse({"--seed"}, &o), "--seed expects a non-negative integer, got nothing");
  EXPECT_EQ(parse({"--frobnicate"}, &o), "unknown option '--frobnicate' (see --help)");
  EXPECT_EQ(parse({"--drop-fraction", "0.6", "--corrupt-fraction", "0.6"}, &o),
            "--drop-fraction plus --corrupt-fraction must not exceed 1");
}

class DeviceTest : public ::testing::Test {
 protected:
  std::optional<protocol::SensorDataFrame> tick() {
    now_us_ += 1000;
    return device_.tick(now_us_, 1e-3, &replies_);
  }
  void receive(const Frame& f) { device_.receive(f, now_us_, &replies_); }

  EmulatedDevice device_{DeviceConfig{}};
  std::vector<Frame> replies_;
  std::uint64_t now_us_ = 0;
};

TEST_F(DeviceTest, SilentUntilHelloThenStreamsFromSequenceZero) {
  EXPECT_FALSE(tick().has_value());
  receive(protocol::HelloFrame{});
  ASSERT_EQ(replies_.size(), 1u);
  const auto& ack = std::get<protocol::HelloAckFrame>(replies_[0]);
  EXPECT_EQ(ack.protocol_version, protocol::kProtocolVersion);
  EXPECT_EQ(ack.firmwareText(), "cranelab-emulator 0.1.0");
  EXPECT_EQ(tick()->sequence, 0u);
  EXPECT_EQ(tick()->sequence, 1u);
  receive(protocol::HelloFrame{});  // a reconnecting host: the sequence restarts
  EXPECT_EQ(tick()->sequence, 0u);
}

TEST_F(DeviceTest, WrongVersionGetsAnAckAndAFaultButNoStream) {
  receive(protocol::HelloFrame{99});
  ASSERT_EQ(replies_.size(), 2u);
  EXPECT_EQ(std::get<protocol::FaultFrame>(replies_[1]).code,
            protocol::FaultCode::kVersionMismatch);
  EXPECT_FALSE(tick().has_value());
  receive(protocol::CommandFrame{0, {32767, 0}});
  EXPECT_EQ(device_.duty()[0], 0.0);
}

TEST_F(DeviceTest, WatchdogZeroesThePwmAfter50msWithoutCommands) {
  receive(protocol::HelloFrame{});
  EXPECT_NE(tick()->flags & kDeviceWatchdog, 0u) << "tripped until the first command";
  receive(protocol::CommandFrame{0, {16384, -16384}});
  EXPECT_EQ(tick()->flags & kDeviceWatchdog, 0u);
  EXPECT_NEAR(device_.duty()[0], 0.5, 1e-4);
  replies_.clear();
  for (int k = 0; k < 48; ++k) ASSERT_EQ(tick()->flags & kDeviceWatchdog, 0u) << k;
  tick();
  const auto tripped = tick();  // 50 ms after the command
  EXPECT_NE(tripped->flags & kDeviceWatchdog, 0u);
  EXPECT_EQ(device_.duty(), Vec2::Zero());
  ASSERT_EQ(replies_.size(), 1u);
  EXPECT_EQ(std::get<protocol::FaultFrame>(replies_[0]).code,
            protocol::FaultCode::kWatchdogExpired);
  receive(protocol::CommandFrame{1, {100, 0}});
  EXPECT_EQ(tick()->flags & kDeviceWatchdog, 0u);
  EXPECT_EQ(device_.counters().watchdog_trips, 1u);
}

TEST_F(DeviceTest, RepeatedCommandsAreIgnoredAndGapsCounted) {
  receive(protocol::HelloFrame{});
  receive(protocol::CommandFrame{5, {1000, 0}});
  receive(protocol::CommandFrame{5, {2000, 0}});
  receive(protocol::CommandFrame{8, {3000, 0}});
  EXPECT_NEAR(device_.duty()[0], 3000 / 32767.0, 1e-12);
  EXPECT_EQ(device_.counters().commands_repeated, 1u);
  EXPECT_EQ(device_.counters().commands_lost, 2u);
}

TEST_F(DeviceTest, EncodersAreQuantised) {
  DeviceConfig config;
  config.crane.initial.q[kX] = 0.123456789;
  EmulatedDevice device(config);
  device.receive(protocol::HelloFrame{}, 0, &replies_);
  EXPECT_EQ(device.tick(1000, 1e-3, &replies_)->counts[0], 12346);
}

TEST_F(DeviceTest, LimitSwitchFlagsFollowTheTrolley) {
  DeviceConfig config;
  config.crane.initial.q[kX] = 0.65;
  EmulatedDevice outer(config);
  outer.receive(protocol::HelloFrame{}, 0, &replies_);
  EXPECT_NE(outer.tick(1000, 1e-3, &replies_)->flags & kLimitXMax, 0u);
  config.crane.initial.q[kX] = -0.02;
  EmulatedDevice inner(config);
  inner.receive(protocol::HelloFrame{}, 0, &replies_);
  EXPECT_NE(inner.tick(1000, 1e-3, &replies_)->flags & kLimitXMin, 0u);
  receive(protocol::HelloFrame{});
  EXPECT_EQ(tick()->flags & (kLimitXMin | kLimitXMax), 0u);
}

// ---- Protocol v1 as docs/serial-protocol.md states it (issue 12, section 1) ----------

/// The Fault frames among the replies.
std::vector<protocol::FaultFrame> faults(const std::vector<Frame>& replies) {
  std::vector<protocol::FaultFrame> out;
  for (const Frame& f : replies)
    if (const auto* fault = std::get_if<protocol::FaultFrame>(&f)) out.push_back(*fault);
  return out;
}

// Item 1: a Hello forgets the last applied command sequence.
TEST_F(DeviceTest, AHelloForgetsTheLastAppliedCommandSequence) {
  receive(protocol::HelloFrame{});
  for (std::uint32_t k = 0; k < 500; ++k) receive(protocol::CommandFrame{k, {1000, 0}});
  receive(protocol::HelloFrame{});  // a second host: its commands start at 0 again
  receive(protocol::CommandFrame{0, {2000, 0}});
  EXPECT_NEAR(device_.duty()[0], 2000 / 32767.0, 1e-12) << "the first command after a Hello";
  EXPECT_EQ(tick()->flags & kDeviceWatchdog, 0u);
  receive(protocol::CommandFrame{1, {3000, 0}});
  EXPECT_NEAR(device_.duty()[0], 3000 / 32767.0, 1e-12);
  EXPECT_EQ(device_.counters().commands_repeated, 0u);
  EXPECT_EQ(device_.counters().commands_applied, 502u);
  EXPECT_EQ(device_.counters().commands_lost, 0u) << "a new sequence is no gap";
}

// Item 5: before a Hello the device streams nothing; it answers a command and a frame of
// an unknown type with a Fault, and nothing else (no HelloAck, no sensor frame, no echo).
TEST_F(DeviceTest, BeforeAHelloOnlyFaultsAnswerCommandsAndUnknownTypes) {
  EXPECT_FALSE(tick().has_value());
  receive(protocol::CommandFrame{77, {32767, 0}});
  device_.receiveUnknownType(0x7E, now_us_, &replies_);
  receive(protocol::HeartbeatFrame{3, 4});
  ASSERT_EQ(replies_.size(), 2u);
  EXPECT_EQ(std::get<protocol::FaultFrame>(replies_[0]),
            (protocol::FaultFrame{protocol::FaultCode::kCommandBeforeHandshake, 77}));
  EXPECT_EQ(std::get<protocol::FaultFrame>(replies_[1]),
            (protocol::FaultFrame{protocol::FaultCode::kUnknownFrameType, 0x7E}));
  EXPECT_EQ(device_.duty(), Vec2::Zero());
  EXPECT_FALSE(tick().has_value());
  // At most one of each code per 100 ms.
  replies_.clear();
  receive(protocol::CommandFrame{78, {32767, 0}});
  EXPECT_TRUE(replies_.empty());
  for (int k = 0; k < 100; ++k) tick();
  receive(protocol::CommandFrame{79, {32767, 0}});
  ASSERT_EQ(faults(replies_).size(), 1u);
  EXPECT_EQ(faults(replies_)[0].detail, 79u);
}

// Item 5: after a version mismatch the device is not linked: commands are answered as
// before a handshake and not applied, heartbeats are not echoed.
TEST_F(DeviceTest, AfterAVersionMismatchCommandsAreRefusedAsBeforeAHandshake) {
  receive(protocol::HelloFrame{2});
  replies_.clear();
  receive(protocol::CommandFrame{5, {32767, 0}});
  receive(protocol::HeartbeatFrame{1, 2});
  ASSERT_EQ(replies_.size(), 1u);
  EXPECT_EQ(std::get<protocol::FaultFrame>(replies_[0]),
            (protocol::FaultFrame{protocol::FaultCode::kCommandBeforeHandshake, 5}));
  EXPECT_EQ(device_.duty(), Vec2::Zero());
  EXPECT_EQ(device_.counters().commands_applied, 0u);
}

// Item 6: a Hello zeroes the PWM and sets the flag without a Fault WatchdogExpired; the
// detail of a later expiry is the last command applied since that Hello.
TEST_F(DeviceTest, AHelloTripsTheWatchdogWithoutAFault) {
  receive(protocol::HelloFrame{});
  receive(protocol::CommandFrame{900, {16384, 0}});
  EXPECT_EQ(tick()->flags & kDeviceWatchdog, 0u);
  replies_.clear();
  receive(protocol::HelloFrame{});
  EXPECT_NE(tick()->flags & kDeviceWatchdog, 0u);
  EXPECT_EQ(device_.duty(), Vec2::Zero());
  for (int k = 0; k < 200; ++k) tick();
  EXPECT_TRUE(faults(replies_).empty()) << "a Hello-induced trip sends no Fault";
  EXPECT_EQ(device_.counters().watchdog_trips, 0u);
  receive(protocol::CommandFrame{3, {16384, 0}});  // behind 900: applied all the same
  replies_.clear();
  for (int k = 0; k < 50; ++k) tick();
  ASSERT_EQ(faults(replies_).size(), 1u);
  EXPECT_EQ(faults(replies_)[0], (protocol::FaultFrame{protocol::FaultCode::kWatchdogExpired, 3}));
}

// Item 6: a repeated command is not applied and does not feed the watchdog.
TEST_F(DeviceTest, ARepeatedCommandDoesNotFeedTheWatchdog) {
  receive(protocol::HelloFrame{});
  receive(protocol::CommandFrame{10, {16384, 0}});
  for (int k = 0; k < 49; ++k) {
    tick();
    receive(protocol::CommandFrame{10, {16384, 0}});  // the same frame again, every ms
  }
  EXPECT_FALSE(device_.watchdogTripped());
  tick();  // 50 ms after the one applied command
  EXPECT_TRUE(device_.watchdogTripped());
  EXPECT_EQ(device_.counters().commands_repeated, 49u);
}

// Item 2: --watchdog wall measures the device's wall time since the last applied command;
// the default counts executed ticks of at most 1 ms each.
TEST(DeviceWatchdog, WallModeMeasuresWallTimeTicksModeExecutedTicks) {
  for (const WatchdogClock clock : {WatchdogClock::kTicks, WatchdogClock::kWall}) {
    DeviceConfig config;
    config.watchdog_clock = clock;
    EmulatedDevice device(config);
    std::vector<Frame> replies;
    device.receive(protocol::HelloFrame{}, 0, &replies);
    device.receive(protocol::CommandFrame{0, {16384, 0}}, 1000, &replies);
    device.tick(2000, 1e-3, &replies);
    ASSERT_FALSE(device.watchdogTripped());
    // The emulator did not run for 60 ms (one tick comes 60 ms after the last).
    device.tick(62000, 1e-3, &replies);
    EXPECT_EQ(device.watchdogTripped(), clock == WatchdogClock::kWall);
    device.receive(protocol::CommandFrame{1, {16384, 0}}, 62500, &replies);
    for (std::uint64_t t = 63000; t < 63000 + 49000; t += 1000) device.tick(t, 1e-3, &replies);
    EXPECT_FALSE(device.watchdogTripped()) << "49.5 ms after a command";
    device.tick(112500, 1e-3, &replies);
    EXPECT_TRUE(device.watchdogTripped()) << "50 ms after a command, in both modes";
  }
}

TEST(EmulatorOptions, WatchdogModeIsTicksOrWall) {
  EmulatorOptions o;
  ASSERT_EQ(parse({}, &o), "");
  EXPECT_FALSE(o.watchdog_wall) << "ticks by default";
  ASSERT_EQ(parse({"--watchdog", "wall"}, &o), "");
  EXPECT_TRUE(o.watchdog_wall);
  ASSERT_EQ(parse({"--watchdog=ticks"}, &o), "");
  EXPECT_FALSE(o.watchdog_wall);
  EXPECT_EQ(parse({"--watchdog", "wallclock"}, &o),
            "--watchdog expects 'ticks' or 'wall', got 'wallclock'");
  EXPECT_NE(std::string(emulatorUsage()).find("--watchdog ticks|wall"), std::string::npos);
}

// Item 10: the directions of the counts. A positive duty drives its axis towards increasing
// counts; the payload lags behind: a trolley accelerating outwards (+x) swings it to
// alpha < 0, a jib accelerating towards +theta swings it to beta < 0.
TEST(DeviceEncoders, PositiveDutiesIncreaseTheCountsAndThePayloadLagsBehind) {
  DeviceConfig config;
  config.crane.initial.q[kX] = 0.3;
  EmulatedDevice device(config);
  std::vector<Frame> replies;
  device.receive(protocol::HelloFrame{}, 0, &replies);
  const auto first = device.tick(1000, 1e-3, &replies)->counts;
  EXPECT_EQ(first, (std::array<std::int32_t, 4>{30000, 0, 0, 0}));
  std::array<std::int32_t, 4> counts{};
  for (std::uint32_t k = 0; k < 100; ++k) {
    device.receive(protocol::CommandFrame{k, {16384, 16384}}, 1000 * (k + 1), &replies);
    counts = device.tick(1000 * (k + 2), 1e-3, &replies)->counts;
  }
  EXPECT_GT(counts[0], first[0] + 100) << "x";
  EXPECT_GT(counts[1], first[1] + 10) << "theta";
  EXPECT_LT(counts[2], 0) << "alpha: the payload stays behind the trolley (towards -x)";
  EXPECT_LT(counts[3], 0) << "beta: the payload stays behind the slewing jib (towards -theta)";
}

// Item 10: the emulator's trolley limit switches close at x <= -0.01 m and x >= 0.60 m,
// outside the host's travel limits 0.02..0.55 m; it has no jib limit switches.
TEST(DeviceEncoders, TheLimitSwitchesCloseOutsideTheHostsTravelLimits) {
  const auto flagsAt = [](double x, double theta) {
    DeviceConfig config;
    config.crane.initial.q[kX] = x;
    config.crane.initial.q[kTheta] = theta;
    EmulatedDevice device(config);
    std::vector<Frame> replies;
    device.receive(protocol::HelloFrame{}, 0, &replies);
    return device.tick(1000, 1e-3, &replies)->flags &
           (kLimitXMin | kLimitXMax | kLimitThetaMin | kLimitThetaMax);
  };
  EXPECT_EQ(flagsAt(-0.01, 0), static_cast<std::uint32_t>(kLimitXMin));
  EXPECT_EQ(flagsAt(-0.0099, 0), 0u);
  EXPECT_EQ(flagsAt(0.02, 0), 0u);
  EXPECT_EQ(flagsAt(0.55, 0), 0u);
  EXPECT_EQ(flagsAt(0.5999, 0), 0u);
  EXPECT_EQ(flagsAt(0.60, 0), static_cast<std::uint32_t>(kLimitXMax));
  EXPECT_EQ(flagsAt(0.3, 4 * M_PI), 0u) << "no jib limit switches";
  EXPECT_EQ(flagsAt(0.3, -4 * M_PI), 0u);
}

TEST(DelayLine, ReleasesBytesInOrderAfterTheDelay) {
  DelayLine line(20000);
  const std::uint8_t a[] = {1, 2}, b[] = {3};
  line.push(1000, a, 2);
  line.push(5000, b, 1);
  std::vector<std::uint8_t> out;
  line.popDue(20999, &out);
  EXPECT_TRUE(out.empty());
  line.popDue(21000, &out);
  EXPECT_EQ(out, std::vector<std::uint8_t>({1, 2}));
  EXPECT_EQ(line.pending(), 1u);
  line.popDue(30000, &out);
  EXPECT_EQ(out, std::vector<std::uint8_t>({1, 2, 3}));
}

TEST(FaultInjector, DamagedFramesFailExactlyOnce) {
  FaultInjector injector(0.1, 0.3, 3);
  protocol::StreamDecoder decoder;
  int sent = 0;
  for (int i = 0; i < 5000; ++i) {
    protocol::WireBuffer wire{};
    const std::size_t n =
        protocol::encodeFrame(protocol::SensorDataFrame{static_cast<std::uint32_t>(i)}, wire);
    if (injector.apply(std::span(wire.data(), n)) == FrameFate::kDrop) continue;
    ++sent;
    std::span<const std::uint8_t> input(wire.data(), n);
    Frame f;
    while (decoder.next(input, &f)) {
    }
  }
  EXPECT_NEAR(static_cast<double>(injector.counts().dropped), 500, 80);
  EXPECT_NEAR(static_cast<double>(injector.counts().corrupted), 1500, 120);
  EXPECT_EQ(decoder.stats().rejected, injector.counts().corrupted);
  EXPECT_EQ(decoder.stats().frames, sent - injector.counts().corrupted);
}

TEST(FaultInjector, GarbledFramesAreNeverValid) {
  FaultInjector injector(0.0, 0.0, 4);
  protocol::StreamDecoder decoder;
  std::uint64_t sent = 0;
  for (int i = 0; i < 5000; ++i) {
    protocol::WireBuffer wire{};
    const std::size_t n =
        protocol::encodeFrame(protocol::SensorDataFrame{static_cast<std::uint32_t>(i)}, wire);
    injector.garble(std::span(wire.data(), n));
    sent += n;
    std::span<const std::uint8_t> input(wire.data(), n);
    Frame f;
    EXPECT_FALSE(decoder.next(input, &f));
  }
  EXPECT_EQ(injector.counts().garbage_bytes, sent);
  EXPECT_EQ(decoder.stats().frames, 0u);
  EXPECT_EQ(decoder.stats().bytes, sent);
}

}  // namespace
}  // namespace cranelab::emulator
